// Labeling one decoded skill: the offline labeler or a VLM shown the skill's snapshot grid. The
// one call the CLI's `label` and the GUI's Label all both make.
#pragma once

#include <memory>
#include <optional>
#include <stop_token>

#include "core/project/labels.h"
#include "core/render/snapshot_grid.h"
#include "core/robot/robot_model.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/vlm/vlm_client.h"

namespace sb {

struct LabelingOptions {
    // nullopt: the offline labeler; else the VLM to ask.
    std::optional<ProviderConfig> vlm;
    // Rows, columns, cell size and view of the grid sent to a VLM.
    GridOptions grid;
    // The robot drawn in the grid; null: the bundled UR10.
    std::shared_ptr<const RobotModel> robot;
};

// The current time as ISO 8601 UTC, "2026-12-13T20:15:00Z".
std::string utcTimestamp();

// A proposal for skill `skillId` whose decoded mean is `played` (robot base frame). Offline runs
// sb::labelOffline. A VLM gets the environment frame and the grid of the replay from
// sb::replayStart, with labelSchema(scene) and the prompts of resources/prompts; an answer that
// names no schema entry gives a proposal whose text is the raw answer and action empty.
// Throws VlmError (Cancelled when stop is requested) and RenderError.
LabelProposal proposeLabel(const KitchenScene& scene, int skillId, const EeTrajectory& played,
                           const LabelingOptions& options, std::stop_token stop = {});

}  // namespace sb
