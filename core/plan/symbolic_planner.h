// The symbolic planner: A* over world states with the action model of plan_step.h, returning the
// plan for a goal that changes least beyond it, or the reason there is none; and checking a given
// plan.
#pragma once

#include <stop_token>
#include <string>
#include <vector>

#include "core/plan/goal.h"
#include "core/plan/plan_step.h"

namespace sb {

struct PlannerOptions {
    int maxStates = 200000;  // states expanded before giving up
    // Fewest side effects first (side_effects.h), then fewest steps; false: fewest steps only,
    // whatever the plan changes on the way.
    bool avoidSideEffects = true;
    // States the search for the fewest side effects may expand; past them it settles for the
    // shortest plans, the one among them with the fewest side effects (proving that no plan
    // changes less can take the whole state space of a full kitchen).
    int sideEffectStates = 20000;
};

struct PlanResult {
    bool found = false;
    Plan plan;            // of least cost, when found
    std::string failure;  // why there is no plan, when not found
    int expanded = 0;     // states taken off the open list
    // What the plan changes that the goal did not ask for (see side_effects.h), when found.
    std::vector<std::string> sideEffects = {};
    // False when the search settled (PlannerOptions::sideEffectStates): a longer plan might
    // change less.
    bool sideEffectsUnavoidable = true;
};

// A plan from `start` to a state meeting the goal's conditions, along a run that keeps its
// orders, of least cost: first the fewest irreversible side effects (objects put into the pot or
// poured that the goal did not ask for), then the fewest objects left moved (a blocker goes to a
// free place rather than into the pot, and is put back when it can be, at the price of more
// steps), then the fewest actions. An irreversible side effect weighs as two moved objects
// (side_effects.h). Exact for that cost (the search's estimate never exceeds it) unless the
// search settles for the shortest plans (sideEffectsUnavoidable is then false).
// Explains goals that cannot be met (absent objects, a pot that cannot be emptied, more objects
// than places, ...), running out of states (maxStates) and a stop request.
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
