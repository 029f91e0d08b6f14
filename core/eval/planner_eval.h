// The symbolic planner alone over the task suite (what `skillbench-cli eval planner` reports):
// per initial kitchen its plan's length, validity, side effects and planning time, and those
// figures over the suite.
#pragma once

#include <string>
#include <vector>

#include "core/plan/symbolic_planner.h"
#include "core/plan/task_suite.h"

namespace sb {

struct PlannerTrial {
    std::string task;   // the task's id
    int variation = 0;  // 0-based
    bool found = false;
    bool valid = false;  // the plan reaches the goal (planFailure is empty)
    int length = 0;      // actions
    int sideEffects = 0;
    int irreversible = 0;  // of which objects put into the pot or poured
    bool settled = false;  // the search settled for the shortest plans (sideEffectStates)
    std::vector<std::string> sideEffectTexts;
    int expanded = 0;      // states the search took off its open list
    double seconds = 0.0;  // planSymbolic's wall time
    std::string failure;   // when not found
};

// Every variation of every task (of the ids in `only`, when not empty), planned with `options`.
// Throws InputError for a variation the scene cannot hold (see variationScene).
std::vector<PlannerTrial> planTaskSuite(const KitchenScene& scene, const std::vector<Task>& suite,
                                        const PlannerOptions& options,
                                        const std::vector<std::string>& only = {});

struct PlannerFigures {
    int trials = 0;
    int found = 0;
    int valid = 0;
    int lengthTotal = 0;
    double lengthMedian = 0.0;
    int lengthMax = 0;
    int sideEffects = 0;
    int plansWithSideEffects = 0;
    int irreversible = 0;
    int plansWithIrreversible = 0;
    int settled = 0;
    double secondsMean = 0.0;
    double secondsMedian = 0.0;
    double secondsMax = 0.0;
    std::string slowest;  // "task #variation" of secondsMax
    int expandedMax = 0;
};

// Lengths and side effects over the plans found; times over all trials.
PlannerFigures plannerFigures(const std::vector<PlannerTrial>& trials);

}  // namespace sb
