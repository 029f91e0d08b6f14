// The options `render-grid`, `label` and `replay` share: how a skill is played (scene, robot, duration)
// and how its snapshot grid is drawn (rows x columns, cell size, view).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "core/model/vq_cnmp.h"
#include "core/render/snapshot_grid.h"
#include "core/robot/robot_model.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"

namespace sb::cli {

struct SkillRenderSettings {
    GridOptions grid;
    double duration = 1.0;
    KitchenScene scene;
    std::shared_ptr<const RobotModel> robot;  // null: the bundled UR10
};

// --scene, --robot, --package-path, --grid, --view, --size, --duration.
std::vector<OptionSpec> sharedGridOptions();
// Throws UsageError for a bad --grid, --size or --view; loading errors of the scene and robot
// files propagate.
SkillRenderSettings sharedGridSettings(const ParsedArgs& args);

// The code --skill names in `model` (read from `file`); throws UsageError naming the model's
// range when it is not one.
int skillArgument(const ParsedArgs& args, const VqCnmp& model, const std::string& file);

// The skill's decoded mean (100 samples by default, as discover decodes); the error of a model
// without pose channels names `file`.
EeTrajectory decodedSkill(const VqCnmp& model, const std::string& file, int skill, double duration,
                          int samples = 100);

}  // namespace sb::cli
