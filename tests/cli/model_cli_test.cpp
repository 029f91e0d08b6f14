// skillbench-cli train / encode / decode on a small generated CSV dataset.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"
#include "tests/cli/shape_demos.h"

namespace sb::test {
namespace {

TEST(ModelCli, TrainPrintsProgressSummaryAndAssignment) {
    TempDir dir;
    writeShapeDemos(dir);
    const std::string model = (dir / "m.sbmodel").string();
    const CliResult r =
        runCli({"train", "--data", (dir / "data").string(), "--codes", "3", "--iterations", "400",
                "--seed", "2", "--progress", "100", "--warmup", "100", "--out", model});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 4u + 1u + 6u) << r.out;
    EXPECT_EQ(out[0].rfind("iteration 100/400", 0), 0u) << out[0];
    EXPECT_EQ(out[4].rfind("trained: iterations=400 seconds=", 0), 0u) << out[4];
    EXPECT_TRUE(contains(out[4], " it_per_s=")) << out[4];
    EXPECT_TRUE(contains(out[4], " loss=")) << out[4];
    EXPECT_EQ(out[5].rfind("s0_0 ", 0), 0u) << out[5];

    // encode prints the same assignment for the same data.
    const CliResult e = runCli({"encode", "--model", model, "--data", (dir / "data").string()});
    ASSERT_EQ(e.exitCode, 0) << e.err;
    const auto enc = lines(e.out);
    ASSERT_EQ(enc.size(), 6u);
    for (size_t i = 0; i < 6; ++i) EXPECT_EQ(enc[i], out[5 + i]);
}

TEST(ModelCli, DecodePrintsCsvAndForcedAssignmentIsUsed) {
    TempDir dir;
    writeShapeDemos(dir);
    writeFile(dir / "labels.json",
              R"({"s0_0": 1, "s0_1": 1, "s0_2": 1, "s1_0": 0, "s1_1": 0, "s1_2": 0})");
    const std::string model = (dir / "m.sbmodel").string();
    const CliResult r =
        runCli({"train", "--data", (dir / "data").string(), "--codes", "2", "--iterations", "300",
                "--assign", (dir / "labels.json").string(), "--out", model});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto out = lines(r.out);
    EXPECT_EQ(out[out.size() - 6], "s0_0 1");
    EXPECT_EQ(out[out.size() - 1], "s1_2 0");

    const CliResult d = runCli({"decode", "--model", model, "--code", "1", "--samples", "5"});
    ASSERT_EQ(d.exitCode, 0) << d.err;
    const auto csv = lines(d.out);
    ASSERT_EQ(csv.size(), 6u);
    EXPECT_EQ(csv[0], "t,x,y,sigma_x,sigma_y");
    EXPECT_EQ(csv[1].rfind("0,", 0), 0u);
    EXPECT_EQ(csv[5].rfind("1,", 0), 0u);
}

TEST(ModelCli, BadModelFileAndBadCodeAreReported) {
    TempDir dir;
    writeFile(dir / "bad.sbmodel", "not a model");
    const CliResult r =
        runCli({"decode", "--model", (dir / "bad.sbmodel").string(), "--code", "0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "bad.sbmodel")) << r.err;
    EXPECT_TRUE(contains(r.err, "not a skillbench model")) << r.err;
    const CliResult u = runCli({"train", "--data", (dir / "x").string()});
    EXPECT_EQ(u.exitCode, 2);
    EXPECT_TRUE(contains(u.err, "--out")) << u.err;
}

}  // namespace
}  // namespace sb::test
