// Benchmark: importing one real-robot-sized CSV log (3,500 rows x 13 columns, 8 channels picked).
// Target (issue #2): well under 50 ms.
#include <benchmark/benchmark.h>

#include "core/data/importer.h"
#include "tests/core/data/robot_log.h"

namespace {

void BM_ImportRobotLog(benchmark::State& state) {
    const sb::test::TempDir dir;
    sb::test::writeRobotLog(dir, "log", 3500, 1700148724.640);
    sb::ImportOptions options;
    options.channels = sb::test::kRobotChannels;
    for (auto _ : state) {
        const sb::ImportResult r = sb::importDataset(dir / "log.csv", options);
        benchmark::DoNotOptimize(r.dataset.demos.size());
    }
}
BENCHMARK(BM_ImportRobotLog)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
