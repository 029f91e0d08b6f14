// One task of the suite run end to end (what `skillbench-cli eval tasks` reports): in each of
// its first N initial kitchens, plan the goal, check the plan against the symbolic model, run it
// with the labeled skills, then check the goal.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/plan/executor.h"
#include "core/plan/symbolic_planner.h"
#include "core/plan/task_suite.h"
#include "core/project/labels.h"
#include "core/robot/kinematics.h"

namespace sb {

// The high-level planner under test (symbolic, or an LLM behind it): a plan, or why there is none.
using GoalPlanner = std::function<PlanResult(const KitchenScene&, const WorldState&, const Goal&)>;

// The labeled skills a run plans with (see SkillLibrary).
struct TaskSkills {
    const VqCnmp& model;
    const std::vector<SkillLabel>& labels;
    const std::vector<int>& codeOfSkill;  // empty: code = id
};

struct TaskTrial {
    int variation = 0;                        // 0-based, of the task's initial kitchens
    LengthClass length = LengthClass::Short;  // of the trial's shortest plan, whoever planned
    bool valid = false;                       // the plan reaches the goal in the symbolic model
    bool executed = false;                    // and ran in the kitchen through to the goal
    std::string failure;  // "no valid plan: ..." or the executor's reason; empty on success
};

// The task in its first `trials` kitchens (all of them when it has fewer). An empty `planner`
// is the symbolic one (fewest side effects, then fewest steps). The length class is that of the
// shortest plan, side effects ignored, whoever planned. Throws InputError for a variation the
// scene cannot hold (see variationScene).
std::vector<TaskTrial> runTaskTrials(const KitchenScene& scene, const Task& task, int trials,
                                     const GoalPlanner& planner, const TaskSkills& skills,
                                     const KinematicChain& arm,
                                     const ExecutorOptions& options = {});

}  // namespace sb
