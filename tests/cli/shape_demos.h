// Two movement shapes as CSV demonstrations, shared by the CLI tests that train models.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace sb::test {

// Three demos per shape, one CSV file each (t,x,y, 30 rows) in dir/data: s0_<i> a bump, s1_<i>
// a ramp. Returns the demo ids (file stems) in the order written.
inline std::vector<std::string> writeShapeDemos(const TempDir& dir) {
    std::vector<std::string> ids;
    for (int s = 0; s < 2; ++s) {
        for (int i = 0; i < 3; ++i) {
            std::ostringstream csv;
            csv << "t,x,y\n";
            for (int j = 0; j < 30; ++j) {
                const double t = j / 29.0, a = 1.0 + 0.1 * i;
                const double x = s == 0 ? a * std::sin(M_PI * t) : a * (1 - 2 * t);
                const double y = s == 0 ? 0.5 * t : -a * t;
                csv << t << ',' << x << ',' << y << '\n';
            }
            const std::string id = "s" + std::to_string(s) + "_" + std::to_string(i);
            writeFile(dir / ("data/" + id + ".csv"), csv.str());
            ids.push_back(id);
        }
    }
    return ids;
}

}  // namespace sb::test
