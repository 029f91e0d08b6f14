// The random trials of the low-level evaluation: a start world and the steps of one task, each
// step a skill, its object and where the tool point must be at the contact time.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <vector>

#include "core/eval/low_level_eval.h"
#include "core/sim/scene.h"
#include "core/sim/world_state.h"
#include "core/util/rng.h"

namespace sb {

struct TrialStep {
    SkillSpec skill;
    int object = -1;
    Eigen::Vector3d tcp;  // world: where the tool point must be at the contact time
};

struct Trial {
    WorldState start;
    std::vector<TrialStep> steps;
};

// Trial `index` of `task`: random regions, objects and positions within the regions' demo
// areas; Cook alternates an ingredient placed in the pot (even) and a pourable poured (odd).
Trial makeTrial(const KitchenScene& scene, LowLevelTask task, Rng& rng, int index);

}  // namespace sb
