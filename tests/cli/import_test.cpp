// Tests of `skillbench-cli import`, alone and followed by `info --project`.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"
#include "tests/cli/robot_log.h"

namespace sb::test {
namespace {

namespace fs = std::filesystem;

TEST(CliImport, ImportThenInfoProjectMatchesInfoData) {
    TempDir dir;
    writeRobotLog(dir / "logs" / "pick_01.csv", 3001, 1700148724.640);
    writeRobotLog(dir / "logs" / "pick_02.csv", 3201, 1700149000.120);
    const std::string project = (dir / "p.sbproj").string();
    const std::vector<std::string> options = {"--channels", "p_x,p_y,p_z,gripper_position",
                                              "--resample", "200"};
    std::vector<std::string> import = {"import", "--data", (dir / "logs").string(), "--out",
                                       project};
    import.insert(import.end(), options.begin(), options.end());
    const CliResult imported = runCli(import);
    ASSERT_EQ(imported.exitCode, 0) << imported.err;
    EXPECT_EQ(imported.out,
              "imported 2 demonstrations, 4 channels (x,y,z,gripper)"
              " -> " +
                  project + "\n");
    ASSERT_TRUE(fs::exists(project));
    EXPECT_TRUE(contains(readFile(project), "\"source\": \"logs\"")) << readFile(project);

    std::vector<std::string> info = {"info", "--data", (dir / "logs").string()};
    info.insert(info.end(), options.begin(), options.end());
    const CliResult direct = runCli(info);
    const CliResult viaProject = runCli({"info", "--project", project});
    ASSERT_EQ(viaProject.exitCode, 0) << viaProject.err;
    // The project keeps the map import decided: the same columns, now given rather than
    // detected, and the same demos.
    const auto viaLines = lines(viaProject.out), directLines = lines(direct.out);
    ASSERT_EQ(viaLines.size(), 3u) << viaProject.out;
    ASSERT_EQ(directLines.size(), 3u) << direct.out;
    EXPECT_EQ(viaLines[0].substr(0, viaLines[0].find(" (")),
              directLines[0].substr(0, directLines[0].find(" (")));
    EXPECT_TRUE(contains(viaLines[0], "(as given)")) << viaLines[0];
    EXPECT_TRUE(contains(directLines[0], "(detected: position,gripper)")) << directLines[0];
    EXPECT_EQ(viaLines[1], directLines[1]);
    EXPECT_EQ(viaLines[2], directLines[2]);
    EXPECT_TRUE(contains(viaProject.out, "pick_01  samples=200  duration=30.000s  x[0.3,0.6]"))
        << viaProject.out;
}

TEST(CliImport, ProjectFollowsItsFolderWhenMoved) {
    TempDir dir;
    writeSmallDemos(dir / "work" / "demos");
    const fs::path project = dir / "work" / "p.sbproj";
    ASSERT_EQ(
        runCli({"import", "--data", (dir / "work" / "demos").string(), "--out", project.string()})
            .exitCode,
        0);
    fs::rename(dir / "work", dir / "moved");
    const CliResult r = runCli({"info", "--project", (dir / "moved" / "p.sbproj").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(lines(r.out).size(), 3u);  // the pose map, then a line per demo
}

TEST(CliImport, BadFileIsSkippedAndListed) {
    TempDir dir;
    writeSmallDemos(dir / "demos");
    writeFile(dir / "demos" / "broken.csv", "t,x,y\n0,1,2\n0.5,oops,3\n1,3,1\n");
    const CliResult r = runCli(
        {"import", "--data", (dir / "demos").string(), "--out", (dir / "p.sbproj").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "imported 2 demonstrations")) << r.out;
    EXPECT_TRUE(contains(r.err, (dir / "demos" / "broken.csv").string() + ":3:")) << r.err;
    EXPECT_TRUE(contains(r.err, "skipped 1 file: " + (dir / "demos" / "broken.csv").string()))
        << r.err;
}

TEST(CliImport, AllFilesBadFailsAndWritesNothing) {
    TempDir dir;
    writeFile(dir / "demos" / "one.csv", "t,x\n0,a\n1,b\n");
    writeFile(dir / "demos" / "two.csv", "just some words\n");
    const CliResult r = runCli(
        {"import", "--data", (dir / "demos").string(), "--out", (dir / "p.sbproj").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "one.csv")) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(dir / "p.sbproj"));
}

TEST(CliImport, MissingDataFolderFails) {
    TempDir dir;
    const CliResult r = runCli(
        {"import", "--data", (dir / "absent").string(), "--out", (dir / "p.sbproj").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, (dir / "absent").string())) << r.err;
    EXPECT_FALSE(fs::exists(dir / "p.sbproj"));
}

TEST(CliImport, MissingOutIsAUsageError) {
    TempDir dir;
    writeSmallDemos(dir / "demos");
    const CliResult r = runCli({"import", "--data", (dir / "demos").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "missing required option --out")) << r.err;
    EXPECT_EQ(runCli({"import", "--out", (dir / "p.sbproj").string()}).exitCode, 2);
}

TEST(CliImport, UnwritableOutputFailsNamingTheFile) {
    TempDir dir;
    writeSmallDemos(dir / "demos");
    const fs::path out = dir / "no-such-folder" / "p.sbproj";
    const CliResult r =
        runCli({"import", "--data", (dir / "demos").string(), "--out", out.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, out.string())) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(CliImport, GroundTruthIsCheckedAndStored) {
    TempDir dir;
    writeSmallDemos(dir / "demos");
    writeFile(dir / "labels.json", "{\"a\": \"pick(left cupboard)\", \"b\": \"pour\"}");
    const CliResult ok =
        runCli({"import", "--data", (dir / "demos").string(), "--truth",
                (dir / "labels.json").string(), "--out", (dir / "p.sbproj").string()});
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_TRUE(contains(readFile(dir / "p.sbproj"), "\"groundTruth\": \"labels.json\""));

    writeFile(dir / "bad.json", R"({"a": 3})");
    const CliResult bad =
        runCli({"import", "--data", (dir / "demos").string(), "--truth",
                (dir / "bad.json").string(), "--out", (dir / "q.sbproj").string()});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(contains(bad.err, (dir / "bad.json").string())) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "q.sbproj"));
}

}  // namespace
}  // namespace sb::test
