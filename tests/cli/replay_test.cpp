// `skillbench-cli replay`: a skill of a model trained on generated kitchen demos,
// solved by IK on the bundled UR10 and on a small arm written here.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "tests/cli/cli_runner.h"
#include "tests/cli/kitchen_model.h"
#include "tests/cli/shape_demos.h"

namespace sb::test {
namespace {

class ReplayCli : public KitchenModelTest {};

// A planar arm of two 10 cm links: nowhere near the kitchen's poses.
const char* kSmallArm = R"(<robot name="small">
  <link name="base"/><link name="upper"/><link name="hand"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="hand"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>)";

TEST_F(ReplayCli, PrintsUr10JointsPerSampleAndTheSummary) {
    const CliResult r = runCli(
        {"replay", "--model", model(), "--skill", "1", "--samples", "20", "--duration", "4"});
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 1u + 20u + 1u) << r.out << r.err;
    EXPECT_EQ(out[0],
              "t,shoulder_pan_joint,shoulder_lift_joint,elbow_joint,wrist_1_joint,wrist_2_joint,"
              "wrist_3_joint,reachable");
    EXPECT_EQ(out[1].rfind("0,", 0), 0u) << out[1];
    EXPECT_EQ(out[20].rfind("4,", 0), 0u) << out[20];
    int unreachable = 0;
    for (size_t i = 1; i <= 20; ++i) {
        EXPECT_EQ(std::count(out[i].begin(), out[i].end(), ','), 7) << out[i];
        unreachable += out[i].back() == '0';
    }
    // The decoded mean stays near demos the UR10 performed, so it is reachable; the exit code
    // follows the summary either way.
    EXPECT_EQ(out[21], "unreachable: 0 of 20 samples (0 in collision)") << r.out;
    EXPECT_EQ(unreachable, 0);
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(ReplayCli, DefaultSamplesAreThoseDiscoverDecodes) {
    const CliResult r = runCli({"replay", "--model", model(), "--skill", "0"});
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 1u + 100u + 1u) << r.err;
    EXPECT_EQ(out[100].rfind("1,", 0), 0u) << out[100];  // default duration: 1 s
    EXPECT_EQ(out[101].rfind("unreachable: ", 0), 0u) << out[101];
    EXPECT_TRUE(contains(out[101], " of 100 samples")) << out[101];
}

TEST_F(ReplayCli, ArmThatCannotReachSaysWhichSamples) {
    const auto urdf = dir_->write("small.urdf", kSmallArm);
    const CliResult r = runCli(
        {"replay", "--model", model(), "--skill", "0", "--samples", "5", "--robot", urdf.string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 8u) << r.out << r.err;
    EXPECT_EQ(out[0], "t,j1,j2,reachable");
    for (size_t i = 1; i <= 5; ++i) EXPECT_EQ(out[i].back(), '0') << out[i];
    EXPECT_EQ(out[6], "unreachable: 5 of 5 samples (0 in collision): 0,1,2,3,4");
    EXPECT_EQ(out[7].rfind("first unreachable sample 0: out of reach (the nearest pose is ", 0), 0u)
        << out[7];
}

TEST_F(ReplayCli, RobotErrorsNameTheFileOrTheLink) {
    const auto urdf = dir_->write("small.urdf", kSmallArm);
    const CliResult tip = runCli({"replay", "--model", model(), "--skill", "0", "--robot",
                                  urdf.string(), "--tip", "gripper"});
    EXPECT_EQ(tip.exitCode, 1);
    EXPECT_TRUE(contains(tip.err, "gripper")) << tip.err;
    EXPECT_TRUE(contains(tip.err, urdf.string())) << tip.err;

    const CliResult fixed = runCli(
        {"replay", "--model", model(), "--skill", "0", "--robot", urdf.string(), "--tip", "base"});
    EXPECT_EQ(fixed.exitCode, 1);
    EXPECT_TRUE(contains(fixed.err, "the chain base -> base has no moving joints")) << fixed.err;

    const auto broken = dir_->write("broken.urdf", "<robot name=\"x\"><link name=\"a\">");
    const CliResult bad =
        runCli({"replay", "--model", model(), "--skill", "0", "--robot", broken.string()});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(contains(bad.err, broken.string())) << bad.err;

    const CliResult pkg = runCli({"replay", "--model", model(), "--skill", "0", "--robot",
                                  urdf.string(), "--package-path", "nodir"});
    EXPECT_EQ(pkg.exitCode, 2);
    EXPECT_TRUE(contains(pkg.err, "NAME=DIR")) << pkg.err;
}

TEST_F(ReplayCli, BadSkillAndMissingOptionsAreUsageErrors) {
    const CliResult range = runCli({"replay", "--model", model(), "--skill", "2"});
    EXPECT_EQ(range.exitCode, 2);
    EXPECT_TRUE(contains(range.err, "skills 0 to 1")) << range.err;
    const CliResult word = runCli({"replay", "--model", model(), "--skill", "one"});
    EXPECT_EQ(word.exitCode, 2);
    EXPECT_TRUE(contains(word.err, "--skill one: " + model() + " has skills 0 to 1")) << word.err;
    EXPECT_EQ(runCli({"replay", "--model", model(), "--skill", "-1"}).exitCode, 2);
    EXPECT_EQ(runCli({"replay", "--model", model()}).exitCode, 2);
    EXPECT_EQ(runCli({"replay", "--skill", "0"}).exitCode, 2);
    EXPECT_EQ(runCli({"replay", "--model", model(), "--skill", "0", "--duration", "0"}).exitCode,
              2);
}

TEST(ReplayCliModel, MissingModelFileOrPoseChannelsAreNamed) {
    TempDir dir;
    const std::string missing = (dir / "none.model").string();
    const CliResult r = runCli({"replay", "--model", missing, "--skill", "0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, missing)) << r.err;

    writeShapeDemos(dir);
    const std::string shapes = (dir / "shapes.model").string();
    const CliResult t = runCli({"train", "--data", (dir / "data").string(), "--codes", "2",
                                "--iterations", "50", "--warmup", "10", "--out", shapes});
    ASSERT_EQ(t.exitCode, 0) << t.err;
    const CliResult p = runCli({"replay", "--model", shapes, "--skill", "0"});
    EXPECT_EQ(p.exitCode, 1);
    EXPECT_TRUE(r.out.empty() && p.out.empty()) << p.out;
    EXPECT_TRUE(contains(p.err, "no position among the channels x,y")) << p.err;
    EXPECT_TRUE(contains(p.err, shapes)) << p.err;
}

}  // namespace
}  // namespace sb::test
