// The labels a user can give a skill: every action at every region of the scene that the
// kitchen can perform, e.g. "pick(left cupboard)"; free text is allowed besides these.
#pragma once

#include <string>
#include <vector>

#include "core/project/labels.h"
#include "core/sim/scene.h"

namespace sb {

// pick/place/pour x regions, in that order, keeping what sb::parseSkillLabel accepts.
std::vector<std::string> labelSchema(const KitchenScene& scene);
// The schema of the built-in kitchen (the project does not store a scene yet).
const std::vector<std::string>& defaultLabelSchema();

// A human label for `text`: action and location filled when text is a schema entry.
SkillLabel makeHumanLabel(const std::string& text, const std::vector<std::string>& schema);

}  // namespace sb
