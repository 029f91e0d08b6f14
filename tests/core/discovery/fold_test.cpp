// Fold bookkeeping: run order, settings checks, results independent of the number of
// workers, resuming without redoing runs, cancellation and errors in a worker.
#include "core/discovery/fold.h"
#include "core/util/diagnostic.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>

#include "tests/core/discovery/tiny_fold.h"

namespace sb {
namespace {

TEST(FoldRuns, SizeMajorThenSeed) {
    FoldSettings s;
    s.sizes = {3, 2};
    s.seeds = 2;
    s.firstSeed = 5;
    const std::vector<RunKey> expected = {{3, 5}, {3, 6}, {2, 5}, {2, 6}};
    EXPECT_EQ(foldRuns(s), expected);
}

TEST(ValidateFoldSettings, NamesTheField) {
    FoldSettings s = test::tinyFold({2, 3}, 2);
    EXPECT_EQ(validateFoldSettings(s, 9), "");
    EXPECT_NE(validateFoldSettings(s, 0), "");
    s.sizes = {3, 5, 3};
    EXPECT_NE(validateFoldSettings(s, 9).find("sizes: 3 is given twice"), std::string::npos);
    s.sizes = {};
    EXPECT_NE(validateFoldSettings(s, 9).find("sizes"), std::string::npos);
    s.sizes = {0};
    EXPECT_NE(validateFoldSettings(s, 9).find("sizes"), std::string::npos);
    s = test::tinyFold({2}, 0);
    EXPECT_NE(validateFoldSettings(s, 9).find("seeds"), std::string::npos);
    s = test::tinyFold({2}, 1);
    s.model.latent = 0;
    EXPECT_NE(validateFoldSettings(s, 9).find("latent"), std::string::npos);
    s = test::tinyFold({2}, 1);
    s.train.assignment = std::vector<int>(9, 0);
    EXPECT_NE(validateFoldSettings(s, 9).find("assignment"), std::string::npos);
    s = test::tinyFold({2}, 1);
    s.train.iterations = 0;
    EXPECT_THROW(runFold(test::tinyData(), s, {}, {}), sb::Error);
}

TEST(RunFold, OneOrTwoWorkersGiveTheSameRuns) {
    const Dataset data = test::tinyData();
    FoldSettings s = test::tinyFold({2, 3}, 2);
    std::mutex m;
    std::set<int> finished;
    int progress = 0;
    FoldCallbacks callbacks;
    callbacks.progress = [&](int, const TrainProgress&) {
        const std::lock_guard lock(m);
        ++progress;
    };
    callbacks.finished = [&](int run, const RunResult& r, const VqCnmp* model) {
        const std::lock_guard lock(m);
        EXPECT_TRUE(finished.insert(run).second) << run;
        ASSERT_NE(model, nullptr);
        EXPECT_EQ(model->codes(), r.size);
    };
    const std::vector<RunResult> one = runFold(data, s, {}, callbacks);
    EXPECT_EQ(finished.size(), 4u);
    EXPECT_GT(progress, 0);
    s.jobs = 2;
    const std::vector<RunResult> two = runFold(data, s, {}, {});
    ASSERT_EQ(one.size(), 4u);
    ASSERT_EQ(two.size(), 4u);
    const std::vector<RunKey> keys = foldRuns(s);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ((RunKey{one[i].size, one[i].seed}), keys[i]);
        EXPECT_EQ(one[i].assignment, two[i].assignment) << i;
        EXPECT_EQ(one[i].loss.total, two[i].loss.total) << i;
        EXPECT_EQ(one[i].usage, two[i].usage) << i;
        // Bookkeeping of one result.
        EXPECT_EQ(one[i].assignment.size(), data.demos.size());
        EXPECT_EQ(int(one[i].usage.size()), one[i].size);
        int demos = 0, used = 0;
        for (int u : one[i].usage) demos += u, used += u > 0;
        EXPECT_EQ(demos, int(data.demos.size()));
        EXPECT_EQ(one[i].codesUsed, used);
        EXPECT_EQ(one[i].iterations, s.train.iterations);
        EXPECT_DOUBLE_EQ(one[i].commitment, s.model.beta * one[i].loss.vq);
        EXPECT_GT(one[i].seconds, 0.0);
        // The loss curve, one point per progress report, ending at the last iteration.
        ASSERT_FALSE(one[i].curve.empty());
        EXPECT_EQ(one[i].curve.back().iteration, s.train.iterations);
        ASSERT_EQ(one[i].curve.size(), two[i].curve.size());
        for (size_t k = 0; k < one[i].curve.size(); ++k) {
            const LossPoint &a = one[i].curve[k], &b = two[i].curve[k];
            EXPECT_EQ(a.iteration, b.iteration);
            EXPECT_EQ(a.total, b.total);
            EXPECT_TRUE(a.vq == b.vq || (std::isnan(a.vq) && std::isnan(b.vq))) << k;  // warm-up
        }
    }
}

TEST(RunFold, DoneRunsAreNotRedone) {
    const Dataset data = test::tinyData();
    const FoldSettings s = test::tinyFold({2}, 3);
    RunResult done;
    done.size = 2;
    done.seed = 2;  // the middle run
    done.loss.total = 123.0;
    done.assignment.assign(data.demos.size(), 1);
    RunResult outside = done;
    outside.size = 7;  // not part of this fold
    std::vector<int> trained;
    FoldCallbacks callbacks;
    callbacks.finished = [&](int run, const RunResult&, const VqCnmp*) { trained.push_back(run); };
    const std::vector<RunResult> runs = runFold(data, s, {outside, done}, callbacks);
    EXPECT_EQ(trained, (std::vector<int>{0, 2}));
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[1].seed, 2u);
    EXPECT_EQ(runs[1].loss.total, 123.0);
    EXPECT_EQ(runs[0].seed, 1u);
    EXPECT_EQ(runs[2].seed, 3u);
}

TEST(RunFold, StopAfterTheFirstRunKeepsIt) {
    const Dataset data = test::tinyData();
    const FoldSettings s = test::tinyFold({2}, 3);
    std::stop_source stop;
    FoldCallbacks callbacks;
    callbacks.finished = [&](int, const RunResult&, const VqCnmp*) { stop.request_stop(); };
    const std::vector<RunResult> runs = runFold(data, s, {}, callbacks, stop.get_token());
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].seed, 1u);
}

// How fast is measured in bench/discovery_fold_bench.cpp (BM_FoldStop).
TEST(RunFold, AStopRequestEndsRunningTrainings) {
    const Dataset data = test::tinyData();
    FoldSettings s = test::tinyFold({2, 3}, 2, 100000000);
    s.jobs = 2;
    std::stop_source stop;
    std::atomic<int> started{0};
    FoldCallbacks callbacks;
    callbacks.progress = [&](int, const TrainProgress&) {
        // Stop once both workers are training.
        if (++started == 4) stop.request_stop();
    };
    const std::vector<RunResult> runs = runFold(data, s, {}, callbacks, stop.get_token());
    EXPECT_TRUE(runs.empty());
}

// A run whose loss turns NaN is kept as failed, with its reason and no model, and the fold goes
// on with the others instead of stopping.
TEST(RunFold, DivergedRunsAreKeptAsFailedWithoutAModel) {
    const Dataset data = test::tinyData();
    FoldSettings s = test::tinyFold({2}, 3);
    s.train.learningRate = 1e6;
    s.jobs = 2;
    std::mutex m;
    int models = 0, calls = 0;
    FoldCallbacks callbacks;
    callbacks.finished = [&](int, const RunResult& r, const VqCnmp* model) {
        const std::lock_guard lock(m);
        ++calls;
        models += model ? 1 : 0;
        EXPECT_TRUE(r.failed());
    };
    const std::vector<RunResult> runs = runFold(data, s, {}, callbacks);
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(calls, 3);
    EXPECT_EQ(models, 0);
    for (const RunResult& r : runs) {
        EXPECT_NE(r.failure.find("training diverged at iteration"), std::string::npos) << r.failure;
        EXPECT_TRUE(r.assignment.empty());
        EXPECT_TRUE(std::isnan(r.loss.total));
    }
}

TEST(RunFold, AnErrorInARunStopsTheOthersAndReachesTheCaller) {
    const Dataset data = test::tinyData();
    FoldSettings s = test::tinyFold({2}, 8);
    s.jobs = 2;
    std::atomic<int> calls{0};
    FoldCallbacks callbacks;
    callbacks.finished = [&](int, const RunResult&, const VqCnmp*) {
        ++calls;
        throw std::runtime_error("disk full");
    };
    try {
        runFold(data, s, {}, callbacks);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "disk full");
    }
    EXPECT_LE(calls.load(), 2);  // at most the run that was already running beside it
}

}  // namespace
}  // namespace sb
