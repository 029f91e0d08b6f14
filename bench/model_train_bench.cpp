// Training iterations per second of the VQ-CNMP for the reference configuration:
// 8 channels, 40 demos of 200 samples, B = 8, n_max = m_max = 10, default layer sizes.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/model/trainer.h"
#include "core/util/rng.h"

namespace {

sb::Dataset referenceData() {
    sb::Dataset data;
    data.channels = {"x", "y", "z", "qx", "qy", "qz", "qw", "gripper"};
    sb::Rng rng(1);
    for (int d = 0; d < 40; ++d) {
        sb::Demonstration demo;
        demo.id = "demo_" + std::to_string(d);
        demo.time = Eigen::VectorXd::LinSpaced(200, 0.0, 1.0);
        demo.values.resize(200, 8);
        for (int c = 0; c < 8; ++c) {
            const double phase = rng.uniform(0, 6.28), freq = rng.uniform(0.5, 2.0);
            for (int j = 0; j < 200; ++j)
                demo.values(j, c) = std::sin(freq * 6.28 * demo.time(j) + phase);
        }
        data.demos.push_back(std::move(demo));
    }
    return data;
}

void trainIteration(benchmark::State& state) {
    const sb::Dataset data = referenceData();
    sb::TrainConfig config;
    config.iterations = 1 << 30;
    sb::Trainer trainer(data, sb::ModelConfig{}, config, 1);
    while (trainer.inWarmup()) trainer.step();  // measure the quantized steady state
    for (auto _ : state) {
        const sb::LossTerms loss = trainer.step();
        benchmark::DoNotOptimize(loss);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(trainIteration)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// How long a running training takes to return after its stop token is set (the GUI's Cancel):
// from request_stop() to the end of train(), on the reference configuration.
void BM_TrainStop(benchmark::State& state) {
    const sb::Dataset data = referenceData();
    sb::TrainConfig config;
    config.iterations = 1 << 30;
    config.progressInterval = 10;
    for (auto _ : state) {
        std::atomic<bool> running{false};
        std::atomic<std::chrono::steady_clock::rep> ended{0};
        std::jthread worker([&](std::stop_token stop) {
            sb::train(
                data, sb::ModelConfig{}, config, 1,
                [&](const sb::TrainProgress&) { running = true; }, stop);
            ended = std::chrono::steady_clock::now().time_since_epoch().count();
        });
        while (!running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const auto asked = std::chrono::steady_clock::now();
        worker.request_stop();
        worker.join();
        const auto took = std::chrono::steady_clock::duration(ended.load()) - asked.time_since_epoch();
        state.SetIterationTime(std::chrono::duration<double>(took).count());
    }
}
BENCHMARK(BM_TrainStop)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
