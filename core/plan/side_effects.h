// Side effects of a plan: what it changes in the kitchen that its goal did not ask for.
//
// An object's place is the region it stands at, the pot, the hand or nowhere (the facts at, in
// and holding; a move between two slots of one region changes none of them), and whether it was
// poured. Comparing the final state with the start, per object:
//   - "put into the pot": it ends in the pot, was not there at the start, and the goal does not
//     put it there (in(o, pot), every ... in pot). Irreversible: nothing comes out of the pot.
//   - "poured into the pot": it ends poured, was not at the start, and the goal does not pour it.
//     Irreversible too.
//   - "moved": its place differs from the start, though it meets every condition the goal sets on
//     it there (or the goal sets none): a blocker left elsewhere, an object left in the hand. An
//     object the goal needs to change (a condition on it fails at the start) may end anywhere
//     that meets the goal, except in the pot when the goal did not ask for that.
// The symbolic planner minimizes irreversible side effects first, then moved ones, then steps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/plan/goal.h"
#include "core/plan/plan_step.h"

namespace sb {

enum class SideEffectKind : std::uint8_t { Moved, IntoPot, Poured };

struct SideEffect {
    SideEffectKind kind = SideEffectKind::Moved;
    int object = -1;
    // "bean can moved from right cupboard to left of stove", "potato put into the pot",
    // "salt poured into the pot", "salt picked up from left cupboard and still held".
    std::string text;
};

// The side effects of ending in `end` after starting in `start`, object by object in scene
// order. The goal's quantifiers range over the objects present at the start.
std::vector<SideEffect> sideEffects(const KitchenScene& scene, const WorldState& start,
                                    const WorldState& end, const Goal& goal);

// The texts of the side effects of running `plan` from `start` (up to its first step that cannot
// run): for any plan, the symbolic planner's or an LLM's.
std::vector<std::string> planSideEffects(const KitchenScene& scene, const WorldState& start,
                                         const Plan& plan, const Goal& goal);

}  // namespace sb
