// Tests of `skillbench-cli author`: keyframes to demos in the dataset format that `simulate`
// replays to their effect, variations, and the errors for bad keyframes.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace sb::test {
namespace {

namespace fs = std::filesystem;

std::string pickSalt() {
    return (fs::path(SKILLBENCH_TEST_DATA) / "keyframes" / "pick_salt.json").string();
}

TEST(CliAuthor, WritesTheDemoAndVariationsThatSimulateReplaysToTheirEffect) {
    TempDir dir;
    const fs::path out = dir / "authored";
    const CliResult r = runCli({"author", "--keyframes", pickSalt(), "--variations", "4", "--noise",
                                "0.0005", "--seed", "3", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "grasp: grasp salt from left cupboard")) << r.out;
    EXPECT_TRUE(contains(r.out, "variations: kept 4 of ")) << r.out;
    EXPECT_TRUE(contains(r.out, "wrote demo_000 ... demo_004 (5 demos)")) << r.out;
    const auto labels = nlohmann::json::parse(readFile(out / "labels.json"));
    ASSERT_EQ(labels.size(), 5U);
    for (const auto& [id, label] : labels.items()) {
        EXPECT_EQ(label, "pick(left cupboard)");
        const CliResult sim = runCli({"simulate", "--trajectory", (out / (id + ".csv")).string()});
        EXPECT_EQ(sim.exitCode, 0) << id << "\n" << sim.out;
        EXPECT_TRUE(contains(sim.out, "labeled pick(left cupboard)")) << sim.out;
        EXPECT_TRUE(contains(sim.out, "+ holding(salt)")) << sim.out;
    }
    // The variations moved the salt: their scenes differ from the authored one.
    EXPECT_NE(readFile(out / "demo_000.scene.json"), readFile(out / "demo_001.scene.json"));

    // A second run adds to the folder under new names and keeps the labels there.
    const CliResult more = runCli({"author", "--keyframes", pickSalt(), "--out", out.string()});
    ASSERT_EQ(more.exitCode, 0) << more.err;
    EXPECT_TRUE(contains(more.out, "wrote demo_005 (1 demo)")) << more.out;
    EXPECT_EQ(nlohmann::json::parse(readFile(out / "labels.json")).size(), 6U);
}

TEST(CliAuthor, VariationsOfARecordedDemonstration) {
    TempDir dir;
    ASSERT_EQ(runCli({"generate", "--per-skill", "1", "--seed", "2", "--skills",
                      "pick(right cupboard)", "--out", (dir / "k").string()})
                  .exitCode,
              0);
    const fs::path out = dir / "varied";
    const CliResult r = runCli({"author", "--from-demo", (dir / "k" / "demo_000.csv").string(),
                                "--variations", "5", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "labeled pick(right cupboard)")) << r.out;
    EXPECT_TRUE(contains(r.out, "variations: kept 5 of")) << r.out;
    for (int i = 0; i < 6; ++i) {
        const std::string csv = (out / ("demo_00" + std::to_string(i) + ".csv")).string();
        const CliResult sim = runCli({"simulate", "--trajectory", csv});
        EXPECT_EQ(sim.exitCode, 0) << csv << "\n" << sim.out;
    }
    const CliResult both = runCli(
        {"author", "--from-demo", "a.csv", "--keyframes", pickSalt(), "--out", out.string()});
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_TRUE(contains(both.err, "give --keyframes FILE or --from-demo CSV")) << both.err;
}

TEST(CliAuthor, AFailingDemoExitsWithTheReasonAndWritesNothing) {
    TempDir dir;
    std::string text = readFile(pickSalt());
    text.replace(text.find("\"closed\""), 8, "\"open\"");
    writeFile(dir / "open.json", text);
    CliResult r = runCli(
        {"author", "--keyframes", (dir / "open.json").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err,
                         "the authored demonstration fails at the end: "
                         "pick(left cupboard) did not happen"))
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));

    text = readFile(pickSalt());
    const std::string last = "{\"time\": 10, \"position\": \"home\"}";
    text.replace(text.find(last), last.size(), "{\"time\": 10, \"position\": [0.3, 0, 2.6]}");
    writeFile(dir / "far.json", text);
    r = runCli(
        {"author", "--keyframes", (dir / "far.json").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "the robot cannot follow between keys[5] and keys[6]")) << r.err;
    EXPECT_TRUE(contains(r.err, "out of reach")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliAuthor, BadKeyframesNameTheFieldAndUsageErrors) {
    TempDir dir;
    std::string text = readFile(pickSalt());
    text.replace(text.find("\"salt\""), 6, "\"salz\"");
    writeFile(dir / "salz.json", text);
    CliResult r = runCli(
        {"author", "--keyframes", (dir / "salz.json").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "unknown object 'salz' (the scene has: tomato")) << r.err;
    EXPECT_TRUE(contains(r.err, "keys[1].object")) << r.err;
    writeFile(dir / "broken.json", "{\"format\": \"skillbench-keyframes\",\n  \"keys\": [}\n");
    r = runCli(
        {"author", "--keyframes", (dir / "broken.json").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "broken.json:2:")) << r.err;
    r = runCli({"author", "--keyframes", pickSalt(), "--out", (dir / "out").string(), "--label",
                "stir(pot)"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "'stir(pot)' is no skill")) << r.err;
    r = runCli({"author", "--keyframes", pickSalt(), "--out", (dir / "out").string(),
                "--variations", "2", "--seed", "-1"});
    EXPECT_EQ(r.exitCode, 2);
    r = runCli({"author", "--keyframes", pickSalt()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--out")) << r.err;
}

TEST(CliAuthor, VariationsThatKeepNothingSayWhy) {
    TempDir dir;
    const CliResult r = runCli({"author", "--keyframes", pickSalt(), "--variations", "3", "--tries",
                                "6", "--noise", "0.05", "--out", (dir / "o").string()});
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.err, "no variation was kept: kept 0 of 6 tries; rejected: ")) << r.err;
    // The authored demo itself is kept.
    EXPECT_TRUE(fs::exists(dir / "o" / "demo_000.csv"));
}

}  // namespace
}  // namespace sb::test
