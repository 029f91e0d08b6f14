// The symbolic planner: A* over world states with the action model of plan_step.h, returning a
// shortest plan for a goal or the reason there is none; and checking a given plan.
#pragma once

#include <stop_token>
#include <string>
#include <vector>

#include "core/plan/goal.h"
#include "core/plan/plan_step.h"

namespace sb {

struct PlannerOptions {
    int maxStates = 200000;  // states expanded before giving up
};

struct PlanResult {
    bool found = false;
    Plan plan;            // shortest, when found
    std::string failure;  // why there is no plan, when not found
    int expanded = 0;     // states taken off the open list
    // What the plan changes that the goal did not ask for (see side_effects.h), when found.
    std::vector<std::string> sideEffects = {};
};

// A shortest plan (fewest actions) from `start` to a state meeting the goal's conditions, along
// a run that keeps its orders. Explains goals that cannot be met (absent objects, a pot that
// cannot be emptied, more objects than places, ...), running out of states (maxStates) and a
// stop request.
PlanResult planSymbolic(const KitchenScene& scene, const WorldState& start, const Goal& goal,
                        const PlannerOptions& options = {}, std::stop_token stop = {});

// The states a plan goes through, `start` first, up to the first step whose precondition fails.
std::vector<WorldState> planRun(const KitchenScene& scene, const WorldState& start,
                                const Plan& plan);

// Why the plan does not reach the goal from `start`: "step 2, place(tomato, pot): not holding
// tomato (the hand is empty)", or the goal or order it misses; empty when it does.
std::string planFailure(const KitchenScene& scene, const WorldState& start, const Plan& plan,
                        const Goal& goal);

}  // namespace sb
