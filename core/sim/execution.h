// Executing end-effector trajectories in the kitchen: grasp, release, pour, collisions, trace.
#pragma once

#include <string>
#include <vector>

#include "core/sim/collision.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

struct ExecutionOptions {
    double graspTolerance = 0.02;   // m between the TCP and an object's grasp point (the paper's)
    double closedBelow = 0.5;       // gripper values below this count as closed
    double pourTiltDegrees = 60.0;  // tilt of a held pourable object's axis from vertical
    double maxDrop = 0.05;          // m an object may fall when released onto a support
    bool checkCollisions = true;
};

enum class EventKind {
    Grasp,      // the gripper closed within tolerance of an object: it is now held
    GraspMiss,  // the gripper closed on nothing
    Release,    // the held object was let go onto a support or into the pot
    Pour,       // a held pourable object was tilted over the pot
    Spill,      // a held pourable object was tilted away from the pot (not a failure)
    Collision,  // the gripper or the held object went through something: execution fails
    Fall,       // a released object had nothing close below it: execution fails
};

struct ExecutionEvent {
    double time = 0.0;
    int step = 0;
    EventKind kind = EventKind::Grasp;
    int object = -1;    // the object grasped/released/poured, or the held one that collided
    std::string other;  // what was hit, or where the object landed
    std::string text;   // one readable line
};

struct ExecutionTrace {
    bool success = true;
    int failedStep = -1;
    std::string failure;  // why, when !success
    std::vector<ExecutionEvent> events;
    WorldState before, after;
    SymbolicDiff diff;  // symbolic(after) vs symbolic(before)
};

// Step-by-step execution, for callers that want the state after every sample (replay). Holds
// references: scene and world must outlive it. The world is synced to `start` on construction.
class Execution {
public:
    Execution(const KitchenScene& scene, CollisionWorld& world, const WorldState& start,
              const ExecutionOptions& options = {});

    // Moves to the sample (base frame) and applies its gripper value. Returns false once the
    // execution has failed; later calls do nothing.
    bool step(const EeSample& sample);
    const WorldState& state() const { return state_; }
    bool failed() const { return !trace_.success; }
    ExecutionTrace finish();

private:
    void fail(const EeSample& s, EventKind kind, int object, const std::string& other,
              const std::string& text);
    void event(const EeSample& s, EventKind kind, int object, const std::string& other,
               const std::string& text);
    void grasp(const EeSample& s, const Eigen::Isometry3d& tcp);
    void release(const EeSample& s);
    void checkPour(const EeSample& s);

    const KitchenScene& scene_;
    CollisionWorld& world_;
    ExecutionOptions options_;
    WorldState state_;
    ExecutionTrace trace_;
    Eigen::Isometry3d baseToWorld_;
    int step_ = 0;
    bool closed_ = false;
    bool spilled_ = false;
};

ExecutionTrace execute(const KitchenScene& scene, const WorldState& start,
                       const EeTrajectory& trajectory, const ExecutionOptions& options = {});
// Same, reusing a collision world built for this scene (faster when executing many).
ExecutionTrace execute(const KitchenScene& scene, CollisionWorld& world, const WorldState& start,
                       const EeTrajectory& trajectory, const ExecutionOptions& options = {});

const char* eventKindName(EventKind kind);
// Events one per line ("t=3.20 grasp tomato"), the outcome, and the symbolic difference.
std::string traceText(const KitchenScene& scene, const ExecutionTrace& trace);

}  // namespace sb
