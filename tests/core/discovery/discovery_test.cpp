// The whole discovery: the files it writes, discovered skills, self-supervised
// retraining, metrics, resuming an interrupted fold, and report.json round trip and errors.
#include "core/discovery/discovery.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "core/model/checkpoint.h"
#include "core/util/diagnostic.h"
#include "core/util/resources.h"
#include "tests/core/discovery/tiny_fold.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

// A run is perfect when it puts two demos together exactly when the truth does: checked over
// every pair here, independently of the label mapping that core/discovery/metrics.cpp uses.
bool pairwiseSamePartition(const std::vector<int>& a, const std::vector<int>& truth) {
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = i + 1; j < a.size(); ++j)
            if ((a[i] == a[j]) != (truth[i] == truth[j])) return false;
    return true;
}

GroundTruth shapeTruth(const Dataset& data, const std::filesystem::path& source) {
    GroundTruth truth;
    truth.source = source;
    for (const Demonstration& d : data.demos) truth.skillOf[d.id] = d.id.substr(0, 6);
    return truth;
}

void expectSameRun(const RunResult& a, const RunResult& b) {
    EXPECT_EQ(a.size, b.size);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.assignment, b.assignment);
    EXPECT_EQ(a.usage, b.usage);
    EXPECT_EQ(a.codesUsed, b.codesUsed);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_DOUBLE_EQ(a.loss.total, b.loss.total);
    EXPECT_DOUBLE_EQ(a.loss.nll, b.loss.nll);
    EXPECT_DOUBLE_EQ(a.loss.vq, b.loss.vq);
    EXPECT_DOUBLE_EQ(a.commitment, b.commitment);
    EXPECT_DOUBLE_EQ(a.seconds, b.seconds);
}

TEST(Discovery, WritesTheReportTheModelsAndTheSkills) {
    test::TempDir dir;
    const Dataset data = test::tinyData();
    const FoldSettings settings = test::tinyFold({2, 3}, 2);
    const GroundTruth truth = shapeTruth(data, dir / "labels.json");
    int retrainReports = 0;
    DiscoveryCallbacks callbacks;
    callbacks.retrainProgress = [&](const TrainProgress&) { ++retrainReports; };
    const DiscoveryReport report =
        runDiscovery(data, settings, dir.path(), false, &truth, callbacks);
    const DiscoveryFiles files{dir.path()};
    ASSERT_EQ(report.runs.size(), 4u);
    for (const RunResult& r : report.runs)
        EXPECT_TRUE(std::filesystem::exists(files.run(r.size, r.seed))) << r.size << r.seed;
    EXPECT_EQ(files.run(3, 2), dir.path() / "runs" / "k3_s2.model");
    EXPECT_EQ(report.demoIds.front(), "shape0_0");
    EXPECT_EQ(report.channels, data.channels);

    // The selection is among the runs of the estimated size, and selected.model is that run.
    ASSERT_GE(report.selection.run, 0);
    const RunResult& chosen = report.runs[size_t(report.selection.run)];
    EXPECT_EQ(chosen.size, report.count.size);
    EXPECT_EQ(report.runs[size_t(report.lowestLoss.run)].size, report.count.size);
    const VqCnmp selected = loadModel(files.selected());
    EXPECT_EQ(selected.record().seed, chosen.seed);
    EXPECT_EQ(selected.codes(), chosen.size);

    // Skills: one per used code, ids in the order of their first demo, every demo once.
    ASSERT_EQ(int(report.skills.size()), chosen.codesUsed);
    std::set<std::string> members;
    size_t firstIndex = 0;
    for (const DiscoveredSkill& s : report.skills) {
        EXPECT_EQ(s.id, int(&s - report.skills.data()));
        ASSERT_FALSE(s.members.empty());
        const size_t first =
            size_t(std::find(report.demoIds.begin(), report.demoIds.end(), s.members.front()) -
                   report.demoIds.begin());
        EXPECT_TRUE(s.id == 0 || first > firstIndex) << s.id;
        firstIndex = first;
        for (const std::string& m : s.members) {
            EXPECT_TRUE(members.insert(m).second) << m;
            const size_t d = size_t(data.find(m) - data.demos.data());
            EXPECT_EQ(chosen.assignment[d], s.code) << m;
        }
        EXPECT_EQ(s.decoded.mean.rows(), 100);
        EXPECT_EQ(s.decoded.mean.cols(), 2);
    }
    EXPECT_EQ(members.size(), data.demos.size());

    // The self-supervised model: one code per skill, each demo on its skill's code.
    EXPECT_TRUE(report.retrained);
    EXPECT_GT(retrainReports, 0);
    const VqCnmp skills = loadModel(files.skills());
    EXPECT_EQ(skills.codes(), int(report.skills.size()));
    EXPECT_TRUE(skills.record().forced);

    // Metrics agree with scoring the runs directly.
    ASSERT_EQ(report.metrics.size(), 2u);
    EXPECT_EQ(report.truth, dir / "labels.json");
    std::vector<int> truthLabels;
    for (const Demonstration& d : data.demos) truthLabels.push_back(d.id[5] - '0');
    for (const SizeMetrics& m : report.metrics) {
        int perfect = 0;
        for (const RunResult& r : report.runs)
            if (r.size == m.size) perfect += pairwiseSamePartition(r.assignment, truthLabels);
        EXPECT_EQ(m.runs, 2);
        EXPECT_EQ(m.perfect, perfect) << m.size;
    }

    // report.json holds the same report, without the decoded trajectories.
    const DiscoveryReport loaded = loadReport(files.report());
    ASSERT_EQ(loaded.runs.size(), 4u);
    for (size_t i = 0; i < 4; ++i) expectSameRun(loaded.runs[i], report.runs[i]);
    EXPECT_EQ(loaded.selection.run, report.selection.run);
    EXPECT_EQ(loaded.count.skills, report.count.skills);
    ASSERT_EQ(loaded.skills.size(), report.skills.size());
    EXPECT_EQ(loaded.skills.back().members, report.skills.back().members);
    EXPECT_EQ(loaded.skills.back().decoded.mean.size(), 0);
    EXPECT_TRUE(loaded.retrained);
}

TEST(Discovery, ResumesAnInterruptedFoldWithoutRedoingRuns) {
    test::TempDir dir;
    const Dataset data = test::tinyData();
    const FoldSettings settings = test::tinyFold({2, 3}, 2);
    std::stop_source stop;
    DiscoveryCallbacks first;
    first.fold.finished = [&](int, const RunResult&, const VqCnmp*) { stop.request_stop(); };
    const DiscoveryReport partial =
        runDiscovery(data, settings, dir.path(), false, nullptr, first, stop.get_token());
    ASSERT_EQ(partial.runs.size(), 1u);
    EXPECT_EQ(partial.selection.run, -1);
    EXPECT_FALSE(partial.retrained);
    const DiscoveryFiles files{dir.path()};
    EXPECT_FALSE(std::filesystem::exists(files.selected()));
    ASSERT_EQ(loadReport(files.report()).runs.size(), 1u);

    std::vector<int> trained;
    std::vector<size_t> starting;  // finished, total
    DiscoveryCallbacks second;
    second.foldStarting = [&](size_t finished, size_t total) { starting = {finished, total}; };
    second.fold.finished = [&](int run, const RunResult&, const VqCnmp*) {
        trained.push_back(run);
    };
    const DiscoveryReport resumed = runDiscovery(data, settings, dir.path(), true, nullptr, second);
    EXPECT_EQ(starting, (std::vector<size_t>{1, 4}));
    EXPECT_EQ(trained, (std::vector<int>{1, 2, 3}));
    ASSERT_EQ(resumed.runs.size(), 4u);
    expectSameRun(resumed.runs[0], partial.runs[0]);
    EXPECT_TRUE(resumed.retrained);

    // A finished folder: resuming trains nothing, not even the self-supervised model.
    const auto skillsTime = std::filesystem::last_write_time(files.skills());
    std::vector<std::string> log;
    DiscoveryCallbacks third;
    third.fold.finished = [&](int, const RunResult&, const VqCnmp*) { ADD_FAILURE(); };
    third.retrainProgress = [&](const TrainProgress&) { ADD_FAILURE(); };
    third.log = [&](const std::string& line) { log.push_back(line); };
    const DiscoveryReport again = runDiscovery(data, settings, dir.path(), true, nullptr, third);
    EXPECT_EQ(std::filesystem::last_write_time(files.skills()), skillsTime);
    EXPECT_EQ(again.selection.run, resumed.selection.run);
    EXPECT_TRUE(again.retrained);
    ASSERT_FALSE(log.empty());
    EXPECT_NE(log.back().find("not retrained"), std::string::npos) << log.back();
}

TEST(Discovery, ResumingWithOtherSettingsNamesReportAndField) {
    test::TempDir dir;
    const Dataset data = test::tinyData();
    std::stop_source stop;
    stop.request_stop();  // only the empty report is written
    runDiscovery(data, test::tinyFold({2, 3}, 2), dir.path(), false, nullptr, {}, stop.get_token());
    try {
        runDiscovery(data, test::tinyFold({2, 4}, 2), dir.path(), true, nullptr, {});
        FAIL() << "resumed with other sizes";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, dir / "report.json");
        EXPECT_EQ(e.diagnostic().field, "settings.sizes[1]");
        EXPECT_NE(e.diagnostic().message.find("= 3, this one 4"), std::string::npos) << e.what();
    }
    Dataset fewer = data;
    fewer.demos.pop_back();
    try {
        runDiscovery(fewer, test::tinyFold({2, 3}, 2), dir.path(), true, nullptr, {});
        FAIL() << "resumed with other demos";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "demoIds");
    }
    FoldSettings timed = test::tinyFold({2, 3}, 2);
    timed.model.timeFeatures = 4;
    try {
        runDiscovery(data, timed, dir.path(), true, nullptr, {});
        FAIL() << "resumed with other time features";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "settings.training.model.timeFeatures");
    }
    // Every training setting counts, not only the common ones.
    FoldSettings restarts = test::tinyFold({2, 3}, 2);
    restarts.train.fitMargin = 0.75;
    try {
        runDiscovery(data, restarts, dir.path(), true, nullptr, {});
        FAIL() << "resumed with another fit margin";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "settings.training.train.fitMargin");
    }
}

// When every run diverges there is nothing to select: the discovery says so with the first
// run's reason, and report.json keeps the failed runs (a resume does not retrain them).
TEST(Discovery, AFoldWhoseRunsAllDivergedFailsLoudly) {
    test::TempDir dir;
    FoldSettings settings = test::tinyFold({2}, 2);
    settings.train.learningRate = 1e6;
    try {
        runDiscovery(test::tinyData(), settings, dir.path(), false, nullptr, {});
        FAIL() << "a fold of diverged runs selected something";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("every run of the fold failed"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("training diverged"), std::string::npos) << e.what();
    }
    const DiscoveryReport report = loadReport(dir / "report.json");
    ASSERT_EQ(report.runs.size(), 2u);
    EXPECT_TRUE(report.runs[0].failed());
    EXPECT_FALSE(std::filesystem::exists(dir / "selected.model"));
    int trained = 0;
    DiscoveryCallbacks again;
    again.fold.finished = [&](int, const RunResult&, const VqCnmp*) { ++trained; };
    EXPECT_THROW(runDiscovery(test::tinyData(), settings, dir.path(), true, nullptr, again), Error);
    EXPECT_EQ(trained, 0);
}

TEST(Discovery, ADemoMissingFromTheTruthFailsBeforeTraining) {
    test::TempDir dir;
    const Dataset data = test::tinyData();
    GroundTruth truth = shapeTruth(data, dir / "labels.json");
    truth.skillOf.erase("shape1_2");
    try {
        runDiscovery(data, test::tinyFold({2}, 1), dir.path() / "out", false, &truth, {});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, dir / "labels.json");
        EXPECT_EQ(e.diagnostic().field, "shape1_2");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "report.json"));
}

DiscoveryReport handMadeReport() {
    DiscoveryReport r;
    r.demoIds = {"a", "b", "c"};
    r.channels = {"x", "y"};
    r.settings = test::tinyFold({2, 3}, 1);
    r.settings.firstSeed = 7;
    r.settings.model.timeFeatures = 8;
    RunResult run;
    run.size = 2;
    run.seed = 7;
    run.loss = {-1.5, 0.25, -1.25};
    run.commitment = 0.0625;
    run.assignment = {1, 0, 1};
    run.usage = {1, 2};
    run.codesUsed = 2;
    run.iterations = 300;
    run.seconds = 0.123456789;
    run.curve = {{100, -0.5, 0.75}, {200, -1.0, 0.5}, {300, -1.25, 0.25}};
    r.runs.push_back(run);
    run.size = 3;
    run.loss.total = std::numeric_limits<double>::quiet_NaN();  // a diverged run
    run.curve = {{100, std::numeric_limits<double>::quiet_NaN(), 0.5}};
    run.assignment = {2, 2, 0};
    run.usage = {1, 0, 2};
    r.runs.push_back(run);
    r.count.skills = 2;
    r.count.size = 2;
    r.count.paperSkills = 3;
    r.count.reason = "because";
    r.count.evidence = {{2, 1, -1.25, -1.5, 0.25, 2.0, 1.0}};
    r.selection = {SelectionRule::Consensus, 0, 1.0, "only run"};
    r.lowestLoss = {SelectionRule::LowestLoss, 0, 1.0, "lowest"};
    r.skills = {{0, 1, {"a", "c"}, {}}, {1, 0, {"b"}, {}}};
    r.metrics = {{2, 1, 1, 1.0, 1.0, true, false}};
    r.truth = "/data/labels.json";
    r.retrained = true;
    return r;
}

TEST(DiscoveryReport, JsonRoundTrip) {
    const DiscoveryReport r = handMadeReport();
    const nlohmann::json j = reportToJson(r);
    EXPECT_EQ(j["version"], 2);
    EXPECT_EQ(j["software"], softwareVersion());
    EXPECT_EQ(j["runs"][0]["assignment"]["c"], 1);
    EXPECT_TRUE(j["runs"][1]["loss"]["total"].is_null());
    const DiscoveryReport back = reportFromJson(nlohmann::json::parse(j.dump()), "report.json");
    EXPECT_EQ(back.demoIds, r.demoIds);
    EXPECT_EQ(back.channels, r.channels);
    EXPECT_EQ(back.settings.sizes, r.settings.sizes);
    EXPECT_EQ(back.settings.firstSeed, 7u);
    EXPECT_EQ(back.settings.train.iterations, r.settings.train.iterations);
    EXPECT_EQ(back.settings.model.encoderHidden, r.settings.model.encoderHidden);
    EXPECT_EQ(back.settings.model.latent, r.settings.model.latent);
    EXPECT_EQ(back.settings.model.timeFeatures, 8);
    // Every setting, not a chosen few.
    EXPECT_EQ(trainingConfigJson(back.settings.model, back.settings.train),
              trainingConfigJson(r.settings.model, r.settings.train));
    ASSERT_EQ(back.runs.size(), 2u);
    expectSameRun(back.runs[0], r.runs[0]);
    EXPECT_TRUE(std::isnan(back.runs[1].loss.total));
    EXPECT_EQ(back.runs[1].assignment, r.runs[1].assignment);
    // The loss curves, for the Training dock of a reopened project.
    EXPECT_EQ(back.runs[0].curve, r.runs[0].curve);
    ASSERT_EQ(back.runs[1].curve.size(), 1u);
    EXPECT_TRUE(std::isnan(back.runs[1].curve[0].total));
    EXPECT_EQ(back.count.paperSkills, 3);
    EXPECT_EQ(back.count.reason, "because");
    ASSERT_EQ(back.count.evidence.size(), 1u);
    EXPECT_DOUBLE_EQ(back.count.evidence[0].meanVq, 0.25);
    EXPECT_EQ(back.selection.rule, SelectionRule::Consensus);
    EXPECT_EQ(back.lowestLoss.rule, SelectionRule::LowestLoss);
    EXPECT_EQ(back.lowestLoss.reason, "lowest");
    ASSERT_EQ(back.skills.size(), 2u);
    EXPECT_EQ(back.skills[0].members, (std::vector<std::string>{"a", "c"}));
    EXPECT_EQ(back.skills[1].code, 0);
    ASSERT_EQ(back.metrics.size(), 1u);
    EXPECT_TRUE(back.metrics[0].selectedPerfect);
    EXPECT_FALSE(back.metrics[0].lowestLossPerfect);
    EXPECT_EQ(back.truth, "/data/labels.json");
    EXPECT_TRUE(back.retrained);
}

// Version 1 stored thirteen training settings side by side; the others read as defaults, and a
// report from before time features has none.
TEST(DiscoveryReport, AVersionOneReportReadsItsFlatSettings) {
    nlohmann::json j = reportToJson(handMadeReport());
    j["version"] = 1;
    j["settings"] = {{"sizes", {2}},         {"seeds", 2},           {"firstSeed", 7},
                     {"iterations", 300},    {"batch", 4},           {"learningRate", 0.002},
                     {"maxObservations", 5}, {"maxTargets", 6},      {"warmup", 50},
                     {"latent", 16},         {"encoderHidden", {8}}, {"decoderHidden", {8, 8}},
                     {"beta", 0.5},          {"sigmaMin", 0.001},    {"sigmaFloorRel", 0.05}};
    const FoldSettings s = reportFromJson(j, "report.json").settings;
    EXPECT_EQ(s.train.batch, 4);
    EXPECT_EQ(s.model.decoderHidden, (std::vector<int>{8, 8}));
    EXPECT_EQ(s.model.timeFeatures, 0);
    EXPECT_EQ(s.train.fitMargin, TrainConfig{}.fitMargin);
}

TEST(DiscoveryReport, AFailedRunKeepsItsReasonAndAssignsNothing) {
    DiscoveryReport r = handMadeReport();
    r.runs[1].failure = "training diverged at iteration 12 of 300: the loss is nan";
    r.runs[1].assignment.clear();
    const nlohmann::json j = reportToJson(r);
    const DiscoveryReport back = reportFromJson(nlohmann::json::parse(j.dump()), "report.json");
    EXPECT_EQ(back.runs[1].failure, r.runs[1].failure);
    EXPECT_TRUE(back.runs[1].assignment.empty());
    EXPECT_FALSE(back.runs[0].failed());
}

TEST(DiscoveryReport, AReportWithoutLossCurvesLoadsAndABrokenCurveIsNamed) {
    nlohmann::json j = reportToJson(handMadeReport());
    j["runs"][0].erase("curve");
    EXPECT_TRUE(reportFromJson(j, "report.json").runs[0].curve.empty());
    j["runs"][1]["curve"][0] = {100, "low"};
    try {
        reportFromJson(j, "report.json");
        FAIL() << "broken curve accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "runs[1].curve");
        EXPECT_NE(e.diagnostic().message.find("entry 0"), std::string::npos);
    }
}

TEST(DiscoveryReport, ErrorsNameTheFileAndTheField) {
    test::TempDir dir;
    const std::filesystem::path file = dir.write("report.json", "{\"version\": 1, \"runs\": [");
    try {
        loadReport(file);
        FAIL() << "corrupt JSON loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, file);
        EXPECT_GT(e.diagnostic().line, 0);
    }
    nlohmann::json j = reportToJson(handMadeReport());
    j["runs"][1]["assignment"].erase("b");
    try {
        reportFromJson(j, file);
        FAIL() << "missing assignment accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, file);
        EXPECT_EQ(e.diagnostic().field, "runs[1].assignment.b");
    }
    j = reportToJson(handMadeReport());
    j["runs"][0]["assignment"]["a"] = 5;  // K=2 has codes 0 and 1
    EXPECT_THROW(reportFromJson(j, file), InputError);
    j = reportToJson(handMadeReport());
    j["version"] = 3;
    EXPECT_THROW(reportFromJson(j, file), InputError);
    j = reportToJson(handMadeReport());
    j["settings"]["training"]["train"]["batch"] = "eight";
    try {
        reportFromJson(j, file);
        FAIL() << "a batch of 'eight' accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "settings.training.train.batch");
    }
    j = reportToJson(handMadeReport());
    j["selection"]["rule"] = "best";
    try {
        reportFromJson(j, file);
        FAIL() << "unknown rule accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().field, "selection.rule");
    }
    // Resuming from a corrupt report stops with the same error instead of overwriting it.
    dir.write("report.json", "not json");
    EXPECT_THROW(
        runDiscovery(test::tinyData(), test::tinyFold({2}, 1), dir.path(), true, nullptr, {}),
        InputError);
    EXPECT_EQ(test::readFile(file), "not json");
}

TEST(DiscoveryReport, MetricsTableIsShapedLikeThePapers) {
    const std::string table = formatMetricsTable(
        {{3, 100, 73, 0.98292, 0.9, true, true}, {10, 100, 30, 0.9712, 0.5, false, true}});
    const std::string expected =
        "                             K=3    K=10\n"
        "perfect clustering        73/100  30/100\n"
        "accuracy                  0.9829  0.9712\n"
        "ARI                       0.9000  0.5000\n"
        "consensus pick perfect       yes      no\n"
        "lowest-loss pick perfect     yes     yes\n";
    EXPECT_EQ(table, expected);
}

}  // namespace
}  // namespace sb
