// Benchmark: executing one 200-step demonstrator trajectory in the kitchen with every collision
// check (gripper and held object against fixtures and objects). Target: <= 1 ms median.
#include <benchmark/benchmark.h>

#include "core/sim/demonstrator.h"
#include "core/sim/execution.h"

namespace {

const sb::KitchenScene& scene() {
    static const sb::KitchenScene s = sb::loadDefaultScene();
    return s;
}

// Picking from the cupboard moves the gripper and then a held object through the most
// geometry: one demo per skill, cycled.
const std::vector<sb::GeneratedDemo>& demos() {
    static const std::vector<sb::GeneratedDemo> d =
        sb::generateDemos(scene(), sb::kitchenSkills(scene()), 1, 42);
    return d;
}

// Everything a caller pays: building the collision world from the scene, then executing.
void BM_ExecuteTrajectoryFresh(benchmark::State& state) {
    const auto& all = demos();
    std::size_t i = 0;
    int ok = 0;
    for (auto _ : state) {
        const sb::GeneratedDemo& d = all[i++ % all.size()];
        const sb::ExecutionTrace t = sb::execute(scene(), d.start, d.trajectory);
        ok += t.success;
        benchmark::DoNotOptimize(t.after.held);
    }
    state.counters["success"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
    state.counters["steps"] = static_cast<double>(all.front().trajectory.size());
}
BENCHMARK(BM_ExecuteTrajectoryFresh)->Unit(benchmark::kMicrosecond);

// Reusing one collision world across executions (a planner checking many candidates).
void BM_ExecuteTrajectoryReused(benchmark::State& state) {
    const auto& all = demos();
    sb::CollisionWorld world(scene());
    std::size_t i = 0;
    for (auto _ : state) {
        const sb::GeneratedDemo& d = all[i++ % all.size()];
        const sb::ExecutionTrace t = sb::execute(scene(), world, d.start, d.trajectory);
        benchmark::DoNotOptimize(t.after.held);
    }
}
BENCHMARK(BM_ExecuteTrajectoryReused)->Unit(benchmark::kMicrosecond);

void BM_GenerateDemo(benchmark::State& state) {
    const auto skills = sb::kitchenSkills(scene());
    std::uint64_t seed = 0;
    for (auto _ : state) {
        const sb::GeneratedDemo d = sb::generateDemo(scene(), skills[seed % skills.size()], seed);
        ++seed;
        benchmark::DoNotOptimize(d.trajectory.samples.data());
    }
}
BENCHMARK(BM_GenerateDemo)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
