// Import speed on real-robot-sized CSVs (issue #2): a 3000+ row x 13 column file must import in
// well under 50 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/data/importer.h"
#include "robot_log.h"

namespace sb {
namespace {

TEST(RobotLogSpeed, ThreeThousandRowFileImportsWellUnder50ms) {
    test::TempDir dir;
    test::writeRobotLog(dir, "log", 3500, 1700148724.640);
    ImportOptions o;
    o.channels = test::kRobotChannels;
    std::vector<double> ms;
    for (int run = 0; run < 7; ++run) {
        const auto t0 = std::chrono::steady_clock::now();
        const ImportResult r = importDataset(dir / "log.csv", o);
        const auto t1 = std::chrono::steady_clock::now();
        ASSERT_EQ(r.dataset.demos.size(), 1u);
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("import of 3500 rows x 13 columns: median %.2f ms, best %.2f ms\n", ms[3], ms[0]);
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "timing is not meaningful under AddressSanitizer";
#else
    EXPECT_LT(ms[3], 25.0);  // "well under 50 ms", with room for a busy shared machine
#endif
}

}  // namespace
}  // namespace sb
