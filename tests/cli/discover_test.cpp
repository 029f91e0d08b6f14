// skillbench-cli discover: a tiny fold end to end, resuming a finished folder, Ctrl+C,
// and usage errors.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/cli/cli_runner.h"
#include "tests/cli/shape_demos.h"

namespace sb::test {
namespace {

// The two shapes' demos and their labels.
void writeDemos(const TempDir& dir) {
    nlohmann::json labels;
    for (const std::string& id : writeShapeDemos(dir)) labels[id] = id[1] == '0' ? "bump" : "ramp";
    writeFile(dir / "labels.json", labels.dump());
}

std::vector<std::string> tinyDiscover(const TempDir& dir, const std::string& sizes = "2,3",
                                      const std::string& seeds = "2",
                                      const std::string& jobs = "2") {
    return {
        "discover", "--data", (dir / "data").string(), "--sizes", sizes,      "--seeds", seeds,
        "--jobs",   jobs,     "--iterations",          "300",     "--latent", "16",      "--hidden",
        "32",       "--out",  (dir / "out").string()};
}

int countLinesStartingWith(const std::string& text, const std::string& start) {
    int n = 0;
    for (const std::string& line : lines(text)) n += line.rfind(start, 0) == 0;
    return n;
}

TEST(DiscoverCli, TinyFoldWritesReportModelsAndTable) {
    TempDir dir;
    writeDemos(dir);
    std::vector<std::string> args = tinyDiscover(dir);
    args.insert(args.end(), {"--truth", (dir / "labels.json").string()});
    const CliResult r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_EQ(countLinesStartingWith(r.out, "run "), 4) << r.out;
    EXPECT_TRUE(contains(r.out, "run 4/4 K=")) << r.out;
    EXPECT_TRUE(contains(r.out, "skill count: ")) << r.out;
    EXPECT_TRUE(contains(r.out, "selected (consensus): run ")) << r.out;
    EXPECT_TRUE(contains(r.out, "paper's rule (lowest-loss): run ")) << r.out;
    EXPECT_TRUE(contains(r.out, "  skill 0: ")) << r.out;
    const std::vector<std::string> out = lines(r.out);
    const auto table = std::find_if(out.begin(), out.end(), [](const std::string& l) {
        return l.rfind("perfect clustering", 0) == 0;
    });
    ASSERT_NE(table, out.end()) << r.out;
    EXPECT_TRUE(contains(*(table - 1), "K=2")) << *(table - 1);
    EXPECT_TRUE(contains(*(table - 1), "K=3")) << *(table - 1);
    EXPECT_TRUE(contains(*table, "/2")) << *table;
    EXPECT_EQ((table + 1)->rfind("accuracy", 0), 0u);
    EXPECT_EQ((table + 2)->rfind("ARI", 0), 0u);

    for (const char* f :
         {"report.json", "selected.model", "skills.model", "runs/k2_s1.model", "runs/k3_s2.model"})
        EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
    const nlohmann::json report = nlohmann::json::parse(readFile(dir / "out" / "report.json"));
    ASSERT_EQ(report["runs"].size(), 4u);
    EXPECT_TRUE(report["runs"][0]["assignment"].contains("s1_2"));
    EXPECT_TRUE(report["retrained"].get<bool>());
    EXPECT_EQ(report["metrics"].size(), 2u);
}

TEST(DiscoverCli, ResumingAFinishedFolderRedoesNothing) {
    TempDir dir;
    writeDemos(dir);
    std::vector<std::string> args = tinyDiscover(dir);
    ASSERT_EQ(runCli(args).exitCode, 0);
    const std::string before = readFile(dir / "out" / "report.json");
    const auto skillsTime = std::filesystem::last_write_time(dir / "out" / "skills.model");
    args.push_back("--resume");
    const CliResult r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(countLinesStartingWith(r.out, "run "), 0) << r.out;
    EXPECT_TRUE(contains(r.out, "resuming: 4 of 4 runs already finished")) << r.out;
    EXPECT_TRUE(contains(r.out, "not retrained")) << r.out;
    EXPECT_EQ(nlohmann::json::parse(readFile(dir / "out" / "report.json"))["runs"],
              nlohmann::json::parse(before)["runs"]);
    EXPECT_EQ(std::filesystem::last_write_time(dir / "out" / "skills.model"), skillsTime);

    // Other sizes cannot reuse the folder; the error names report.json and the field.
    std::vector<std::string> other = tinyDiscover(dir, "2,4");
    other.push_back("--resume");
    const CliResult bad = runCli(other);
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(contains(bad.err, "report.json")) << bad.err;
    EXPECT_TRUE(contains(bad.err, "settings.sizes[1]")) << bad.err;
    // So cannot other decoder time features.
    std::vector<std::string> timed = args;
    timed.insert(timed.end(), {"--time-features", "8"});
    const CliResult badTimed = runCli(timed);
    EXPECT_EQ(badTimed.exitCode, 1);
    EXPECT_TRUE(contains(badTimed.err, "settings.training.model.timeFeatures")) << badTimed.err;
}

// Runs that diverge are listed as FAILED with their reason; when all of them did, nothing is
// selected and the command exits 1 instead of writing a model of NaNs.
TEST(DiscoverCli, ADivergedFoldFailsLoudlyAndSelectsNothing) {
    TempDir dir;
    writeDemos(dir);
    std::vector<std::string> args = tinyDiscover(dir);
    args.insert(args.end(), {"--lr", "1e6"});
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_EQ(countLinesStartingWith(r.out, "run "), 4) << r.out;
    EXPECT_TRUE(contains(r.out, ": FAILED: training diverged at iteration")) << r.out;
    EXPECT_TRUE(contains(r.err, "every run of the fold failed")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "selected.model"));
}

TEST(DiscoverCli, BadInputIsAClearError) {
    TempDir dir;
    writeDemos(dir);
    const CliResult x = runCli(tinyDiscover(dir, "3,x"));
    EXPECT_EQ(x.exitCode, 2);
    EXPECT_TRUE(contains(x.err, "--sizes: 'x' is not a positive integer")) << x.err;
    const CliResult twice = runCli(tinyDiscover(dir, "3,3"));
    EXPECT_EQ(twice.exitCode, 2);
    EXPECT_TRUE(contains(twice.err, "3 is given twice")) << twice.err;
    std::vector<std::string> features = tinyDiscover(dir);
    features.insert(features.end(), {"--time-features", "65"});
    const CliResult many = runCli(features);
    EXPECT_EQ(many.exitCode, 2);
    EXPECT_TRUE(contains(many.err, "--time-features")) << many.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));

    writeFile(dir / "partial.json", R"({"s0_0": "bump"})");
    std::vector<std::string> args = tinyDiscover(dir);
    args.insert(args.end(), {"--truth", (dir / "partial.json").string()});
    const CliResult truth = runCli(args);
    EXPECT_EQ(truth.exitCode, 1);
    EXPECT_TRUE(contains(truth.err, "partial.json")) << truth.err;
    EXPECT_TRUE(contains(truth.err, "s0_1")) << truth.err;
}

// Ctrl+C: the fold stops, keeps what finished, says how to resume and exits with 130.
TEST(DiscoverCli, InterruptKeepsFinishedRunsAndExits130) {
    TempDir dir;
    writeDemos(dir);
    // Far more runs than finish before the signal.
    const std::vector<std::string> args = tinyDiscover(dir, "2,3", "40", "1");
    std::vector<std::string> argv = {SKILLBENCH_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::filesystem::path outFile = dir / "stdout.txt";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        std::vector<char*> cargs;
        for (std::string& a : argv) cargs.push_back(a.data());
        cargs.push_back(nullptr);
        if (!std::freopen(outFile.c_str(), "w", stdout)) _exit(99);
        execv(cargs[0], cargs.data());
        _exit(98);
    }
    // Wait for the first finished run, then interrupt.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!contains(readFile(outFile), "run 1/80") && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const std::string out = readFile(outFile);
    ASSERT_TRUE(WIFEXITED(status)) << out;
    EXPECT_EQ(WEXITSTATUS(status), 130) << out;
    EXPECT_TRUE(contains(out, "stopped: ")) << out;
    EXPECT_TRUE(contains(out, "continue with: skillbench-cli discover ")) << out;
    EXPECT_TRUE(contains(out, " --resume")) << out;
    const nlohmann::json report = nlohmann::json::parse(readFile(dir / "out" / "report.json"));
    EXPECT_GE(report["runs"].size(), 1u);
    EXPECT_LT(report["runs"].size(), 80u);
    EXPECT_FALSE(report.contains("selection"));
}

}  // namespace
}  // namespace sb::test
