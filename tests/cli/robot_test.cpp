// `skillbench-cli robot` on the bundled UR10 and on URDF files written here.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"

namespace sb::test {
namespace {

TEST(RobotCli, DefaultIsTheBundledUr10WithLimitsAndFk) {
    const CliResult r = runCli({"robot"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "robot ur10")) << r.out;
    EXPECT_TRUE(contains(r.out, "shoulder_pan_joint  revolute  base_link -> shoulder_link"));
    EXPECT_TRUE(contains(r.out, "limits [-3.14159, 3.14159] rad")) << r.out;
    EXPECT_TRUE(contains(r.out, "mimics left_finger_joint"));
    EXPECT_TRUE(contains(r.out, "mesh errors: none"));
    EXPECT_TRUE(contains(r.out, "chain base_link -> tcp: 6 joints"));
    // All zero: flange at (-1.1843, -0.256141, 0.0116), tcp 0.09 further along the flange z (-y).
    EXPECT_TRUE(contains(r.out, "fk tcp: position -1.184300 -0.346141 0.011600")) << r.out;
}

TEST(RobotCli, IkSolvesTheFkPoseOfGivenJoints) {
    const CliResult fk = runCli({"robot", "--joints", "0.3,-1.2,1.5,-0.9,1.1,0.4"});
    ASSERT_EQ(fk.exitCode, 0) << fk.err;
    // Solve the same pose back: FK line "fk tcp: position x y z  orientation (xyzw) a b c d".
    std::string line;
    for (const std::string& l : lines(fk.out)) {
        if (l.rfind("fk tcp:", 0) == 0) line = l;
    }
    ASSERT_FALSE(line.empty()) << fk.out;
    double v[7];
    ASSERT_EQ(std::sscanf(line.c_str(),
                          "fk tcp: position %lf %lf %lf  orientation (xyzw) %lf %lf %lf %lf", &v[0],
                          &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]),
              7);
    std::string pose;
    for (double x : v) pose += (pose.empty() ? "" : ",") + std::to_string(x);
    const CliResult ik = runCli({"robot", "--ik", pose});
    ASSERT_EQ(ik.exitCode, 0) << ik.out << ik.err;
    EXPECT_TRUE(contains(ik.out, "ik: solved")) << ik.out;
    EXPECT_TRUE(contains(ik.out, "ik residual: position")) << ik.out;
}

TEST(RobotCli, UnreachableIkExitsWithOne) {
    const CliResult r = runCli({"robot", "--ik", "5,0,0,0,0,0,1"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "ik: no solution")) << r.out;
}

TEST(RobotCli, ListsMeshErrorsPerLinkAndResolvesPackages) {
    TempDir dir;
    dir.write("pkg/meshes/part.stl",
              "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
              "endloop\nendfacet\nendsolid t\n");
    dir.write("pkg/meshes/broken.stl", "solid t\nfacet normal oops\n");
    const auto urdf = dir.write("r.urdf", R"(<robot name="two">
  <link name="a"><visual><geometry><mesh filename="package://mine/meshes/part.stl"/></geometry>
  </visual></link>
  <link name="b"><visual><geometry><mesh filename="package://mine/meshes/broken.stl"/></geometry>
  </visual></link>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
  </joint>
</robot>)");
    const CliResult r = runCli(
        {"robot", "--urdf", urdf.string(), "--package-path", "mine=" + (dir / "pkg").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "mesh errors: 1")) << r.out;
    EXPECT_TRUE(contains(r.out, "link b: mesh 'package://mine/meshes/broken.stl'")) << r.out;
    EXPECT_TRUE(contains(r.out, "chain a -> b: 1 joints j")) << r.out;

    // an unknown package is an error on each link using it; the robot still loads.
    const CliResult noPkg = runCli({"robot", "--urdf", urdf.string()});
    ASSERT_EQ(noPkg.exitCode, 0) << noPkg.err;
    EXPECT_TRUE(contains(noPkg.out, "mesh errors: 2")) << noPkg.out;
    EXPECT_TRUE(contains(noPkg.out,
                         "link a: mesh 'package://mine/meshes/part.stl': unknown "
                         "package 'mine'"))
        << noPkg.out;
}

TEST(RobotCli, BadArgumentsAreUsageErrors) {
    EXPECT_EQ(runCli({"robot", "--joints", "1,2"}).exitCode, 2);
    EXPECT_EQ(runCli({"robot", "--ik", "1,2,x,0,0,0,1"}).exitCode, 2);
    EXPECT_EQ(runCli({"robot", "--package-path", "nodir"}).exitCode, 2);
    const CliResult tip = runCli({"robot", "--tip", "nope"});
    EXPECT_EQ(tip.exitCode, 1);
    EXPECT_TRUE(contains(tip.err, "unknown link 'nope'")) << tip.err;
}

}  // namespace
}  // namespace sb::test
