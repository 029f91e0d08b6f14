// A trajectory replayed in the kitchen: the world after every sample (a grasped object follows
// the gripper), and the scene description at any moment of it.
#pragma once

#include <vector>

#include "core/render/scene_description.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

// The paths drawn beside a replay: the demonstrations thin, the decoded mean thick, sigma as a
// band around the mean (one radius per mean sample, in metres; empty for none).
struct ReplayPaths {
    std::vector<EeTrajectory> demos;
    EeTrajectory mean;
    std::vector<double> sigma;
};

class KitchenReplay {
public:
    // Runs `played` from `start` once, keeping the world after each sample. Collisions are not
    // checked: a replay shows what the trajectory does even where execution would stop.
    KitchenReplay(KitchenScene scene, const WorldState& start, EeTrajectory played,
                  ReplayPaths paths = {});

    std::size_t samples() const { return played_.size(); }
    // Seconds from the first sample to the last.
    double duration() const;
    // The sample at normalized time t in [0, 1] (clamped), nearest in time.
    std::size_t sampleAt(double t) const;
    const WorldState& stateAt(std::size_t sample) const { return states_[sample]; }

    // Kitchen, gripper at the sample and the paths. The camera frames the whole kitchen.
    SceneDescription describe(double t) const;

private:
    void addPaths(SceneDescription& out) const;

    KitchenScene scene_;
    EeTrajectory played_;
    ReplayPaths paths_;
    WorldState start_;
    std::vector<WorldState> states_;  // one per sample of played_
};

}  // namespace sb
