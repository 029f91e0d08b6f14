// A folder of real-robot-shaped logs: absolute ROS stamps at 100 Hz beside a Unix-time column, a
// string frame_id column, channels picked by name and read through the detected pose map.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "core/data/importer.h"
#include "core/data/pose_map.h"
#include "core/data/summary.h"
#include "robot_log.h"

namespace sb {
namespace {

// A loop, not minCoeff(): gcc 12 warns inside Eigen's AVX-512 reductions.
std::pair<double, double> columnRange(const Eigen::MatrixXd& m, int c) {
    double lo = m(0, c), hi = m(0, c);
    for (Eigen::Index r = 1; r < m.rows(); ++r) {
        lo = std::min(lo, m(r, c));
        hi = std::max(hi, m(r, c));
    }
    return {lo, hi};
}

TEST(RobotLog, ThreeLogsImportWithPickedChannels) {
    test::TempDir dir;
    const std::vector<test::RobotLog> logs = {
        test::writeRobotLog(dir, "pick_1", 3000, 1700148724.640),
        test::writeRobotLog(dir, "pick_2", 3217, 1700149000.000),
        test::writeRobotLog(dir, "pick_3", 3501, 1700150123.455)};
    ImportOptions o;
    o.channels = test::kRobotChannels;
    const ImportResult r = importDataset(dir.path(), o);
    // q_y and q_z are 0 throughout: two warnings, nothing skipped.
    EXPECT_FALSE(r.hasErrors());
    ASSERT_EQ(r.problems.size(), 2u);
    EXPECT_NE(r.problems[0].text().find("warning: zero-variance channel qy"), std::string::npos);
    EXPECT_NE(r.problems[1].text().find("warning: zero-variance channel qz"), std::string::npos);
    ASSERT_EQ(r.dataset.demos.size(), 3u);
    EXPECT_EQ(r.dataset.channels, poseChannelNames());
    const PoseMap& map = r.dataset.poseMap;
    EXPECT_EQ(map.position, (std::vector<std::string>{"p_x", "p_y", "p_z"}));
    EXPECT_EQ(map.orientation, (std::vector<std::string>{"q_x", "q_y", "q_z", "q_w"}));
    EXPECT_EQ(map.gripper, "gripper_position");
    EXPECT_EQ(map.time, "ROS secs+ROS nsecs");
    for (std::size_t k = 0; k < logs.size(); ++k) {
        const Demonstration& d = r.dataset.demos[k];
        const test::RobotLog& log = logs[k];
        EXPECT_EQ(d.id, log.id);
        ASSERT_EQ(d.samples(), log.rows);
        ASSERT_EQ(d.values.cols(), 8);
        EXPECT_NEAR(d.startTime, log.start, 1e-6);
        EXPECT_NEAR(d.duration, 0.01 * (log.rows - 1), 1e-6);
        EXPECT_DOUBLE_EQ(d.time[0], 0.0);
        EXPECT_DOUBLE_EQ(d.time[log.rows - 1], 1.0);
        for (int i : {1, 100, log.rows / 2, log.rows - 2}) {
            EXPECT_NEAR(d.time[i], double(i) / (log.rows - 1), 1e-6) << d.id << " sample " << i;
        }
        // Position as written (metres, identity frame); the quaternion normalized (the file's six
        // decimals are not quite unit); the gripper on 0..1 over the range all logs span.
        for (int c = 0; c < 7; ++c) {
            const auto [lo, hi] = columnRange(d.values, c);
            const double tolerance = c < 3 ? 0.0 : 2e-6;
            EXPECT_NEAR(lo, log.min[c], tolerance) << test::kRobotChannels[c];
            EXPECT_NEAR(hi, log.max[c], tolerance) << test::kRobotChannels[c];
        }
        const auto [lo, hi] = columnRange(d.values, 7);
        EXPECT_NEAR(lo, (log.min[7] - map.gripperClosed) / (map.gripperOpen - map.gripperClosed),
                    1e-12);
        EXPECT_NEAR(hi, (log.max[7] - map.gripperClosed) / (map.gripperOpen - map.gripperClosed),
                    1e-12);
    }
    const std::string summary = summarizeDataset(r.dataset);
    EXPECT_NE(summary.find("pick_1  samples=3000  duration=29.990s  x["), std::string::npos)
        << summary;
    EXPECT_NE(summary.find("qz[0,0]"), std::string::npos) << summary;
}

TEST(RobotLog, DefaultChannelsLeaveOutFrameIdAndTheOtherClock) {
    test::TempDir dir;
    test::writeRobotLog(dir, "log", 50, 1700148724.640);
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 1u);
    const std::vector<std::string> want = {"x",  "y",  "z",       "qx",           "qy",
                                           "qz", "qw", "gripper", "gripper_force"};
    EXPECT_EQ(r.dataset.channels, want);
    EXPECT_EQ(r.dataset.poseMap.otherClocks, (std::vector<std::string>{"Time"}));
    EXPECT_EQ(r.dataset.poseMap.plain, (std::vector<std::string>{"gripper_force"}));
}

}  // namespace
}  // namespace sb
