// Tests of `skillbench-cli generate` and `skillbench-cli simulate`.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace sb::test {
namespace {

namespace fs = std::filesystem;

TEST(CliGenerate, WritesShuffledDemosAndLabels) {
    TempDir dir;
    const CliResult r = runCli(
        {"generate", "--per-skill", "2", "--seed", "5", "--out", (dir / "kitchen").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "wrote 20 demonstrations (10 skills x 2)")) << r.out;
    EXPECT_TRUE(contains(r.out, "simulated: 20 of 20 achieve their intended effect")) << r.out;
    const auto labels = nlohmann::json::parse(readFile(dir / "kitchen" / "labels.json"));
    EXPECT_EQ(labels.size(), 20U);
    int picks = 0;
    for (const auto& [id, label] : labels.items()) {
        EXPECT_TRUE(fs::exists(dir / "kitchen" / (id + ".csv"))) << id;
        picks += label.get<std::string>().rfind("pick(", 0) == 0;
    }
    EXPECT_EQ(picks, 8);
    const std::string csv = readFile(dir / "kitchen" / "demo_000.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,z,qx,qy,qz,qw,gripper");
    EXPECT_EQ(lines(csv).size(), 201U);

    // Same seed: byte-identical files.
    const CliResult again =
        runCli({"generate", "--per-skill", "2", "--seed", "5", "--out", (dir / "again").string()});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    for (const auto& [id, label] : labels.items()) {
        EXPECT_EQ(readFile(dir / "kitchen" / (id + ".csv")),
                  readFile(dir / "again" / (id + ".csv")));
    }
}

TEST(CliGenerate, ChosenSkillsOnly) {
    TempDir dir;
    const CliResult r =
        runCli({"generate", "--per-skill", "3", "--seed", "1", "--skills", "pour(pot),place(pot)",
                "--noise", "0.001", "--out", dir.path().string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto labels = nlohmann::json::parse(readFile(dir / "labels.json"));
    EXPECT_EQ(labels.size(), 6U);
    for (const auto& [id, label] : labels.items()) {
        EXPECT_TRUE(label == "pour(pot)" || label == "place(pot)") << label;
    }
}

TEST(CliGenerate, UsageErrors) {
    TempDir dir;
    CliResult r = runCli({"generate", "--seed", "1", "--out", dir.path().string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--per-skill")) << r.err;
    r = runCli({"generate", "--per-skill", "1", "--seed", "x", "--out", dir.path().string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--seed")) << r.err;
    r = runCli({"generate", "--per-skill", "1", "--seed", "1", "--skills", "fly(pot)", "--out",
                dir.path().string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "unknown skill 'fly(pot)'")) << r.err;
}

TEST(CliGenerate, BadSceneNamesTheField) {
    TempDir dir;
    writeFile(dir / "scene.json", "{\"format\": \"skillbench-scene\", \"version\": 1}");
    const CliResult r = runCli({"generate", "--scene", (dir / "scene.json").string(), "--per-skill",
                                "1", "--seed", "1", "--out", (dir / "o").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "scene.json")) << r.err;
    EXPECT_TRUE(contains(r.err, "'name'")) << r.err;
}

TEST(CliSimulate, ChainsPickAndPlaceIntoThePot) {
    TempDir dir;
    ASSERT_EQ(runCli({"generate", "--per-skill", "1", "--seed", "3", "--skills", "place(pot)",
                      "--out", (dir / "place").string()})
                  .exitCode,
              0);
    // Pick the tomato by hand: straight down onto its grasp point (base frame; the base is
    // 0.90 m above the world origin) from above, back home.
    std::string pick = "t,x,y,z,qx,qy,qz,qw,gripper\n";
    const double hx = 0.42, hz = 0.40, gx = 0.545, gy = 0.27, gz = 0.035;
    const double pts[][4] = {{hx, 0, hz, 1},  {gx, gy, gz + 0.15, 1}, {gx, gy, gz, 1},
                             {gx, gy, gz, 0}, {gx, gy, gz + 0.15, 0}, {hx, 0, hz, 0}};
    double t = 0;
    for (int seg = 0; seg + 1 < 6; ++seg) {
        for (int i = 0; i < 20; ++i, t += 0.05) {
            const double u = i / 20.0;
            auto lerp = [&](int k) { return pts[seg][k] + u * (pts[seg + 1][k] - pts[seg][k]); };
            pick += std::to_string(t) + "," + std::to_string(lerp(0)) + "," +
                    std::to_string(lerp(1)) + "," + std::to_string(lerp(2)) + ",0.5,0.5,0.5,0.5," +
                    std::to_string(lerp(3)) + "\n";
        }
    }
    pick += std::to_string(t) + ",0.42,0,0.4,0.5,0.5,0.5,0.5,0\n";
    writeFile(dir / "pick.csv", pick);
    const CliResult r = runCli({"simulate", "--trajectory", (dir / "pick.csv").string(),
                                "--trajectory", (dir / "place" / "demo_000.csv").string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "grasp: grasp tomato from left of stove")) << r.out;
    EXPECT_TRUE(contains(r.out, "release: release tomato into pot")) << r.out;
    EXPECT_TRUE(contains(r.out, "== final state\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "in(tomato, pot)\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "hand-empty\n")) << r.out;
}

TEST(CliSimulate, ReplaysADemoInItsOwnSceneAndChecksItsLabel) {
    TempDir dir;
    const fs::path out = dir / "k";
    ASSERT_EQ(runCli({"generate", "--per-skill", "1", "--seed", "1", "--skills",
                      "pick(right of stove),pour(pot)", "--out", out.string()})
                  .exitCode,
              0);
    const auto labels = nlohmann::json::parse(readFile(out / "labels.json"));
    for (const auto& [id, label] : labels.items()) {
        const std::string csv = (out / (id + ".csv")).string();
        const CliResult r = runCli({"simulate", "--trajectory", csv});
        EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
        EXPECT_TRUE(contains(r.out, "scene: " + (out / (id + ".scene.json")).string() + "\n"))
            << r.out;
        EXPECT_TRUE(contains(r.out, "labeled " + label.get<std::string>())) << r.out;
        EXPECT_TRUE(contains(r.out, "result: success")) << r.out;
        // Labeled as something else, the same run is a failure that says what is missing.
        const std::string other = label == "pour(pot)" ? "place(pot)" : "pour(pot)";
        const CliResult wrong = runCli({"simulate", "--trajectory", csv, "--label", other});
        EXPECT_EQ(wrong.exitCode, 1) << wrong.out;
        EXPECT_TRUE(contains(wrong.out, "result: FAILED at the end: " + other + " did not happen"))
            << wrong.out;
    }
    const CliResult bad = runCli({"simulate", "--trajectory", (out / "demo_000.csv").string(),
                                  "--label", "stir(pot)"});
    EXPECT_EQ(bad.exitCode, 2) << bad.out;
    EXPECT_TRUE(contains(bad.err, "label 'stir(pot)' is no skill")) << bad.err;
    EXPECT_TRUE(contains(bad.err, "known: pick(left cupboard)")) << bad.err;
}

TEST(CliSimulate, CollisionFailsAndSkipsTheRest) {
    TempDir dir;
    // Straight from home into the pot.
    writeFile(dir / "crash.csv",
              "t,x,y,z,qx,qy,qz,qw,gripper\n0,0.42,0,0.4,0.5,0.5,0.5,0.5,1\n"
              "1,0.52,0,0.25,0.5,0.5,0.5,0.5,1\n2,0.62,0,0.10,0.5,0.5,0.5,0.5,1\n");
    const CliResult r = runCli({"simulate", "--trajectory", (dir / "crash.csv").string(),
                                "--trajectory", (dir / "crash.csv").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "collision: gripper collides with pot")) << r.out;
    EXPECT_TRUE(contains(r.out, "skipped: an earlier trajectory failed")) << r.out;
}

TEST(CliSimulate, BadTrajectoryNamesFileLineAndColumn) {
    TempDir dir;
    writeFile(dir / "bad.csv", "t,x,y,z,qx,qy,qz,qw,gripper\n0,0.42,zero,0.4,0,0,0,1,1\n");
    CliResult r = runCli({"simulate", "--trajectory", (dir / "bad.csv").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "bad.csv:2:3")) << r.err;
    writeFile(dir / "short.csv", "t,x,y,z,qx,qy,qw\n0,0,0,0,0,0,1\n");
    r = runCli({"simulate", "--trajectory", (dir / "short.csv").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "'qz'")) << r.err;
    r = runCli({"simulate"});
    EXPECT_EQ(r.exitCode, 2);
}

}  // namespace
}  // namespace sb::test
