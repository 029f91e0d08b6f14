// Writes folders of CSVs shaped like real robot logs (ROS stamps, 100 Hz, a frame id string).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "data_test_util.h"

namespace sb::test {

inline const std::vector<std::string> kRobotChannels = {"p_x", "p_y", "p_z", "q_x",
                                                        "q_y", "q_z", "q_w", "gripper_position"};

// What one written log holds, as the importer should read it back.
struct RobotLog {
    std::string id;
    int rows = 0;
    double start = 0;
    std::vector<double> min, max;  // per channel of kRobotChannels
};

// Writes `name`.csv with `rows` samples at 100 Hz starting at `start` (Unix seconds).
inline RobotLog writeRobotLog(const TempDir& dir, const std::string& name, int rows, double start) {
    RobotLog log{name, rows, start, std::vector<double>(8, std::numeric_limits<double>::infinity()),
                 std::vector<double>(8, -std::numeric_limits<double>::infinity())};
    std::string text =
        "Time,ROS secs,ROS nsecs,p_x,p_y,p_z,q_x,q_y,q_z,q_w,gripper_position,gripper_force,"
        "frame_id\n";
    char line[512];
    std::vector<double> v(8);
    for (int i = 0; i < rows; ++i) {
        const double t = start + 0.01 * i;
        const double s = 0.001 * i;
        const double angle = 0.3 * std::sin(s);
        const long secs = static_cast<long>(std::floor(t));
        const long nsecs = std::lround((t - secs) * 1e9);
        std::snprintf(line, sizeof line,
                      "%.3f,%ld,%ld,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.3f,base_link\n", t,
                      secs, nsecs, 0.4 + 0.1 * std::sin(s), -0.2 + 0.05 * std::cos(2 * s),
                      0.3 + 0.01 * s, std::sin(angle / 2), 0.0, 0.0, std::cos(angle / 2),
                      0.5 + 0.5 * std::sin(3 * s), 2.0 * std::cos(s));
        text += line;
        // Read the written numbers back so expectations match the text exactly.
        double skip = 0;
        long ls = 0, ln = 0;
        std::sscanf(line, "%lf,%ld,%ld,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &skip, &ls, &ln, &v[0],
                    &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7]);
        for (int c = 0; c < 8; ++c) {
            log.min[c] = std::min(log.min[c], v[c]);
            log.max[c] = std::max(log.max[c], v[c]);
        }
    }
    dir.write(name + ".csv", text);
    return log;
}

}  // namespace sb::test
