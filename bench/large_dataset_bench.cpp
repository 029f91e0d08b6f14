// Benchmark: importing a large dataset, 5,000 demonstrations x 1,000 samples x 8 channels (320 MB
// of float64), in two styles: a folder of 5,000 CSV files with the kitchen's column names, and
// one NumPy array (5000, 1000, 8) in float32 with the pose map given (a learning-pipeline
// export). The figure is the import's peak memory: the rise of this process's peak resident set
// over its size before the import (counter peak_mb), and that rise over the data's size in
// float64 (counter peak_over_data). Target: peak_over_data <= 2. Wall time is reported too.
// The data is written once per run into a temp folder (about 500 MB of CSV).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <fstream>
#include <string>

#include "core/data/importer.h"
#include "tests/support/large_dataset.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

const fs::path& dataFolder() {
    static const sb::test::TempDir dir;
    return dir.path();
}

// A field of /proc/self/status in kB (VmRSS: now, VmHWM: the peak).
double statusKb(const std::string& field) {
    std::ifstream in("/proc/self/status");
    std::string key;
    double kb = 0;
    while (in >> key) {
        if (key == field + ":") {
            in >> kb;
            return kb;
        }
        in.ignore(1 << 12, '\n');
    }
    return 0;
}

void measureImport(benchmark::State& state, const fs::path& path, const sb::ImportOptions& o) {
    double peakMb = 0;
    for (auto _ : state) {
        state.PauseTiming();
        malloc_trim(0);  // what earlier iterations freed goes back, so the baseline is honest
        std::ofstream("/proc/self/clear_refs") << "5";  // the peak starts again from now
        const double before = statusKb("VmRSS");
        state.ResumeTiming();
        {
            const sb::ImportResult r = sb::importDataset(path, o);
            if (r.dataset.demos.size() != sb::test::kLargeDemos)
                state.SkipWithError("not every demo was read");
        }
        peakMb = (statusKb("VmHWM") - before) / 1024.0;
    }
    state.counters["peak_mb"] = peakMb;
    state.counters["peak_over_data"] = peakMb * 1024 * 1024 / sb::test::kLargeDataBytes;
}

void BM_ImportCsvFolder(benchmark::State& state) {
    measureImport(state, sb::test::writeLargeCsvFolder(dataFolder() / "csv"), {});
}
BENCHMARK(BM_ImportCsvFolder)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_ImportNpy(benchmark::State& state) {
    sb::ImportOptions o;
    o.pose.position = {"ch0", "ch1", "ch2"};
    o.pose.orientationForm = sb::OrientationForm::QuatXyzw;
    o.pose.orientation = {"ch3", "ch4", "ch5", "ch6"};
    o.pose.gripper = "ch7";
    measureImport(state, sb::test::writeLargeNpy(dataFolder() / "demos.npy"), o);
}
BENCHMARK(BM_ImportNpy)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
