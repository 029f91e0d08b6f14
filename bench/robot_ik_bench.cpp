// IK time per 6-DoF pose on the bundled UR10: random reachable tool poses from a fixed seed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/robot/arm_path.h"
#include "core/robot/kinematics.h"
#include "core/util/rng.h"

namespace {

void BM_Ur10IkPerPose(benchmark::State& state) {
    const sb::KinematicChain tool(sb::loadUrdf(sb::defaultRobotPath()), "base_link", "tcp");
    sb::Rng rng(5);
    std::vector<Eigen::Isometry3d> targets;
    for (int k = 0; k < 256; ++k) {
        Eigen::VectorXd q(6);
        for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-M_PI, M_PI);
        targets.push_back(tool.forward(q));
    }
    const Eigen::VectorXd seed = sb::homePosture(tool);
    std::size_t k = 0;
    int failed = 0;
    // The target is a median per pose, and a few poses need restarts: time each solve.
    std::vector<double> ms;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        const sb::IkResult r = sb::solveIk(tool, targets[k++ % targets.size()], seed);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        failed += r.success ? 0 : 1;
        benchmark::DoNotOptimize(r.q.data());
    }
    std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
    state.counters["median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
    state.counters["failed"] = failed;
}
BENCHMARK(BM_Ur10IkPerPose)->Unit(benchmark::kMillisecond);

// Trajectory IK as replay uses it: each sample seeded by the previous one.
void BM_Ur10IkTrajectorySample(benchmark::State& state) {
    const sb::KinematicChain tool(sb::loadUrdf(sb::defaultRobotPath()), "base_link", "tcp");
    const Eigen::VectorXd q = sb::homePosture(tool);
    std::vector<Eigen::Isometry3d> path;
    for (int i = 0; i < 400; ++i) {
        Eigen::VectorXd qi = q;
        qi[0] += 0.002 * i;
        qi[1] += 0.001 * i;
        path.push_back(tool.forward(qi));
    }
    for (auto _ : state) {
        const sb::TrajectoryIk r = sb::solveTrajectoryIk(tool, path, q);
        benchmark::DoNotOptimize(r.joints.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(path.size()));
}
BENCHMARK(BM_Ur10IkTrajectorySample)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
