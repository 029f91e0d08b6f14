// Benchmark: importing a large dataset, 5,000 demonstrations x 1,000 samples x 8 channels (320 MB
// of float64), in two styles: a folder of 5,000 CSV files with the kitchen's column names, and
// one NumPy array (5000, 1000, 8) in float32 with the pose map given (a learning-pipeline
// export). The figure is the import's peak memory: the rise of this process's peak resident set
// over its size before the import (counter peak_mb), and that rise over the data's size in
// float64 (counter peak_over_data). Target: peak_over_data <= 2. Wall time is reported too.
// The data is written once per run into a temp folder (about 500 MB of CSV).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/data/importer.h"
#include "core/util/atomic_file.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

constexpr int kDemos = 5000, kSamples = 1000, kChannels = 8;
constexpr double kDataBytes = double(kDemos) * kSamples * kChannels * sizeof(double);

// Sample i of demo d: a reach whose target and speed vary with d, orientation turning a little,
// the gripper closing half-way.
void sample(int d, int i, float* out) {
    const double s = double(i) / (kSamples - 1), ease = s * s * (3 - 2 * s);
    const double turn = 0.3 * std::sin(3.14159 * s) * (d % 3);
    out[0] = float(0.1 + (0.3 + 0.05 * (d % 7)) * ease);
    out[1] = float((-0.3 + 0.1 * (d % 5)) * ease);
    out[2] = float(0.45 - 0.2 * std::sin(3.14159 * s));
    out[3] = float(std::sin(turn / 2));  // qx
    out[4] = 0.0f, out[5] = 0.0f;        // qy, qz
    out[6] = float(std::cos(turn / 2));  // qw
    out[7] = s < 0.5 ? 1.0f : 0.0f;
}

const fs::path& dataFolder() {
    static const sb::test::TempDir dir;
    return dir.path();
}

fs::path csvFolder() {
    const fs::path folder = dataFolder() / "csv";
    if (fs::exists(folder)) return folder;
    fs::create_directories(folder);
    float v[kChannels];
    for (int d = 0; d < kDemos; ++d) {
        std::string text = "t,x,y,z,qx,qy,qz,qw,gripper\n";
        char line[256];
        for (int i = 0; i < kSamples; ++i) {
            sample(d, i, v);
            std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.0f\n",
                          0.01 * i, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
            text += line;
        }
        char name[32];
        std::snprintf(name, sizeof name, "demo_%04d.csv", d);
        std::ofstream(folder / name, std::ios::binary) << text;
    }
    return folder;
}

fs::path npyFile() {
    const fs::path file = dataFolder() / "demos.npy";
    if (fs::exists(file)) return file;
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                         std::to_string(kDemos) + ", " + std::to_string(kSamples) + ", " +
                         std::to_string(kChannels) + "), }";
    header.append(64 - (10 + header.size() + 1) % 64, ' ');
    header += '\n';
    std::ofstream out(file, std::ios::binary);
    const std::uint16_t length = std::uint16_t(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    out.write(reinterpret_cast<const char*>(&length), 2);
    out << header;
    float v[kChannels];
    for (int d = 0; d < kDemos; ++d)
        for (int i = 0; i < kSamples; ++i) {
            sample(d, i, v);
            out.write(reinterpret_cast<const char*>(v), sizeof v);
        }
    return file;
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
            if (r.dataset.demos.size() != kDemos) state.SkipWithError("not every demo was read");
        }
        peakMb = (statusKb("VmHWM") - before) / 1024.0;
    }
    state.counters["peak_mb"] = peakMb;
    state.counters["peak_over_data"] = peakMb * 1024 * 1024 / kDataBytes;
}

void BM_ImportCsvFolder(benchmark::State& state) {
    measureImport(state, csvFolder(), {});
}
BENCHMARK(BM_ImportCsvFolder)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_ImportNpy(benchmark::State& state) {
    sb::ImportOptions o;
    o.pose.position = {"ch0", "ch1", "ch2"};
    o.pose.orientationForm = sb::OrientationForm::QuatXyzw;
    o.pose.orientation = {"ch3", "ch4", "ch5", "ch6"};
    o.pose.gripper = "ch7";
    measureImport(state, npyFile(), o);
}
BENCHMARK(BM_ImportNpy)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
