// The arm following a tool pose that an author moves (dragging a handle, pressing keys): IK from
// where the arm is, checked against the kitchen, and why not when it cannot follow.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/robot/arm_collision.h"
#include "core/robot/arm_path.h"
#include "core/sim/collision.h"

namespace sb {

struct FollowResult {
    bool ok = false;
    Eigen::VectorXd joints;  // the arm after the move: the new joints, or the last valid ones
    std::string reason;      // why not, when !ok ("forearm_link would be inside the counter")
};

// Holds references: chain and scene must outlive it. Not thread-safe.
class PoseFollower {
public:
    PoseFollower(const KinematicChain& chain, const KitchenScene& scene);

    // Moves the tool point to `tcp` (world frame) from the current joints the way a replay moves
    // from one sample to the next (IK, no joint jumps more than ArmPathOptions::maxJointStep, no
    // link inside a fixture) and, with `world`, with the gripper clear of its fixtures and
    // standing objects. On failure the arm stays where it was. With `jump`, the arm may move
    // to any configuration first (a pose set from a key or an undo, not a drag).
    FollowResult moveTo(const Eigen::Isometry3d& tcp, const CollisionWorld* world = nullptr,
                        bool jump = false);

    const Eigen::VectorXd& joints() const { return joints_; }
    // Back to the scene's home posture.
    void reset();

private:
    const KinematicChain& chain_;
    const KitchenScene& scene_;
    ArmCollision arm_;
    Eigen::VectorXd home_;
    Eigen::VectorXd joints_;
};

}  // namespace sb
