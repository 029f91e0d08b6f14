// The discovery report as JSON (report.json, version 2) and the paper-shaped metrics table.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "core/discovery/discovery.h"
#include "core/util/diagnostic.h"
#include "core/util/json_fields.h"
#include "core/util/number_text.h"
#include "core/util/resources.h"
#include "core/util/text_file.h"

namespace sb {

namespace {

using nlohmann::json;

constexpr int kReportVersion = 2;

using Fields = JsonFields;

// A number that may be null: the report writes a loss that was not finite as null (JSON has no
// NaN), and reads it back as NaN.
double numberOrNan(const Fields& f, const std::string& key) {
    if (f.at(key).is_null()) return std::numeric_limits<double>::quiet_NaN();
    return f.number(key);
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The writing side of Fields::forEach: one JSON value per item.
template <typename T, typename Fn>
json arrayOf(const std::vector<T>& items, Fn toJson) {
    json out = json::array();
    for (const T& item : items) out.push_back(toJson(item));
    return out;
}

json lossJson(const LossTerms& l) {
    return {{"nll", number(l.nll)}, {"vq", number(l.vq)}, {"total", number(l.total)}};
}

}  // namespace

json foldSettingsToJson(const FoldSettings& s) {
    return {{"sizes", s.sizes},
            {"seeds", s.seeds},
            {"firstSeed", s.firstSeed},
            {"training", trainingConfigJson(s.model, s.train)}};
}

namespace {

// Version 1 reports stored 13 of the training settings, flat; the rest read as defaults.
void readFlatSettings(const Fields& f, FoldSettings& s) {
    s.train.iterations = f.count("iterations");
    s.train.batch = f.count("batch");
    s.train.learningRate = f.number("learningRate");
    s.train.maxObservations = f.count("maxObservations");
    s.train.maxTargets = f.count("maxTargets");
    s.train.warmup = f.count("warmup");
    s.model.latent = f.count("latent");
    s.model.encoderHidden = f.ints("encoderHidden", 1);
    s.model.decoderHidden = f.ints("decoderHidden", 1);
    s.model.beta = f.number("beta");
    s.model.sigmaMin = f.number("sigmaMin");
    s.model.sigmaFloorRel = f.number("sigmaFloorRel");
    // Reports written before the decoder could see time features have none.
    s.model.timeFeatures = f.has("timeFeatures") ? f.count("timeFeatures") : 0;
}

FoldSettings settingsFrom(const Fields& f, long long version) {
    FoldSettings s;
    s.sizes = f.ints("sizes", 1);
    s.seeds = f.count("seeds");
    s.firstSeed = std::uint64_t(f.integer("firstSeed", 0, std::numeric_limits<long long>::max()));
    if (version == 1)
        readFlatSettings(f, s);
    else
        readTrainingConfig(f.at("training"), f.file(), f.where("training"), s.model, s.train);
    return s;
}

}  // namespace

json runToJson(const RunResult& r, const std::vector<std::string>& demoIds) {
    json assignment = json::object();
    for (size_t d = 0; d < demoIds.size() && d < r.assignment.size(); ++d)
        assignment[demoIds[d]] = r.assignment[d];
    json curve = json::array();
    for (const LossPoint& p : r.curve)
        curve.push_back({p.iteration, number(p.total), number(p.vq)});
    json out = {{"size", r.size},
                {"seed", r.seed},
                {"loss", lossJson(r.loss)},
                {"commitment", number(r.commitment)},
                {"iterations", r.iterations},
                {"seconds", r.seconds},
                {"codesUsed", r.codesUsed},
                {"usage", r.usage},
                {"assignment", assignment},
                {"curve", curve}};
    if (r.failed()) out["failure"] = r.failure;
    return out;
}

namespace {

// "curve": [[iteration, total, vq], ...], a loss that was not finite as null.
std::vector<LossPoint> curveFrom(const Fields& f) {
    std::vector<LossPoint> curve;
    const json& points = f.array("curve");
    const auto value = [](const json& v) {
        return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
        const json& p = points[i];
        const bool ok = p.is_array() && p.size() == 3 && p[0].is_number_integer() &&
                        (p[1].is_number() || p[1].is_null()) &&
                        (p[2].is_number() || p[2].is_null());
        if (!ok) f.fail("curve", "entry " + std::to_string(i) + " is not [iteration, total, vq]");
        curve.push_back({p[0].get<int>(), value(p[1]), value(p[2])});
    }
    return curve;
}

}  // namespace

RunResult runFromJson(const JsonFields& f, const std::vector<std::string>& demoIds) {
    RunResult r;
    r.size = int(f.integer("size", 1, std::numeric_limits<int>::max()));
    r.seed = std::uint64_t(f.integer("seed", 0, std::numeric_limits<long long>::max()));
    const Fields loss = f.child("loss");
    r.loss = {numberOrNan(loss, "nll"), numberOrNan(loss, "vq"), numberOrNan(loss, "total")};
    r.commitment = numberOrNan(f, "commitment");
    r.iterations = f.count("iterations");
    r.seconds = numberOrNan(f, "seconds");
    r.codesUsed = f.count("codesUsed");
    r.usage = f.ints("usage", 0);
    if (int(r.usage.size()) != r.size)
        f.fail("usage", "has " + std::to_string(r.usage.size()) +
                            " entries for K=" + std::to_string(r.size));
    if (f.has("curve")) r.curve = curveFrom(f);  // older reports have none
    if (f.has("failure")) {                      // a failed run assigns nothing
        r.failure = f.text("failure");
        if (r.failure.empty()) f.fail("failure", "is empty: a failed run says why");
        return r;
    }
    const Fields assignment = f.child("assignment");
    for (const std::string& id : demoIds)
        r.assignment.push_back(int(assignment.integer(id, 0, r.size - 1)));
    if (f.at("assignment").size() != demoIds.size())
        f.fail("assignment", "names demonstrations that are not in demoIds");
    return r;
}

namespace {

json selectionJson(const Selection& s, const std::vector<RunResult>& runs) {
    json j = {{"rule", selectionRuleName(s.rule)},
              {"run", s.run},
              {"agreement", number(s.agreement)},
              {"reason", s.reason}};
    if (s.run >= 0 && size_t(s.run) < runs.size()) {
        j["size"] = runs[size_t(s.run)].size;
        j["seed"] = runs[size_t(s.run)].seed;
    }
    return j;
}

Selection selectionFrom(const Fields& f, int runs) {
    Selection s;
    const std::string rule = f.text("rule");
    if (rule == selectionRuleName(SelectionRule::LowestLoss))
        s.rule = SelectionRule::LowestLoss;
    else if (rule == selectionRuleName(SelectionRule::Consensus))
        s.rule = SelectionRule::Consensus;
    else
        f.fail("rule", "unknown rule '" + rule + "' (expected lowest-loss or consensus)");
    s.run = int(f.integer("run", -1, runs - 1));
    s.agreement = numberOrNan(f, "agreement");
    s.reason = f.text("reason");
    return s;
}

json evidenceJson(const SizeEvidence& e) {
    return {{"size", e.size},
            {"runs", e.runs},
            {"meanTotal", number(e.meanTotal)},
            {"meanNll", number(e.meanNll)},
            {"meanVq", number(e.meanVq)},
            {"meanCodesUsed", e.meanCodesUsed},
            {"agreement", number(e.agreement)}};
}

json countJson(const SkillCountEstimate& c) {
    return {{"skills", c.skills},           {"size", c.size},
            {"paperSkills", c.paperSkills}, {"thinEvidence", c.thin},
            {"reason", c.reason},           {"evidence", arrayOf(c.evidence, evidenceJson)}};
}

SkillCountEstimate countFrom(const Fields& f) {
    SkillCountEstimate c;
    c.skills = f.count("skills");
    c.size = f.count("size");
    c.paperSkills = f.count("paperSkills");
    c.thin = f.flagOr("thinEvidence", false);
    c.reason = f.text("reason");
    f.forEach("evidence", [&](const Fields& e) {
        c.evidence.push_back({e.count("size"), e.count("runs"), numberOrNan(e, "meanTotal"),
                              numberOrNan(e, "meanNll"), numberOrNan(e, "meanVq"),
                              numberOrNan(e, "meanCodesUsed"), numberOrNan(e, "agreement")});
    });
    return c;
}

json metricsJson(const SizeMetrics& m) {
    return {{"size", m.size},
            {"runs", m.runs},
            {"perfect", m.perfect},
            {"meanAccuracy", m.meanAccuracy},
            {"meanAri", m.meanAri},
            {"selectedPerfect", m.selectedPerfect},
            {"lowestLossPerfect", m.lowestLossPerfect}};
}

SizeMetrics metricsFrom(const Fields& f) {
    return {f.count("size"),
            f.count("runs"),
            f.count("perfect"),
            numberOrNan(f, "meanAccuracy"),
            numberOrNan(f, "meanAri"),
            f.flag("selectedPerfect"),
            f.flag("lowestLossPerfect")};
}

}  // namespace

nlohmann::json reportToJson(const DiscoveryReport& report) {
    json j = {{"version", kReportVersion},
              {"software", softwareVersion()},
              {"demoIds", report.demoIds},
              {"channels", report.channels},
              {"settings", foldSettingsToJson(report.settings)},
              {"runs", arrayOf(report.runs,
                               [&](const RunResult& r) { return runToJson(r, report.demoIds); })},
              {"retrained", report.retrained}};
    // Written once the fold is complete and a run was selected; a partial report has no count.
    if (report.selection.run >= 0) {
        j["count"] = countJson(report.count);
        j["selection"] = selectionJson(report.selection, report.runs);
        j["lowestLoss"] = selectionJson(report.lowestLoss, report.runs);
        j["skills"] = arrayOf(report.skills, [](const DiscoveredSkill& s) {
            return json{{"id", s.id}, {"code", s.code}, {"members", s.members}};
        });
    }
    if (!report.metrics.empty()) {
        j["metrics"] = arrayOf(report.metrics, metricsJson);
        j["truth"] = report.truth.string();
    }
    return j;
}

FoldSettings foldSettingsFromJson(const JsonFields& fields) {
    return settingsFrom(fields, kReportVersion);
}

DiscoveryReport reportFromJson(const nlohmann::json& doc, const std::filesystem::path& file) {
    const Fields f(doc, "", file);
    const long long version = f.integer("version", 0, std::numeric_limits<int>::max());
    if (version < 1 || version > kReportVersion)
        f.fail("version", "version " + std::to_string(version) +
                              " is not supported (this build reads 1 to " +
                              std::to_string(kReportVersion) + ")");
    DiscoveryReport r;
    r.demoIds = f.texts("demoIds");
    r.channels = f.texts("channels");
    r.settings = settingsFrom(f.child("settings"), version);
    f.forEach("runs", [&](const Fields& run) { r.runs.push_back(runFromJson(run, r.demoIds)); });
    r.retrained = f.flag("retrained");
    if (f.has("selection")) {
        r.count = countFrom(f.child("count"));
        r.selection = selectionFrom(f.child("selection"), int(r.runs.size()));
        r.lowestLoss = selectionFrom(f.child("lowestLoss"), int(r.runs.size()));
        f.forEach("skills", [&](const Fields& s) {
            DiscoveredSkill skill;
            skill.id = s.count("id");
            skill.code = s.count("code");
            skill.members = s.texts("members");
            r.skills.push_back(std::move(skill));
        });
    }
    if (f.has("metrics")) {
        f.forEach("metrics", [&](const Fields& m) { r.metrics.push_back(metricsFrom(m)); });
        r.truth = f.text("truth");
    }
    return r;
}

DiscoveryReport loadReport(const std::filesystem::path& file) {
    return reportFromJson(parseJson(readWholeFile(file), file), file);
}

std::string formatMetricsTable(const std::vector<SizeMetrics>& metrics) {
    std::vector<std::pair<std::string, std::vector<std::string>>> rows = {
        {"", {}},    {"perfect clustering", {}},     {"accuracy", {}},
        {"ARI", {}}, {"consensus pick perfect", {}}, {"lowest-loss pick perfect", {}}};
    for (const SizeMetrics& m : metrics) {
        rows[0].second.push_back("K=" + std::to_string(m.size));
        rows[1].second.push_back(std::to_string(m.perfect) + "/" + std::to_string(m.runs));
        rows[2].second.push_back(numberText("%.4f", m.meanAccuracy));
        rows[3].second.push_back(numberText("%.4f", m.meanAri));
        rows[4].second.push_back(m.selectedPerfect ? "yes" : "no");
        rows[5].second.push_back(m.lowestLossPerfect ? "yes" : "no");
    }
    size_t labelWidth = 0;
    for (const auto& row : rows) labelWidth = std::max(labelWidth, row.first.size());
    std::vector<size_t> widths(metrics.size(), 0);
    for (const auto& row : rows)
        for (size_t c = 0; c < row.second.size(); ++c)
            widths[c] = std::max(widths[c], row.second[c].size());
    std::string out;
    for (const auto& row : rows) {
        out += row.first + std::string(labelWidth - row.first.size(), ' ');
        for (size_t c = 0; c < row.second.size(); ++c)
            out += "  " + std::string(widths[c] - row.second[c].size(), ' ') + row.second[c];
        out += '\n';
    }
    return out;
}

}  // namespace sb
