// One task of the suite run end to end: plan, symbolic check, execution, goal check.
#include "core/eval/task_eval.h"

#include <algorithm>

#include "core/plan/skill_library.h"

namespace sb {

std::vector<TaskTrial> runTaskTrials(const KitchenScene& scene, const Task& task, int trials,
                                     const GoalPlanner& planner, const TaskSkills& skills,
                                     const KinematicChain& arm, const ExecutorOptions& options) {
    std::vector<TaskTrial> out;
    const int n = std::min(trials, int(task.variations.size()));
    for (int v = 0; v < n; ++v) {
        const KitchenScene kitchen = variationScene(scene, task, v);
        const Goal goal = taskGoal(kitchen, task);
        const WorldState start = initialState(kitchen);
        TaskTrial& trial = out.emplace_back();
        trial.variation = v;
        PlannerOptions fewestSteps;
        fewestSteps.avoidSideEffects = false;
        const PlanResult shortest = planSymbolic(kitchen, start, goal, fewestSteps);
        trial.length = lengthClass(shortest.found ? int(shortest.plan.size()) : 0);
        const PlanResult plan =
            planner ? planner(kitchen, start, goal) : planSymbolic(kitchen, start, goal);
        const std::string invalid =
            plan.found ? planFailure(kitchen, start, plan.plan, goal) : plan.failure;
        if (!invalid.empty()) {
            trial.failure = "no valid plan: " + invalid;
            continue;
        }
        trial.valid = true;
        const SkillLibrary library(kitchen, skills.model, skills.labels, skills.codeOfSkill);
        PlanExecutor executor(kitchen, skills.model, library, arm, options);
        const PlanRun run = executor.run(start, plan.plan, [&](const std::vector<WorldState>& w) {
            return runFailure(kitchen, w, goal);
        });
        trial.executed = run.success;
        trial.failure = run.failure;
    }
    return out;
}

}  // namespace sb
