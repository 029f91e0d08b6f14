// skillbench-cli eval low-level: a tiny run end to end prints the table and keeps its
// work folder when asked; bad options are usage errors.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"

namespace sb::test {
namespace {

TEST(EvalLowLevelCli, TinyRunPrintsTheTableAndKeepsTheWorkFolder) {
    const TempDir dir;
    const CliResult r =
        runCli({"eval", "low-level", "--demos-per-skill", "1", "--trials", "2", "--mode",
                "self-supervised", "--discovery-seeds", "1", "--iterations", "300", "--jobs", "1",
                "--seed", "3", "--work", (dir / "work").string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    for (const char* text : {"n=1 labels:", "n=1 self-supervised pick-up: ", "self-supervised",
                             "pick-up", "place", "retrieve", "cook", "mean residual (cm)"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
    EXPECT_EQ(r.out.find("unsupervised "), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "work/n1/discovery/skills.model"));
    EXPECT_TRUE(std::filesystem::exists(dir / "work/n1/data/labels.json"));
}

// The unsupervised mode plans on its own discovery model with time features; --time-features 0
// plans on the discovery's selected model instead.
TEST(EvalLowLevelCli, UnsupervisedModelHasItsOwnTimeFeatures) {
    for (const char* features : {"8", "0"}) {
        const CliResult r =
            runCli({"eval", "low-level", "--demos-per-skill", "1", "--trials", "1", "--mode",
                    "unsupervised", "--discovery-seeds", "1", "--iterations", "300", "--jobs", "1",
                    "--seed", "3", "--time-features", features});
        ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
        const bool own = std::string(features) == "8";
        EXPECT_EQ(r.out.find("n=1: training the unsupervised model with 8 time features") !=
                      std::string::npos,
                  own)
            << r.out;
        EXPECT_EQ(r.out.find("n=1 unsupervised model labels:") != std::string::npos, own) << r.out;
        EXPECT_NE(r.out.find("n=1 unsupervised cook: "), std::string::npos) << r.out;
        EXPECT_EQ(r.out.find("\nself-supervised "), std::string::npos) << r.out;
    }
}

TEST(EvalLowLevelCli, BadOptionsAreUsageErrors) {
    const CliResult mode = runCli({"eval", "low-level", "--mode", "supervised"});
    EXPECT_EQ(mode.exitCode, 2);
    EXPECT_NE(mode.err.find("'supervised' is neither"), std::string::npos) << mode.err;
    const CliResult n = runCli({"eval", "low-level", "--demos-per-skill", "1,0"});
    EXPECT_EQ(n.exitCode, 2);
    EXPECT_NE(n.err.find("'0' is not a positive integer"), std::string::npos) << n.err;
    const CliResult weight = runCli({"eval", "low-level", "--path-weight", "-1"});
    EXPECT_EQ(weight.exitCode, 2);
    EXPECT_NE(weight.err.find("--path-weight"), std::string::npos) << weight.err;
    const CliResult features = runCli({"eval", "low-level", "--time-features", "-1"});
    EXPECT_EQ(features.exitCode, 2);
    EXPECT_NE(features.err.find("--time-features"), std::string::npos) << features.err;
}

}  // namespace
}  // namespace sb::test
