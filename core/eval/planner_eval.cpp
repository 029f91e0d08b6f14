// The symbolic planner timed and its plans checked and counted over the task suite.
#include "core/eval/planner_eval.h"

#include <algorithm>
#include <chrono>

#include "core/plan/side_effects.h"

namespace sb {
namespace {

PlannerTrial planTrial(const KitchenScene& scene, const Task& task, int variation,
                       const PlannerOptions& options) {
    const KitchenScene kitchen = variationScene(scene, task, variation);
    const Goal goal = taskGoal(kitchen, task);
    const WorldState start = initialState(kitchen);
    PlannerTrial trial;
    trial.task = task.id;
    trial.variation = variation;
    const auto begin = std::chrono::steady_clock::now();
    const PlanResult r = planSymbolic(kitchen, start, goal, options);
    trial.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    trial.found = r.found;
    trial.expanded = r.expanded;
    trial.settled = !r.sideEffectsUnavoidable;
    trial.failure = r.failure;
    if (!r.found) return trial;
    trial.valid = planFailure(kitchen, start, r.plan, goal).empty();
    trial.length = static_cast<int>(r.plan.size());
    for (const SideEffect& e :
         sideEffects(kitchen, start, planRun(kitchen, start, r.plan).back(), goal)) {
        ++trial.sideEffects;
        trial.irreversible += e.kind != SideEffectKind::Moved;
        trial.sideEffectTexts.push_back(e.text);
    }
    return trial;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

}  // namespace

std::vector<PlannerTrial> planTaskSuite(const KitchenScene& scene, const std::vector<Task>& suite,
                                        const PlannerOptions& options,
                                        const std::vector<std::string>& only) {
    std::vector<PlannerTrial> out;
    for (const Task& task : suite) {
        if (!only.empty() && std::find(only.begin(), only.end(), task.id) == only.end()) continue;
        for (std::size_t v = 0; v < task.variations.size(); ++v)
            out.push_back(planTrial(scene, task, static_cast<int>(v), options));
    }
    return out;
}

PlannerFigures plannerFigures(const std::vector<PlannerTrial>& trials) {
    PlannerFigures f;
    std::vector<double> lengths;
    std::vector<double> seconds;
    for (const PlannerTrial& t : trials) {
        ++f.trials;
        seconds.push_back(t.seconds);
        f.secondsMean += t.seconds;
        if (t.seconds >= f.secondsMax) {
            f.secondsMax = t.seconds;
            f.slowest = t.task + " #" + std::to_string(t.variation + 1);
        }
        f.expandedMax = std::max(f.expandedMax, t.expanded);
        if (!t.found) continue;
        ++f.found;
        f.valid += t.valid;
        lengths.push_back(t.length);
        f.lengthTotal += t.length;
        f.lengthMax = std::max(f.lengthMax, t.length);
        f.sideEffects += t.sideEffects;
        f.plansWithSideEffects += t.sideEffects > 0;
        f.irreversible += t.irreversible;
        f.plansWithIrreversible += t.irreversible > 0;
        f.settled += t.settled;
    }
    if (f.trials > 0) f.secondsMean /= f.trials;
    f.lengthMedian = median(lengths);
    f.secondsMedian = median(seconds);
    return f;
}

}  // namespace sb
