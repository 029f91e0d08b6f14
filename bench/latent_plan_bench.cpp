// Benchmark: one latent plan step (planLatent from a skill's code to a fresh demo's target) on a
// self-supervised model of the default kitchen, and the parts of one of its iterations.
// Target: <= 20 ms median per plan call.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "core/data/ground_truth.h"
#include "core/data/importer.h"
#include "core/model/trainer.h"
#include "core/plan/latent_planner.h"
#include "core/sim/demonstrator.h"

namespace {

const sb::KitchenScene& scene() {
    static const sb::KitchenScene s = sb::loadDefaultScene();
    return s;
}

// 4 demos per skill of the default kitchen, trained 6000 iterations with code = skill and the
// planning model's settings (as the self-supervised retrain does), in about two seconds.
const sb::VqCnmp& model() {
    static const sb::VqCnmp m = [] {
        const auto dir = std::filesystem::temp_directory_path() /
                         ("latent_plan_bench_" + std::to_string(::getpid()));
        sb::writeKitchenDataset(dir, 4, 1);
        const sb::Dataset data = sb::importDataset(dir).dataset;
        const sb::GroundTruth truth = sb::loadGroundTruth(dir / "labels.json");
        std::filesystem::remove_all(dir);
        const std::vector<sb::SkillSpec> skills = sb::kitchenSkills(scene());
        sb::TrainConfig train;
        train.iterations = 6000;
        for (const sb::Demonstration& d : data.demos) {
            const std::string& label = truth.skillOf.at(d.id);
            for (std::size_t k = 0; k < skills.size(); ++k)
                if (sb::skillLabel(scene(), skills[k]) == label) train.assignment.push_back(int(k));
        }
        sb::ModelConfig config;
        config.codes = int(skills.size());
        sb::usePlanningModel(config, train);
        return sb::train(data, config, train, 1).model;
    }();
    return m;
}

struct Case {
    int code;
    sb::SkillAction action;
    Eigen::Vector3d target;  // base frame
};

// One unseen demo per skill (another seed): its contact point is the target.
const std::vector<Case>& cases() {
    static const std::vector<Case> c = [] {
        std::vector<Case> out;
        const std::vector<sb::SkillSpec> skills = sb::kitchenSkills(scene());
        const Eigen::Isometry3d toBase = scene().baseToWorld().inverse();
        const auto demos = sb::generateDemos(scene(), skills, 1, 99);
        for (std::size_t k = 0; k < demos.size(); ++k) {
            const sb::GeneratedDemo& d = demos[k];
            Eigen::Vector3d tcp = d.target;
            if (d.skill.action == sb::SkillAction::Place) tcp += scene().objects[d.object].grasp;
            Eigen::Vector3d target = toBase * tcp;
            if (d.skill.action == sb::SkillAction::Pour)  // still over the pot mid-tilt
                target = d.trajectory.samples[d.trajectory.size() * 575 / 1000].position;
            out.push_back({int(k), d.skill.action, target});
        }
        return out;
    }();
    return c;
}

// Arg: the path weight in thousandths (30: the default; 0: no path term, the ends still held).
void BM_LatentPlanCall(benchmark::State& state) {
    const sb::VqCnmp& m = model();
    const auto& all = cases();
    sb::LatentPlanOptions options;
    options.pathWeight = double(state.range(0)) / 1000.0;
    std::size_t i = 0;
    double iterations = 0, reached = 0, residual = 0;
    for (auto _ : state) {
        const Case& c = all[i++ % all.size()];
        const sb::LatentPlan p = sb::planLatent(m, m.code(c.code), c.action, c.target, options);
        iterations += p.iterations;
        reached += p.reached;
        residual += p.residual;
        benchmark::DoNotOptimize(p.trajectory.samples.data());
    }
    const double n = double(state.iterations());
    state.counters["iterations"] = iterations / n;
    state.counters["reached"] = reached / n;
    state.counters["residual_cm"] = 100.0 * residual / n;
}
BENCHMARK(BM_LatentPlanCall)->Arg(30)->Arg(0)->Unit(benchmark::kMillisecond);

// The same calls with the clearance term, as the executor plans: the kitchen's fixtures as
// obstacles (the objects taken away, since the targets come from other scenes' demos).
void BM_LatentPlanCallInScene(benchmark::State& state) {
    const sb::VqCnmp& m = model();
    const auto& all = cases();
    sb::WorldState empty = sb::initialState(scene());
    for (sb::ObjectState& o : empty.objects) o.status = sb::ObjectStatus::Absent;
    const sb::PlanScene planned = sb::planScene(scene(), empty);
    std::size_t i = 0;
    double reached = 0;
    for (auto _ : state) {
        const Case& c = all[i++ % all.size()];
        reached += sb::planLatent(m, m.code(c.code), c.action, c.target, {}, &planned).reached;
    }
    state.counters["reached"] = benchmark::Counter(reached, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LatentPlanCallInScene)->Unit(benchmark::kMillisecond);

// The gradients of one iteration: Arg 1 = the contact point, 20 = the path term (x, y, z and
// gripper at 20 times).
void BM_LatentPlanGradient(benchmark::State& state) {
    const sb::VqCnmp& m = model();
    const Eigen::VectorXd z = m.code(0);
    const Eigen::VectorXd times = sb::VqCnmp::evenTimes(int(state.range(0)));
    const std::vector<int> channels =
        state.range(0) == 1 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 1, 2, 7};
    const Eigen::MatrixXd targets = Eigen::MatrixXd::Zero(times.size(), channels.size());
    Eigen::VectorXd grad;
    for (auto _ : state)
        benchmark::DoNotOptimize(m.meanLossGradient(z, times, channels, targets, grad));
}
BENCHMARK(BM_LatentPlanGradient)->Arg(1)->Arg(20)->Unit(benchmark::kMicrosecond);

// Finding the contact sample again: a decode of the 100-sample trajectory.
void BM_LatentPlanRedetect(benchmark::State& state) {
    const sb::VqCnmp& m = model();
    const Eigen::VectorXd z = m.code(0), times = sb::VqCnmp::evenTimes(100);
    for (auto _ : state) benchmark::DoNotOptimize(m.decode(z, times).mean.data());
}
BENCHMARK(BM_LatentPlanRedetect)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
