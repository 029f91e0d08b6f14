// Benchmarks of demo authoring: one drag update (IK from the last pose, arm links against the
// fixtures, gripper against fixtures and objects) on the bundled UR10, target <= 5 ms median;
// and 100 variations of a pick executed and filtered, target <= 10 s.
#include <benchmark/benchmark.h>

#include "core/robot/pose_follower.h"
#include "core/sim/keyframes.h"
#include "core/sim/variations.h"

namespace {

const sb::KitchenScene& scene() {
    static const sb::KitchenScene s = sb::loadDefaultScene();
    return s;
}

// A drag to and fro in front of the left cupboard, 2 mm per update, as a mouse moves a handle.
void BM_DragUpdate(benchmark::State& state) {
    const sb::RobotModel robot = sb::loadUrdf(sb::defaultRobotPath());
    const sb::KinematicChain chain(robot, "base_link", "tcp");
    sb::PoseFollower follower(chain, scene());
    sb::CollisionWorld world(scene());
    const sb::WorldState start = sb::initialState(scene());
    for (std::size_t i = 0; i < scene().objects.size(); ++i) {
        world.setObject(static_cast<int>(i), &start.objects[i].pose);
    }
    Eigen::Isometry3d target = scene().robot.home.isometry();
    const Eigen::Vector3d step(0.0, 0.002, -0.001);
    int k = 0, refused = 0;
    for (auto _ : state) {
        target.translation() += (k++ / 100) % 2 == 0 ? step : -step;
        const sb::FollowResult r = follower.moveTo(target, &world);
        refused += !r.ok;
        benchmark::DoNotOptimize(r.joints.data());
    }
    state.counters["refused"] = benchmark::Counter(refused, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_DragUpdate)->Unit(benchmark::kMillisecond);

// The pick of the salt from the left cupboard, its grasp keys relative to the salt.
constexpr const char* kPickSalt = R"json({
  "format": "skillbench-keyframes", "version": 1, "label": "pick(left cupboard)",
  "keys": [
    {"time": 0, "position": "home", "gripper": "open"},
    {"time": 3, "object": "salt", "position": [-0.18, 0, 0.06]},
    {"time": 4.5, "object": "salt", "position": [0, 0, 0.06]},
    {"time": 5.3, "object": "salt", "position": [0, 0, 0.06], "gripper": "closed"},
    {"time": 5.8, "object": "salt", "position": [0, 0, 0.08]},
    {"time": 7.3, "object": "salt", "position": [-0.18, 0, 0.08]},
    {"time": 10, "position": "home"}]})json";

// 100 tries: the salt moved in the cupboard, 1 mm of noise, each run and judged.
void BM_PickVariations100(benchmark::State& state) {
    const sb::AuthoredDemo demo = sb::parseKeyframes(kPickSalt, "pick_salt.json", scene());
    sb::CollisionWorld world(scene());
    const sb::AuthoredRun run = sb::runAuthored(scene(), world, demo);
    sb::VariationOptions options;
    options.count = 100;
    options.tries = 100;
    options.noise = 0.001;
    std::size_t kept = 0;
    for (auto _ : state) {
        const sb::VariationReport report = sb::makeVariations(scene(), demo, run.trace, options);
        kept = report.kept.size();
        benchmark::DoNotOptimize(kept);
    }
    state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_PickVariations100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
