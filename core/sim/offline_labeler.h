// The offline labeler: names a skill from where its trajectory closes, opens and tilts the
// gripper in the kitchen, and from a simulated execution of it; no model, no network.
#pragma once

#include <string>

#include "core/sim/scene.h"
#include "core/sim/trajectory.h"

namespace sb {

struct OfflineLabel {
    std::string label;        // a schema entry, "place(right of stove)"; empty: nothing to say
    std::string action;       // "pick", "place" or "pour"; empty with the label
    std::string location;     // the region's name; empty with the label
    double confidence = 0.0;  // in [0, 1]; 0 with an empty label
    std::string reason;       // one sentence: the events, their regions and times
};

// Labels a trajectory in the robot base frame (a demo, or a skill's decoded mean, which is
// smooth and a little off). Pick where the gripper first closes, place where it opens after
// starting closed, pour into the pot when it stays closed and tilts the held object past 60
// degrees over it. The confidence falls when the event lies outside the region, the motion
// disagrees with the action (not lifted, opened again, tilted while placing) or a simulated
// execution does not show the action or fails. It starts from replayStart(); for a pick, with the
// region cleared and a fitting object standing where the gripper closes. A trajectory without a
// gripper gets no label: the reason says so.
OfflineLabel labelOffline(const KitchenScene& scene, const EeTrajectory& trajectory);

}  // namespace sb
