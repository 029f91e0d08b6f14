// The discovery pipeline: fold (resumable), skill count, selection, discovered skills,
// self-supervised retraining and metrics, with report.json kept current on disk.
#include "core/discovery/discovery.h"

#include <algorithm>
#include <climits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "core/discovery/fold_folder.h"
#include "core/model/checkpoint.h"
#include "core/util/atomic_file.h"
#include "core/util/diagnostic.h"

namespace sb {

std::filesystem::path DiscoveryFiles::run(int size, std::uint64_t seed) const {
    return dir / "runs" / ("k" + std::to_string(size) + "_s" + std::to_string(seed) + ".model");
}

std::vector<DiscoveredSkill> discoveredSkills(const VqCnmp& model, const Dataset& dataset,
                                              const std::vector<int>& assignment) {
    if (assignment.size() != dataset.demos.size())
        throw Error("discovered skills: " + std::to_string(assignment.size()) + " codes for " +
                    std::to_string(dataset.demos.size()) + " demonstrations");
    std::vector<DiscoveredSkill> skills;
    std::map<int, size_t> skillOfCode;
    for (size_t d = 0; d < assignment.size(); ++d) {
        const int code = assignment[d];
        if (code < 0) continue;
        const auto [it, isNew] = skillOfCode.emplace(code, skills.size());
        if (isNew) skills.push_back({int(skills.size()), code, {}, {}});
        skills[it->second].members.push_back(dataset.demos[d].id);
    }
    const Eigen::VectorXd times = VqCnmp::evenTimes(100);
    for (DiscoveredSkill& s : skills) s.decoded = model.decode(s.code, times);
    return skills;
}

namespace {

void writeReport(const DiscoveryReport& report, const std::filesystem::path& file) {
    writeFileAtomically(file, reportToJson(report).dump(1) + "\n");
}

// Truth label index per demo (dataset order). A demo without a label cannot be scored.
std::vector<int> truthLabels(const GroundTruth& truth, const Dataset& dataset) {
    std::map<std::string, int> indexOf;
    std::vector<int> labels;
    for (const Demonstration& demo : dataset.demos) {
        const auto it = truth.skillOf.find(demo.id);
        if (it == truth.skillOf.end())
            failAt(truth.source, 0, 0, "no label for demonstration '" + demo.id + "'", demo.id);
        labels.push_back(indexOf.emplace(it->second, int(indexOf.size())).first->second);
    }
    return labels;
}

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
    return out;
}

// A folder's runs can only be reused by a fold that would train them the same way.
void checkResumable(const DiscoveryReport& old, const DiscoveryReport& now,
                    const std::filesystem::path& file) {
    if (const std::optional<JsonDifference> d = foldDifference(old, now))
        failAt(file, 0, 0,
               "cannot resume: the folder's discovery has " + d->path + " = " + d->was +
                   ", this one " + d->now + " (use the same data and settings, or a new folder)",
               d->path);
}

std::vector<SizeMetrics> metricsOf(const std::vector<RunResult>& runs,
                                   const std::vector<SizeEvidence>& sizes,
                                   const std::vector<int>& truth) {
    std::vector<SizeMetrics> out;
    for (const SizeEvidence& e : sizes) {
        SizeMetrics m;
        m.size = e.size;
        for (const RunResult& r : runs) {
            if (r.size != e.size || r.failed()) continue;
            const ClusteringScore score = scoreClustering(r.assignment, truth);
            ++m.runs;
            m.perfect += score.perfect ? 1 : 0;
            m.meanAccuracy += score.accuracy;
            m.meanAri += score.ari;
        }
        if (m.runs > 0) {
            m.meanAccuracy /= m.runs;
            m.meanAri /= m.runs;
        }
        auto perfect = [&](SelectionRule rule) {
            const Selection s = selectRun(runs, e.size, rule);
            return s.run >= 0 && samePartition(runs[size_t(s.run)].assignment, truth);
        };
        m.selectedPerfect = perfect(SelectionRule::Consensus);
        m.lowestLossPerfect = perfect(SelectionRule::LowestLoss);
        out.push_back(m);
    }
    return out;
}

// The selected run of a report as (size, seed), to tell whether skills.model still matches.
std::optional<RunKey> selectedKey(const DiscoveryReport& report) {
    if (report.selection.run < 0 || size_t(report.selection.run) >= report.runs.size())
        return std::nullopt;
    const RunResult& r = report.runs[size_t(report.selection.run)];
    return RunKey{r.size, r.seed};
}

void say(const DiscoveryCallbacks& callbacks, const std::string& message) {
    if (callbacks.log) callbacks.log(message);
}

// Loads the folder's report for a resume, checks it fits, and keeps its finished runs whose
// model file is still there. Returns the old report (nullopt when there is none).
std::optional<DiscoveryReport> resumeInto(DiscoveryReport& report, const DiscoveryFiles& files,
                                          const DiscoveryCallbacks& callbacks) {
    if (!std::filesystem::exists(files.report())) {
        say(callbacks, "no " + files.report().string() + " yet: starting a new discovery");
        return std::nullopt;
    }
    DiscoveryReport previous = loadReport(files.report());
    checkResumable(previous, report, files.report());
    for (const RunResult& r : previous.runs) {
        // A failed run would fail again the same way: it is kept, and has no model.
        if (r.failed() || std::filesystem::exists(files.run(r.size, r.seed)))
            report.runs.push_back(r);
        else
            say(callbacks, "run K=" + std::to_string(r.size) + " seed=" + std::to_string(r.seed) +
                               " has no model file and is trained again");
    }
    say(callbacks, "resuming: " + std::to_string(report.runs.size()) + " of " +
                       std::to_string(foldRuns(report.settings).size()) + " runs already finished");
    return previous;
}

// Runs the rest of the fold; every finished run's model is saved and report.json rewritten.
void foldInto(DiscoveryReport& report, const Dataset& dataset, const DiscoveryFiles& files,
              const DiscoveryCallbacks& callbacks, std::stop_token stop) {
    const std::vector<RunKey> keys = foldRuns(report.settings);
    auto foldIndex = [&](const RunResult& r) {
        return std::find(keys.begin(), keys.end(), RunKey{r.size, r.seed}) - keys.begin();
    };
    std::mutex reportMutex;
    FoldCallbacks fold = callbacks.fold;
    fold.finished = [&](int run, const RunResult& r, const VqCnmp* model) {
        if (model) saveModel(*model, files.run(r.size, r.seed));
        {
            const std::lock_guard lock(reportMutex);
            auto at = report.runs.begin();
            while (at != report.runs.end() && foldIndex(*at) < foldIndex(r)) ++at;
            report.runs.insert(at, r);
            writeReport(report, files.report());
        }
        if (callbacks.fold.finished) callbacks.fold.finished(run, r, model);
    };
    const std::vector<RunResult> done = report.runs;  // runFold's workers insert into report
    report.runs = runFold(dataset, report.settings, done, fold, stop);
}

// A fresh model with one code per discovered skill, trained with each demo forced onto its
// skill's code, saved as skills.model. False when stopped first.
bool retrainSkills(const DiscoveryReport& report, const Dataset& dataset, std::uint64_t seed,
                   const DiscoveryFiles& files, const DiscoveryCallbacks& callbacks,
                   std::stop_token stop) {
    ModelConfig model = report.settings.model;
    model.codes = int(report.skills.size());
    TrainConfig train = report.settings.train;
    usePlanningModel(model, train);
    train.iterations = retrainIterations(train.iterations);
    std::map<std::string, int> skillOfDemo;
    for (const DiscoveredSkill& s : report.skills)
        for (const std::string& m : s.members) skillOfDemo[m] = s.id;
    for (const Demonstration& demo : dataset.demos)
        train.assignment.push_back(skillOfDemo[demo.id]);
    say(callbacks, "retraining self-supervised with " + std::to_string(model.codes) + " skills");
    const TrainResult retrained =
        sb::train(dataset, model, train, seed, callbacks.retrainProgress, stop);
    if (retrained.cancelled) return false;
    saveModel(retrained.model, files.skills());
    return true;
}

// After a complete fold: the skill count, the selection (selected.model), the discovered skills,
// the metrics and the self-supervised retraining (skills.model), with report.json kept current.
// `previous`, a resumed folder's old report, spares a retraining that is already done.
void completeDiscovery(DiscoveryReport& report, const Dataset& dataset, const DiscoveryFiles& files,
                       const GroundTruth* truth, const std::optional<DiscoveryReport>& previous,
                       const DiscoveryCallbacks& callbacks, std::stop_token stop) {
    if (std::all_of(report.runs.begin(), report.runs.end(),
                    [](const RunResult& r) { return r.failed(); }))
        throw Error("every run of the fold failed, the first with: " + report.runs.front().failure);
    report.count = estimateSkillCount(report.runs);
    report.selection = selectRun(report.runs, report.count.size, SelectionRule::Consensus);
    report.lowestLoss = selectRun(report.runs, report.count.size, SelectionRule::LowestLoss);
    const RunResult& chosen = report.runs[size_t(report.selection.run)];
    const VqCnmp selected = loadModel(files.run(chosen.size, chosen.seed));
    saveModel(selected, files.selected());
    report.skills = discoveredSkills(selected, dataset, chosen.assignment);
    if (truth) {
        report.metrics =
            metricsOf(report.runs, report.count.evidence, truthLabels(*truth, dataset));
        report.truth = truth->source;
    }
    if (previous && previous->retrained &&
        selectedKey(*previous) == RunKey{chosen.size, chosen.seed} &&
        std::filesystem::exists(files.skills())) {
        say(callbacks, "skills.model already matches the selected run: not retrained");
        report.retrained = true;
    } else {
        writeReport(report, files.report());  // the selection survives an interrupted retrain
        if (!retrainSkills(report, dataset, chosen.seed, files, callbacks, stop)) {
            say(callbacks, "stopped during the self-supervised retraining");
            return;
        }
        report.retrained = true;
    }
    writeReport(report, files.report());
}

}  // namespace

std::optional<JsonDifference> foldDifference(const DiscoveryReport& old,
                                             const DiscoveryReport& now) {
    if (old.demoIds != now.demoIds) {
        size_t d = 0;
        while (d < old.demoIds.size() && d < now.demoIds.size() && old.demoIds[d] == now.demoIds[d])
            ++d;
        auto describe = [d](const std::vector<std::string>& ids) {
            return std::to_string(ids.size()) + " demonstrations" +
                   (d < ids.size() ? " ('" + ids[d] + "' at position " + std::to_string(d) + ")"
                                   : "");
        };
        return JsonDifference{"demoIds", describe(old.demoIds), describe(now.demoIds)};
    }
    if (old.channels != now.channels)
        return JsonDifference{"channels", joined(old.channels), joined(now.channels)};
    auto settings = [](const DiscoveryReport& r) {
        DiscoveryReport only;
        only.settings = r.settings;
        return reportToJson(only).at("settings");
    };
    return trainingConfigDifference(settings(old), settings(now), "settings");
}

int retrainIterations(int discoveryIterations) {
    return int(std::min<long long>(3LL * discoveryIterations, INT_MAX));
}

DiscoveryReport runDiscovery(const Dataset& dataset, const FoldSettings& settings,
                             const std::filesystem::path& dir, bool resume,
                             const GroundTruth* truth, const DiscoveryCallbacks& callbacks,
                             std::stop_token stop) {
    if (const std::string e = validateFoldSettings(settings, int(dataset.demos.size())); !e.empty())
        throw Error("discovery settings: " + e);
    // Checked before any training so a bad labels file does not cost a whole fold.
    if (truth) truthLabels(*truth, dataset);
    const DiscoveryFiles files{dir};
    std::error_code ec;
    std::filesystem::create_directories(dir / "runs", ec);
    if (ec) throw Error("cannot create " + (dir / "runs").string() + ": " + ec.message());

    DiscoveryReport report;
    for (const Demonstration& demo : dataset.demos) report.demoIds.push_back(demo.id);
    report.channels = dataset.channels;
    report.settings = settings;
    const std::optional<DiscoveryReport> previous =
        resume ? resumeInto(report, files, callbacks) : std::nullopt;
    writeReport(report, files.report());
    const size_t total = foldRuns(settings).size();
    if (callbacks.foldStarting) callbacks.foldStarting(report.runs.size(), total);
    foldInto(report, dataset, files, callbacks, stop);
    if (report.runs.size() < total || stop.stop_requested()) {
        say(callbacks, "stopped with " + std::to_string(report.runs.size()) + " of " +
                           std::to_string(total) + " runs finished");
        return report;
    }

    completeDiscovery(report, dataset, files, truth, previous, callbacks, stop);
    return report;
}

DiscoveryReport mergeFoldTasks(const Dataset& dataset, const std::filesystem::path& dir,
                               const GroundTruth* truth, const DiscoveryCallbacks& callbacks,
                               std::stop_token stop) {
    const FoldSpec spec = loadFoldSpec(dir);
    checkFoldData(spec, dataset, dir);
    const DiscoveryFiles files{dir};
    DiscoveryReport report;
    report.demoIds = spec.demoIds;
    report.channels = spec.channels;
    report.settings = spec.settings;
    const size_t total = foldRuns(spec.settings).size();
    for (size_t i = 0; i < total; ++i) {
        std::string problem;
        std::optional<RunResult> r = loadRunResult(spec, dir, int(i), &problem);
        if (!r)
            failAt(FoldFolder{dir}.result(int(i)), 0, 0,
                   problem.empty() ? "run " + std::to_string(i) + " has not finished"
                                   : "run " + std::to_string(i) + " cannot be merged: " + problem);
        report.runs.push_back(std::move(*r));
    }
    const std::optional<DiscoveryReport> previous =
        std::filesystem::exists(files.report()) ? std::optional(loadReport(files.report()))
                                                : std::nullopt;
    completeDiscovery(report, dataset, files, truth, previous, callbacks, stop);
    return report;
}

}  // namespace sb
