// A large dataset for the benchmarks (bench/large_dataset_bench, bench/main_window_view_bench):
// kDemos reaches of kSamples samples in 8 channels (x, y, z, qx, qy, qz, qw, gripper), written
// as a folder of CSV files with the kitchen's column names or as one float32 .npy array.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace sb::test {

constexpr int kLargeDemos = 5000, kLargeSamples = 1000, kLargeChannels = 8;
// The size of the data in float64.
constexpr double kLargeDataBytes = double(kLargeDemos) * kLargeSamples * kLargeChannels * 8;

// Sample i of demo d: a reach whose target and speed vary with d, orientation turning a little,
// the gripper closing half-way.
inline void largeSample(int d, int i, float* out) {
    const double s = double(i) / (kLargeSamples - 1), ease = s * s * (3 - 2 * s);
    const double turn = 0.3 * std::sin(3.14159 * s) * (d % 3);
    out[0] = float(0.1 + (0.3 + 0.05 * (d % 7)) * ease);
    out[1] = float((-0.3 + 0.1 * (d % 5)) * ease);
    out[2] = float(0.45 - 0.2 * std::sin(3.14159 * s));
    out[3] = float(std::sin(turn / 2));  // qx
    out[4] = 0.0f, out[5] = 0.0f;        // qy, qz
    out[6] = float(std::cos(turn / 2));  // qw
    out[7] = s < 0.5 ? 1.0f : 0.0f;
}

// Writes the CSV folder (about 500 MB) if `folder` does not exist yet, and returns it.
inline std::filesystem::path writeLargeCsvFolder(const std::filesystem::path& folder) {
    if (std::filesystem::exists(folder)) return folder;
    std::filesystem::create_directories(folder);
    float v[kLargeChannels];
    for (int d = 0; d < kLargeDemos; ++d) {
        std::string text = "t,x,y,z,qx,qy,qz,qw,gripper\n";
        char line[256];
        for (int i = 0; i < kLargeSamples; ++i) {
            largeSample(d, i, v);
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

// Writes the array (kLargeDemos, kLargeSamples, 8) of float32 if `file` does not exist yet.
inline std::filesystem::path writeLargeNpy(const std::filesystem::path& file) {
    if (std::filesystem::exists(file)) return file;
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                         std::to_string(kLargeDemos) + ", " + std::to_string(kLargeSamples) + ", " +
                         std::to_string(kLargeChannels) + "), }";
    header.append(64 - (10 + header.size() + 1) % 64, ' ');
    header += '\n';
    std::ofstream out(file, std::ios::binary);
    const std::uint16_t length = std::uint16_t(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    out.write(reinterpret_cast<const char*>(&length), 2);
    out << header;
    float v[kLargeChannels];
    for (int d = 0; d < kLargeDemos; ++d)
        for (int i = 0; i < kLargeSamples; ++i) {
            largeSample(d, i, v);
            out.write(reinterpret_cast<const char*>(v), sizeof v);
        }
    return file;
}

}  // namespace sb::test
