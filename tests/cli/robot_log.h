// Writes CSV demonstrations for the CLI tests, including logs shaped like a real robot's.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/cli/cli_runner.h"

namespace sb::test {

// A 100 Hz log as a ROS recorder writes it: Unix time, split stamp, pose, gripper. Positions are
// ramps and a tent so their ranges are exact: p_x [0.3, 0.6], p_y [-0.2, -0.1], p_z [0.2, 0.3];
// the gripper closes (0.08 -> 0) for the middle third of the rows.
inline void writeRobotLog(const std::filesystem::path& file, int rows, double start) {
    std::string text =
        "Time,ROS secs,ROS nsecs,p_x,p_y,p_z,q_x,q_y,q_z,q_w,gripper_position,gripper_force\n";
    char line[256];
    const int last = rows - 1;
    for (int i = 0; i < rows; ++i) {
        const double t = start + 0.01 * i;
        const double secs = std::floor(t);
        const double f = static_cast<double>(i) / last;
        const bool closed = i >= rows / 3 && i < 2 * rows / 3;
        std::snprintf(
            line, sizeof line,
            "%.3f,%.0f,%.0f,%.6f,%.6f,%.6f,0.000000,1.000000,0.000000,0.000000,%.6f,%.3f\n", t,
            secs, std::round((t - secs) * 1e9), 0.3 + 0.3 * f, -0.1 - 0.1 * f,
            0.3 - 0.1 * std::abs(2.0 * f - 1.0), closed ? 0.0 : 0.08, closed ? 40.0 : 0.0);
        text += line;
    }
    writeFile(file, text);
}

// Two short demos with hand-checkable ranges.
inline void writeSmallDemos(const std::filesystem::path& dir) {
    writeFile(dir / "a.csv", "t,x,y\n0,1,2\n0.5,2,3\n1,3,1\n");
    writeFile(dir / "b.csv", "t,x,y\n0,0,2\n1,2,5\n2,3,1\n");
}

}  // namespace sb::test
