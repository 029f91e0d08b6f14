// Training behaviour of the VQ-CNMP: loss goes down, shapes get their own codes,
// forced assignment, determinism, cancellation, bad input.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>
#include <thread>

#include "core/model/trainer.h"
#include "core/util/diagnostic.h"
#include "shapes.h"

namespace sb {
namespace {

TrainConfig shortRun(int iterations) {
    TrainConfig c;
    c.iterations = iterations;
    c.warmup = 200;
    c.restartInterval = 100;
    c.progressInterval = 100;
    return c;
}

TEST(Trainer, LowersTheLossAndGivesEachShapeItsOwnCode) {
    const Dataset data = test::threeShapes(4, 40);
    std::vector<TrainProgress> reports;
    const TrainResult r = train(data, test::smallModel(3), shortRun(1500), 1,
                                [&](const TrainProgress& p) { reports.push_back(p); });
    ASSERT_EQ(reports.size(), 15u);
    EXPECT_EQ(reports.back().iteration, 1500);
    // The NLL is noisy per interval (few targets per batch): compare the last three reports.
    const double end = (reports[12].loss.nll + reports[13].loss.nll + reports[14].loss.nll) / 3;
    EXPECT_LT(end, reports.front().loss.nll - 1.0);
    ASSERT_EQ(r.assignment.size(), 12u);
    test::expectOneCodePerShape(r.assignment, 4);
    EXPECT_EQ(r.model.record().iterations, 1500);
}

TEST(Trainer, ForcedAssignmentIsHonoured) {
    const Dataset data = test::threeShapes(3, 30);
    TrainConfig config = shortRun(600);
    const std::vector<int> codeOfShape{2, 0, 3};  // code 1 stays unused: no demo is free
    for (int s = 0; s < 3; ++s)
        for (int i = 0; i < 3; ++i) config.assignment.push_back(codeOfShape[size_t(s)]);
    const TrainResult r = train(data, test::smallModel(4), config, 3);
    for (size_t d = 0; d < data.demos.size(); ++d)
        EXPECT_EQ(r.assignment[d], config.assignment[d])
            << data.demos[d].id << " " << r.model.encode(data.demos[d]).distances.transpose();
    EXPECT_TRUE(r.model.record().forced);
}

TEST(Trainer, SameSeedGivesBitIdenticalWeights) {
    const Dataset data = test::threeShapes(2, 30);
    const TrainConfig config = shortRun(300);
    const auto a = train(data, test::smallModel(3), config, 42).model.parameters();
    const auto b = train(data, test::smallModel(3), config, 42).model.parameters();
    const auto c = train(data, test::smallModel(3), config, 43).model.parameters();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
    EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(float)), 0);
}

// How fast the stop is honoured is measured in bench/model_train_bench.cpp (BM_TrainStop).
TEST(Trainer, StopTokenEndsTheRun) {
    const Dataset data = test::threeShapes(4, 60);
    TrainConfig config = shortRun(100000000);
    config.progressInterval = 10;
    std::atomic<bool> running{false};
    std::optional<TrainResult> result;
    std::jthread worker([&](std::stop_token stop) {
        result = train(
            data, ModelConfig{}, config, 1, [&](const TrainProgress&) { running = true; }, stop);
    });
    while (!running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    worker.request_stop();
    worker.join();
    ASSERT_TRUE(result);
    EXPECT_TRUE(result->cancelled);
    EXPECT_GT(result->model.record().iterations, 0);
    EXPECT_LT(result->model.record().iterations, config.iterations);
}

TEST(Trainer, PlateauStopEndsEarly) {
    const Dataset data = test::threeShapes(2, 30);
    TrainConfig config = shortRun(100000);
    config.plateauPatience = 2;
    config.plateauTolerance = 1e6;  // never "improves": stops two intervals after the warm-up
    const TrainResult r = train(data, test::smallModel(3), config, 1);
    EXPECT_TRUE(r.plateaued);
    EXPECT_LE(r.model.record().iterations, 500);
}

// A learning rate far too large makes the loss NaN within a few steps. The run must end there,
// saying so, instead of finishing with NaN weights that look like a model.
TEST(Trainer, ADivergingRunEndsWithTheIterationAndTheLearningRate) {
    const Dataset data = test::threeShapes(2, 20);
    TrainConfig config = shortRun(300);
    config.learningRate = 1e6;
    std::vector<TrainProgress> reports;
    try {
        train(data, test::smallModel(3), config, 1,
              [&](const TrainProgress& p) { reports.push_back(p); });
        FAIL() << "a diverged run finished";
    } catch (const TrainingDiverged& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("training diverged at iteration " + std::to_string(e.iteration())),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("lower the learning rate (now 1e+06)"), std::string::npos) << what;
        EXPECT_GT(e.iteration(), 0);
        EXPECT_LE(e.iteration(), 300);
        for (const TrainProgress& p : reports) EXPECT_TRUE(std::isfinite(p.loss.total));
    }
}

TEST(Trainer, BadInputIsAReadableError) {
    Dataset data = test::threeShapes(1, 10);
    data.demos[1].values.resize(0, 2);
    data.demos[1].time.resize(0);
    try {
        train(data, test::smallModel(3), shortRun(10), 1);
        FAIL() << "no error";
    } catch (const sb::Error& e) {
        EXPECT_NE(std::string(e.what()).find("shape1_0"), std::string::npos) << e.what();
    }
    const Dataset good = test::threeShapes(1, 10);
    TrainConfig config = shortRun(10);
    config.assignment = {0, 5, 1};
    EXPECT_THROW(train(good, test::smallModel(3), config, 1), sb::Error);
    config.assignment.clear();
    config.batch = 0;
    EXPECT_THROW(train(good, test::smallModel(3), config, 1), sb::Error);
}

}  // namespace
}  // namespace sb
