// `skillbench-cli render-grid`: the grid and environment PNGs of a skill of a model
// trained on generated kitchen demos, and the errors for bad options and models.
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "tests/cli/cli_runner.h"
#include "tests/cli/kitchen_model.h"
#include "tests/cli/shape_demos.h"

namespace sb::test {
namespace {

class RenderGridCli : public KitchenModelTest {};

TEST_F(RenderGridCli, WritesAGridOfRowsByColumnsCellsAndTheEnvironmentBesideIt) {
    const CliResult r = runCli({"render-grid", "--model", model(), "--skill", "1", "--grid", "2x3",
                                "--size", "160x120", "--view", "top", "--out", path("g.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const cv::Mat grid = cv::imread(path("g.png"));
    ASSERT_FALSE(grid.empty());
    EXPECT_EQ(grid.cols, 480);
    EXPECT_EQ(grid.rows, 240);
    const cv::Mat environment = cv::imread(path("g-environment.png"));
    ASSERT_FALSE(environment.empty());
    EXPECT_EQ(environment.size(), cv::Size(640, 480));
    EXPECT_TRUE(contains(r.out, "(480x240)")) << r.out;
}

TEST_F(RenderGridCli, EnvironmentOptionChoosesItsFile) {
    const CliResult r =
        runCli({"render-grid", "--model", model(), "--skill", "0", "--grid", "1x2", "--size",
                "80x60", "--out", path("h.png"), "--environment", path("env.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(cv::imread(path("h.png")).size(), cv::Size(160, 60));
    EXPECT_FALSE(cv::imread(path("env.png")).empty());
    EXPECT_FALSE(std::filesystem::exists(path("h-environment.png")));
}

TEST_F(RenderGridCli, BadOptionsAreUsageErrors) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--grid", "2by3"}, "--grid 2by3"},
        {{"--grid", "0x3"}, "--grid 0x3"},
        {{"--size", "160x"}, "--size 160x"},
        {{"--view", "sideways"}, "--view sideways"},
    };
    for (const auto& [extra, message] : cases) {
        std::vector<std::string> args = {"render-grid", "--model", model(),        "--skill",
                                         "0",           "--out",   path("bad.png")};
        args.insert(args.end(), extra.begin(), extra.end());
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << message << r.err;
        EXPECT_TRUE(contains(r.err, message)) << r.err;
    }
    const CliResult r =
        runCli({"render-grid", "--model", model(), "--skill", "7", "--out", path("bad.png")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "has skills 0 to 1")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("bad.png")));
}

TEST_F(RenderGridCli, ModelWithoutPoseChannelsIsARuntimeErrorNamingTheChannel) {
    TempDir shapes;
    writeShapeDemos(shapes);
    const std::string m = (shapes / "s.model").string();
    ASSERT_EQ(runCli({"train", "--data", (shapes / "data").string(), "--codes", "2", "--iterations",
                      "20", "--out", m})
                  .exitCode,
              0);
    const CliResult r =
        runCli({"render-grid", "--model", m, "--skill", "0", "--out", path("none.png")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, m + ": the model cannot be replayed: no position among the "
                                    "channels x,y"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "--position")) << r.err;
}

}  // namespace
}  // namespace sb::test
