// Tests of `skillbench-cli info` on CSV folders, robot logs and bad input.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"
#include "tests/cli/robot_log.h"

namespace sb::test {
namespace {

// info's output after its first line, which is the pose map it used.
std::string afterMap(const std::string& out) {
    EXPECT_EQ(out.rfind("pose map: ", 0), 0u) << out;
    return out.substr(std::min(out.size(), out.find('\n') + 1));
}

TEST(CliInfo, OneLinePerDemoOfACsvFolder) {
    TempDir dir;
    writeSmallDemos(dir / "demos");
    const CliResult r = runCli({"info", "--data", (dir / "demos").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(afterMap(r.out),
              "a  samples=3  duration=1.000s  x[1,3] y[1,3]\n"
              "b  samples=3  duration=2.000s  x[0,3] y[1,5]\n");
}

TEST(CliInfo, RobotLogWithChosenChannels) {
    TempDir dir;
    writeRobotLog(dir / "logs" / "pick_01.csv", 3001, 1700148724.640);
    writeRobotLog(dir / "logs" / "pick_02.csv", 3201, 1700149000.120);
    const CliResult r = runCli(
        {"info", "--data", (dir / "logs").string(), "--channels", "p_x,p_y,p_z,gripper_position"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // Read through the detected map: metres as they are, the gripper's 0.08 open .. 0 closed on
    // 0..1, the ROS stamps as the time.
    EXPECT_EQ(lines(r.out)[0],
              "pose map: position p_x,p_y,p_z (m) · orientation none (fixed: the kitchen's "
              "approach from above) · gripper gripper_position open=0.08 closed=0 · time ROS "
              "secs+ROS nsecs (s) · frame identity · dropped Time (detected: position,gripper)");
    const std::string ranges = "x[0.3,0.6] y[-0.2,-0.1] z[0.2,0.3] gripper[0,1]";
    EXPECT_EQ(afterMap(r.out), "pick_01  samples=3001  duration=30.000s  " + ranges + "\n" +
                                   "pick_02  samples=3201  duration=32.000s  " + ranges + "\n");
}

TEST(CliInfo, ChannelOrderAndRepeatedFlagFollowTheCommandLine) {
    TempDir dir;
    writeRobotLog(dir / "log.csv", 3001, 1700148724.640);
    // Two position parts without the third are plain channels, kept in the order asked for.
    const CliResult r = runCli(
        {"info", "--data", (dir / "log.csv").string(), "--channels", "p_z", "--channels", "p_x"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(afterMap(r.out), "log  samples=3001  duration=30.000s  p_z[0.2,0.3] p_x[0.3,0.6]\n");
}

TEST(CliInfo, ResampleChangesTheSampleCount) {
    TempDir dir;
    writeRobotLog(dir / "log.csv", 3001, 1700148724.640);
    const CliResult r =
        runCli({"info", "--data", (dir / "log.csv").string(), "--channels=p_x", "--resample=100"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(afterMap(r.out), "log  samples=100  duration=30.000s  p_x[0.3,0.6]\n");
}

TEST(CliInfo, UnknownChannelNamesTheFile) {
    TempDir dir;
    writeRobotLog(dir / "log.csv", 50, 1700148724.640);
    const CliResult r =
        runCli({"info", "--data", (dir / "log.csv").string(), "--channels", "p_x,elbow"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, (dir / "log.csv").string())) << r.err;
    EXPECT_TRUE(contains(r.err, "elbow")) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(CliInfo, MissingDataFolderFails) {
    TempDir dir;
    const CliResult r = runCli({"info", "--data", (dir / "nowhere").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, (dir / "nowhere").string())) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(CliInfo, NeedsExactlyOneOfDataOrProject) {
    EXPECT_EQ(runCli({"info"}).exitCode, 2);
    const CliResult both = runCli({"info", "--data", "a", "--project", "b"});
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_TRUE(contains(both.err, "either --data or --project")) << both.err;
    EXPECT_EQ(runCli({"info", "--project", "p.sbproj", "--resample", "10"}).exitCode, 2);
}

// nlohmann points at the last character of the offending token (the closing quote).
TEST(CliInfo, CorruptProjectGivesLineAndColumn) {
    TempDir dir;
    writeFile(dir / "p.sbproj", "{\n  \"format\": \"skillbench-project\"\n  \"version\": 1\n}\n");
    const CliResult r = runCli({"info", "--project", (dir / "p.sbproj").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, (dir / "p.sbproj").string() + ":3:11: error: invalid JSON"))
        << r.err;
}

}  // namespace
}  // namespace sb::test
