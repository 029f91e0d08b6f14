// A discovery fold through Slurm against the same fold on this computer, both by
// skillbench-cli on the default kitchen (10 skills x 4 demos, K = 10, default settings):
// the local fold with --jobs 2, then the fold as a job array on a one-node test cluster
// (tests/support/slurm_cluster.h, 2 CPUs) with --array-parallelism 2. Runs as root (the
// cluster's daemons). `seeds` is the fold's run count, `iterations` each run's (10,000 is the
// default: about 1.5 s a run here), `per_task` the runs one array task trains; the counter `same_report` is 1 when both
// report.json files agree in everything but the seconds and the software, truth metrics
// included (perfect count, selection, skill count).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "core/sim/demonstrator.h"
#include "core/util/program.h"
#include "tests/support/slurm_cluster.h"
#include "tests/support/without_seconds.h"

namespace {

double secondsOf(const std::vector<std::string>& argv) {
    const auto start = std::chrono::steady_clock::now();
    const sb::ProgramRun r = sb::runProgram(argv);
    if (!r.ok()) throw std::runtime_error(argv[0] + ": " + r.message());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_SlurmFold(benchmark::State& state) {
    if (::geteuid() != 0) {
        state.SkipWithError("the test cluster runs as root");
        return;
    }
    const sb::test::SlurmCluster cluster;
    const sb::test::TempDir dir;
    sb::writeKitchenDataset(dir / "kitchen", 4, 1);
    const std::vector<std::string> fold = {
        SKILLBENCH_CLI, "discover", "--data", (dir / "kitchen").string(), "--truth",
        (dir / "kitchen" / "labels.json").string(), "--sizes", "10", "--seeds",
        std::to_string(state.range(0)), "--iterations", std::to_string(state.range(1)),
        "--poll", "0.5"};
    auto into = [&](const char* out, std::vector<std::string> more) {
        std::vector<std::string> argv = fold;
        argv.insert(argv.end(), more.begin(), more.end());
        argv.insert(argv.end(), {"--out", (dir / out).string()});
        return argv;
    };
    double local = 0, slurm = 0;
    bool same = true;
    for (auto _ : state) {
        std::filesystem::remove_all(dir / "local");
        std::filesystem::remove_all(dir / "slurm");
        local = secondsOf(into("local", {"--jobs", "2"}));
        slurm = secondsOf(into("slurm", {"--slurm", "--array-parallelism", "2", "--runs-per-task",
                                         std::to_string(state.range(2))}));
        state.SetIterationTime(slurm);
        same = same && sb::test::withoutSeconds(nlohmann::json::parse(
                           sb::test::readFile(dir / "local" / "report.json"))) ==
                           sb::test::withoutSeconds(nlohmann::json::parse(
                               sb::test::readFile(dir / "slurm" / "report.json")));
    }
    state.counters["local_s"] = local;
    state.counters["slurm_over_local"] = slurm / local;
    state.counters["same_report"] = same ? 1 : 0;
}
BENCHMARK(BM_SlurmFold)
    ->Args({40, 10000, 1})
    ->Args({100, 10000, 1})
    ->Args({40, 30000, 1})
    ->Args({40, 10000, 2})
    ->Args({40, 10000, 4})
    ->ArgNames({"seeds", "iterations", "per_task"})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
