// Fold throughput: runs per second of a discovery fold on the default kitchen
// (10 skills x 4 demos, K = 10) with one and with two worker threads. The speed-up from
// jobs 1 to jobs 2 is the ratio of the two real times.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <stop_token>

#include "core/data/importer.h"
#include "core/discovery/fold.h"
#include "core/sim/demonstrator.h"

namespace {

const sb::Dataset& kitchen() {
    static const sb::Dataset data = [] {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("skillbench-fold-bench-" + std::to_string(getpid()));
        sb::writeKitchenDataset(dir, 4, 1);
        sb::Dataset d = sb::importDataset(dir).dataset;
        std::filesystem::remove_all(dir);
        return d;
    }();
    return data;
}

void BM_Fold(benchmark::State& state) {
    sb::FoldSettings settings;
    settings.sizes = {10};
    settings.seeds = 4;
    settings.train.iterations = 3000;
    settings.jobs = int(state.range(0));
    for (auto _ : state) {
        const auto runs = sb::runFold(kitchen(), settings, {}, {});
        benchmark::DoNotOptimize(runs.data());
    }
    state.counters["runs_per_s"] = benchmark::Counter(double(settings.seeds) * state.iterations(),
                                                      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fold)->Arg(1)->Arg(2)->ArgName("jobs")->UseRealTime()->Unit(benchmark::kSecond);

// How long a fold with two trainings running takes to return after a stop request (the GUI's
// Cancel): from request_stop() to the end of runFold().
void BM_FoldStop(benchmark::State& state) {
    sb::FoldSettings settings;
    settings.sizes = {10};
    settings.seeds = 4;
    settings.train.iterations = 1 << 30;
    settings.jobs = 2;
    for (auto _ : state) {
        std::stop_source stop;
        std::atomic<int> reports{0};
        std::atomic<std::chrono::steady_clock::rep> asked{0};
        sb::FoldCallbacks callbacks;
        callbacks.progress = [&](int, const sb::TrainProgress&) {
            if (++reports == 4) {  // both workers are training
                asked = std::chrono::steady_clock::now().time_since_epoch().count();
                stop.request_stop();
            }
        };
        sb::runFold(kitchen(), settings, {}, callbacks, stop.get_token());
        const auto took = std::chrono::steady_clock::now().time_since_epoch() -
                          std::chrono::steady_clock::duration(asked.load());
        state.SetIterationTime(std::chrono::duration<double>(took).count());
    }
}
BENCHMARK(BM_FoldStop)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
