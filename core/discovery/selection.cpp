// Model selection (lowest loss, consensus) and the skill-count estimate from agreement.
#include "core/discovery/selection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/discovery/metrics.h"
#include "core/util/number_text.h"

namespace sb {

namespace {

// Runs whose agreement reaches this are taken to have found the same structure.
constexpr double kStableAgreement = 0.9;
// The paper's rule reads the count off the VQ losses; "stops dropping much" made concrete.
constexpr double kVqTolerance = 0.10;

// The runs of `size` that finished: a failed (diverged) run has nothing to compare or select.
std::vector<int> runsOfSize(const std::vector<RunResult>& runs, int size) {
    std::vector<int> out;
    for (size_t i = 0; i < runs.size(); ++i)
        if (runs[i].size == size && !runs[i].failed()) out.push_back(int(i));
    return out;
}

// A run that put every demo under one code has found nothing to agree on.
bool collapsed(const RunResult& r) {
    const auto& a = r.assignment;
    return a.empty() || std::all_of(a.begin(), a.end(), [&](int c) { return c == a.front(); });
}

// Mean ARI of run `i` against every other run in `group`; 1 when it is alone (selection among
// one), and 0 for a pair where either run collapsed: two collapsed partitions are equal (ARI 1)
// without being evidence of anything.
double agreementOf(const std::vector<RunResult>& runs, const std::vector<int>& group, int i) {
    if (group.size() < 2) return 1.0;
    double sum = 0;
    for (int j : group) {
        if (j == i || collapsed(runs[size_t(i)]) || collapsed(runs[size_t(j)])) continue;
        sum += adjustedRandIndex(runs[size_t(i)].assignment, runs[size_t(j)].assignment);
    }
    return sum / double(group.size() - 1);
}

std::string runName(const std::vector<RunResult>& runs, int i) {
    return "run " + std::to_string(i) + " (K=" + std::to_string(runs[size_t(i)].size) + ", seed " +
           std::to_string(runs[size_t(i)].seed) + ")";
}

}  // namespace

const char* selectionRuleName(SelectionRule rule) {
    return rule == SelectionRule::LowestLoss ? "lowest-loss" : "consensus";
}

Selection selectRun(const std::vector<RunResult>& runs, int size, SelectionRule rule) {
    Selection s;
    s.rule = rule;
    const std::vector<int> group = runsOfSize(runs, size);
    if (group.empty()) {
        s.reason = "no runs of K=" + std::to_string(size) + " to select from";
        return s;
    }
    if (rule == SelectionRule::LowestLoss) {
        s.run = *std::min_element(group.begin(), group.end(), [&](int a, int b) {
            return runs[size_t(a)].loss.total < runs[size_t(b)].loss.total;
        });
        s.agreement = agreementOf(runs, group, s.run);
        s.reason = runName(runs, s.run) + " has the lowest total loss of the " +
                   std::to_string(group.size()) + " runs of K=" + std::to_string(size) + ": " +
                   numberText("%.4g", runs[size_t(s.run)].loss.total);
        return s;
    }
    for (int i : group) {
        const double a = agreementOf(runs, group, i);
        // Agreements are means of the same pairwise values, so exact ties are real ties.
        if (s.run < 0 || a > s.agreement ||
            (a == s.agreement && runs[size_t(i)].loss.total < runs[size_t(s.run)].loss.total)) {
            s.run = i;
            s.agreement = a;
        }
    }
    const std::string loss = "total loss " + numberText("%.4g", runs[size_t(s.run)].loss.total);
    if (group.size() == 1)
        s.reason =
            runName(runs, s.run) + " is the only run of K=" + std::to_string(size) + ", " + loss;
    else
        s.reason = runName(runs, s.run) + " agrees best with the " +
                   (group.size() == 2 ? std::string("other run")
                                      : "other " + std::to_string(group.size() - 1) + " runs") +
                   " of K=" + std::to_string(size) + ": mean ARI " +
                   numberText("%.3f", s.agreement) + ", " + loss;
    return s;
}

namespace {

SizeEvidence evidenceOf(const std::vector<RunResult>& runs, int size) {
    const std::vector<int> group = runsOfSize(runs, size);
    SizeEvidence e;
    e.size = size;
    e.runs = int(group.size());
    for (int i : group) {
        const RunResult& r = runs[size_t(i)];
        e.meanTotal += r.loss.total / e.runs;
        e.meanNll += r.loss.nll / e.runs;
        e.meanVq += r.loss.vq / e.runs;
        e.meanCodesUsed += double(r.codesUsed) / e.runs;
    }
    // The mean over runs of each run's agreement with the others is the mean pairwise ARI.
    for (int i : group) e.agreement += agreementOf(runs, group, i) / e.runs;
    return e;
}

// The size the estimate reads: the largest stable one, else the best-agreeing one, among sizes
// with two runs or more (agreement needs two); with none, the paper's choice (thin evidence).
const SizeEvidence& chooseSize(SkillCountEstimate& est, bool& stable) {
    const SizeEvidence* chosen = nullptr;
    for (const SizeEvidence& e : est.evidence)
        if (e.runs >= 2 && e.agreement >= kStableAgreement) chosen = &e;  // ascending
    stable = chosen != nullptr;
    if (!stable) {
        for (const SizeEvidence& e : est.evidence)
            if (e.runs >= 2 && (!chosen || e.agreement > chosen->agreement)) chosen = &e;
    }
    est.thin = chosen == nullptr;
    if (est.thin) {
        for (const SizeEvidence& e : est.evidence)
            if (e.size == est.paperSkills || !chosen) chosen = &e;
    }
    return *chosen;
}

// The most common number of used codes among the runs of `size`. A tie goes to the count of
// the run that agrees best with the others (the consensus selection), otherwise to the smaller.
int commonCodeCount(const std::vector<RunResult>& runs, int size) {
    std::map<int, int> codesCount;
    for (int i : runsOfSize(runs, size)) ++codesCount[runs[size_t(i)].codesUsed];
    int mostRuns = 0;
    for (const auto& c : codesCount) mostRuns = std::max(mostRuns, c.second);
    const int consensus =
        runs[size_t(selectRun(runs, size, SelectionRule::Consensus).run)].codesUsed;
    int skills = consensus;
    if (codesCount[consensus] != mostRuns) {
        for (auto c = codesCount.rbegin(); c != codesCount.rend(); ++c)
            if (c->second == mostRuns) skills = c->first;
    }
    return skills;
}

std::string countReason(const SkillCountEstimate& est, bool stable, double minVq) {
    std::string sizesText;
    for (const SizeEvidence& e : est.evidence) {
        if (!sizesText.empty()) sizesText += ", ";
        sizesText += "K=" + std::to_string(e.size) + " " + numberText("%.2f", e.agreement);
    }
    const std::string paper =
        "the paper's rule (the smallest K whose mean VQ loss is within 10% "
        "of the lowest, " +
        numberText("%.4g", minVq) + ") says " + std::to_string(est.paperSkills);
    const std::string skills = std::to_string(est.skills) + " skills";
    if (est.thin) {
        return skills +
               ", on thin evidence: no size has two runs, and agreement between runs "
               "is what tells a stable size (run 2 or more seeds per size); " +
               paper + ", and its K=" + std::to_string(est.size) + " run uses " +
               std::to_string(est.skills) + " codes";
    }
    return skills + ": " +
           (stable ? "K=" + std::to_string(est.size) +
                         " is the largest size whose runs agree (mean pairwise ARI >= 0.9)"
                   : "no size reaches a mean pairwise ARI of 0.9, K=" + std::to_string(est.size) +
                         " agrees best") +
           " (" + sizesText + ") and its runs most often use " + std::to_string(est.skills) +
           " codes; " + paper;
}

}  // namespace

SkillCountEstimate estimateSkillCount(const std::vector<RunResult>& runs) {
    SkillCountEstimate est;
    std::set<int> sizes;
    for (const RunResult& r : runs)
        if (!r.failed()) sizes.insert(r.size);
    if (sizes.empty()) {
        est.reason = "no finished runs to estimate the skill count from";
        return est;
    }
    for (int size : sizes) est.evidence.push_back(evidenceOf(runs, size));
    double minVq = INFINITY;  // a diverged size (NaN loss) takes no part
    for (const SizeEvidence& e : est.evidence)
        if (std::isfinite(e.meanVq)) minVq = std::min(minVq, e.meanVq);
    for (const SizeEvidence& e : est.evidence) {
        if (e.meanVq <= minVq + kVqTolerance * std::abs(minVq)) {
            est.paperSkills = e.size;
            break;
        }
    }
    bool stable = false;
    est.size = chooseSize(est, stable).size;
    est.skills = commonCodeCount(runs, est.size);
    est.reason = countReason(est, stable, minVq);
    return est;
}

}  // namespace sb
