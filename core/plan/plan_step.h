// Plan steps (an action on an object at a region) and the symbolic action model that the
// planners and the executor share: preconditions, where a place puts an object, effects.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/sim/demonstrator.h"
#include "core/sim/scene.h"
#include "core/sim/world_state.h"

namespace sb {

// pick(object, region), place(object, region), pour(object, pot). skill.region is where the
// action happens; skills are not object-specific, a step is.
struct PlanStep {
    SkillSpec skill;
    int object = -1;

    bool operator==(const PlanStep&) const = default;
};

using Plan = std::vector<PlanStep>;

// "pick(tomato, right cupboard)".
std::string stepText(const KitchenScene& scene, const PlanStep& step);
// One step per line, numbered from 1, ending with "n. Done".
std::string planText(const KitchenScene& scene, const Plan& plan);

// Why the step cannot run in this state ("tomato is blocked by salt", "the hand is not empty",
// "left of stove has no free place"); empty when it can.
std::string preconditionFailure(const KitchenScene& scene, const WorldState& state,
                                const PlanStep& step);

// Where a place at `region` puts `object`: the world pose of its base (upright, on the region's
// support), or nullopt when the region has no room. The pot always has room.
std::optional<Pose> placePose(const KitchenScene& scene, const WorldState& state, int object,
                              int region);

// The world after the step when it runs as intended. Precondition: preconditionFailure is empty.
WorldState applyStep(const KitchenScene& scene, const WorldState& state, const PlanStep& step);

}  // namespace sb
