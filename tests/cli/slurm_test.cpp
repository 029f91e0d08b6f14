// skillbench-cli discover on a real one-node Slurm cluster (tests/support/slurm_cluster.h): the
// fold as a job array equals the local fold; a cancelled task is resubmitted; a task that fails
// every time is reported with its log; --no-wait then --resume; and what bad input gets.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/model/checkpoint.h"
#include "core/util/program.h"
#include "tests/cli/cli_runner.h"
#include "tests/cli/shape_demos.h"
#include "tests/support/slurm_cluster.h"
#include "tests/support/without_seconds.h"

namespace sb::test {
namespace {

// Four runs (K = 2, 3 × two seeds) of the two shapes' demos.
std::vector<std::string> fold(const TempDir& dir, const std::string& out) {
    return {"discover", "--data",   (dir / "data").string(), "--sizes", "2,3", "--seeds", "2",
            "--iterations", "300",  "--latent", "16", "--hidden", "32", "--poll", "0.2",
            "--out", (dir / out).string()};
}

std::vector<std::string> with(std::vector<std::string> args,
                              const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

void expectSameModel(const std::filesystem::path& a, const std::filesystem::path& b) {
    const VqCnmp x = loadModel(a), y = loadModel(b);
    EXPECT_EQ(x.parameters(), y.parameters()) << a << " vs " << b;
    EXPECT_EQ(x.record().iterations, y.record().iterations);
    EXPECT_EQ(x.record().finalLoss.total, y.record().finalLoss.total);
}

std::string jobOf(const std::filesystem::path& out) {
    const nlohmann::json state = nlohmann::json::parse(readFile(out / "slurm.json"));
    return state["tasks"][0][0].get<std::string>();
}

TEST(SlurmCli, AFoldThroughTheArrayEqualsTheLocalFold) {
    const SlurmCluster cluster;
    TempDir dir;
    writeShapeDemos(dir);
    const CliResult local = runCli(with(fold(dir, "local"), {"--jobs", "2"}));
    ASSERT_EQ(local.exitCode, 0) << local.err;
    const CliResult slurm = runCli(with(fold(dir, "slurm"), {"--slurm", "--array-parallelism", "2"}));
    ASSERT_EQ(slurm.exitCode, 0) << slurm.out << slurm.err;
    EXPECT_TRUE(contains(slurm.out, "submitted 4 runs as Slurm job ")) << slurm.out;
    EXPECT_TRUE(contains(slurm.out, "slurm: 4/4 done")) << slurm.out;
    EXPECT_TRUE(contains(slurm.out, "skill count: ")) << slurm.out;
    EXPECT_EQ(withoutSeconds(nlohmann::json::parse(readFile(dir / "slurm" / "report.json"))),
              withoutSeconds(nlohmann::json::parse(readFile(dir / "local" / "report.json"))));
    for (const char* model : {"selected.model", "skills.model", "runs/k2_s1.model",
                              "runs/k2_s2.model", "runs/k3_s1.model", "runs/k3_s2.model"})
        expectSameModel(dir / "slurm" / model, dir / "local" / model);
    const std::string script = readFile(dir / "slurm" / "discover.sbatch");
    EXPECT_TRUE(contains(script, "#SBATCH --array=0-3%2")) << script;
    EXPECT_TRUE(contains(script, "--signal=B:TERM@60")) << script;
    EXPECT_TRUE(std::filesystem::exists(dir / "slurm" / "logs" / (jobOf(dir / "slurm") + "_3.out")));

    // A task run again does nothing; a result that does not parse is redone, not merged.
    const CliResult again = runCli({"discover", "--run-index", "2", "--out", (dir / "slurm").string()});
    EXPECT_EQ(again.exitCode, 0) << again.err;
    EXPECT_TRUE(contains(again.out, "run 2 is already done")) << again.out;
    writeFile(dir / "slurm" / "runs" / "2.json", "{\"size\": 3, \"se");
    const CliResult redone =
        runCli({"discover", "--resume", "--poll", "0.2", "--out", (dir / "slurm").string()});
    ASSERT_EQ(redone.exitCode, 0) << redone.out << redone.err;
    EXPECT_TRUE(contains(redone.out, "1 resubmitted")) << redone.out;
    EXPECT_EQ(nlohmann::json::parse(readFile(dir / "slurm" / "runs" / "2.json"))["seed"], 1);
}

TEST(SlurmCli, RunsPackedIntoTasksGiveTheLocalFoldToo) {
    const SlurmCluster cluster;
    TempDir dir;
    writeShapeDemos(dir);
    ASSERT_EQ(runCli(with(fold(dir, "local"), {"--jobs", "2"})).exitCode, 0);
    // 4 runs, 3 per task: task 0 trains runs 0-2, task 1 run 3.
    const CliResult slurm = runCli(with(fold(dir, "slurm"), {"--slurm", "--runs-per-task", "3"}));
    ASSERT_EQ(slurm.exitCode, 0) << slurm.out << slurm.err;
    const std::string script = readFile(dir / "slurm" / "discover.sbatch");
    EXPECT_TRUE(contains(script, "#SBATCH --array=0-1\n")) << script;
    EXPECT_EQ(nlohmann::json::parse(readFile(dir / "slurm" / "slurm.json"))["tasks"].size(), 2u);
    EXPECT_TRUE(contains(slurm.out, "slurm: 4/4 done")) << slurm.out;
    EXPECT_EQ(withoutSeconds(nlohmann::json::parse(readFile(dir / "slurm" / "report.json"))),
              withoutSeconds(nlohmann::json::parse(readFile(dir / "local" / "report.json"))));
    EXPECT_TRUE(contains(readFile(dir / "slurm" / "logs" / (jobOf(dir / "slurm") + "_0.out")),
                         "run 2 K=3 seed=1"));
}

TEST(SlurmCli, ACancelledTaskIsResubmittedAfterNoWaitAndResume) {
    const SlurmCluster cluster;
    TempDir dir;
    writeShapeDemos(dir);
    const CliResult submitted =
        runCli(with(fold(dir, "out"), {"--slurm", "--array-parallelism", "1", "--no-wait"}));
    ASSERT_EQ(submitted.exitCode, 0) << submitted.err;
    EXPECT_TRUE(contains(submitted.out, "discover --resume --out")) << submitted.out;
    const std::string job = jobOf(dir / "out");
    EXPECT_TRUE(contains(submitted.out, "scancel " + job)) << submitted.out;
    ASSERT_TRUE(runProgram({"scancel", job + "_3"}).ok());
    const CliResult resumed =
        runCli({"discover", "--resume", "--poll", "0.2", "--out", (dir / "out").string()});
    ASSERT_EQ(resumed.exitCode, 0) << resumed.out << resumed.err;
    EXPECT_TRUE(contains(resumed.out, "resubmitted")) << resumed.out;
    EXPECT_TRUE(contains(resumed.out, "skill count: ")) << resumed.out;
    const nlohmann::json state = nlohmann::json::parse(readFile(dir / "out" / "slurm.json"));
    EXPECT_EQ(state["tasks"][3][1], 2) << state.dump();
    EXPECT_NE(state["tasks"][3][0], job) << state.dump();
    EXPECT_EQ(state["tasks"][0][1], 1) << state.dump();
}

TEST(SlurmCli, ATaskThatFailsEveryTimeIsReportedWithItsLog) {
    const SlurmCluster cluster;
    TempDir dir;
    writeShapeDemos(dir);
    // Run 1 (K=2, seed 2) cannot save its model: its file's place is taken by a folder.
    std::filesystem::create_directories(dir / "out" / "runs" / "k2_s2.model" / "x");
    const CliResult r = runCli(with(fold(dir, "out"), {"--slurm", "--retries", "1"}));
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "1 of 4 runs failed on every try")) << r.err;
    const nlohmann::json state = nlohmann::json::parse(readFile(dir / "out" / "slurm.json"));
    const std::string log = (dir / "out" / "logs" /
                             (state["tasks"][1][0].get<std::string>() + "_1.out")).string();
    EXPECT_TRUE(contains(r.err, "run 1 (2 tries), see " + log)) << r.err;
    EXPECT_TRUE(contains(readFile(log), "k2_s2.model")) << readFile(log);
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "report.json"));
}

TEST(SlurmCli, BadInputIsAClearErrorAndWritesNothing) {
    const SlurmCluster cluster;
    TempDir dir;
    writeShapeDemos(dir);
    // A partition the cluster does not have: sbatch's own words, and nothing left in the folder.
    const CliResult refused = runCli(with(fold(dir, "out"), {"--slurm", "--partition", "nosuch"}));
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(contains(refused.err, "sbatch refused the submission")) << refused.err;
    EXPECT_TRUE(contains(refused.err, "nvalid partition")) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "fold.json"));
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "discover.sbatch"));
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "slurm.json"));

    // No sbatch on PATH.
    const std::string path = std::getenv("PATH");
    ::setenv("PATH", "/nonexistent", 1);
    const CliResult missing = runCli(with(fold(dir, "out"), {"--slurm"}));
    ::setenv("PATH", path.c_str(), 1);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.err, "'sbatch' is not on PATH")) << missing.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "fold.json"));

    // A --resume with other settings names fold.json and the field.
    ASSERT_EQ(runCli(with(fold(dir, "out"), {"--slurm", "--no-wait"})).exitCode, 0);
    std::vector<std::string> other = fold(dir, "out");
    other[4] = "2,4";
    const CliResult differs = runCli(with(other, {"--resume"}));
    EXPECT_EQ(differs.exitCode, 2);
    EXPECT_TRUE(contains(differs.err, "fold.json has settings.sizes[1] = 3")) << differs.err;
    // A second submission into the same folder is refused.
    const CliResult twice = runCli(with(fold(dir, "out"), {"--slurm"}));
    EXPECT_EQ(twice.exitCode, 2);
    EXPECT_TRUE(contains(twice.err, "already holds a fold submitted to Slurm")) << twice.err;
}

}  // namespace
}  // namespace sb::test
