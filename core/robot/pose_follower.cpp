// Following an authored tool pose with the arm.
#include "core/robot/pose_follower.h"

namespace sb {

PoseFollower::PoseFollower(const KinematicChain& chain, const KitchenScene& scene)
    : chain_(chain), scene_(scene), arm_(chain, scene) {
    home_ = sceneHomePosture(chain, scene, arm_);
    joints_ = home_;
}

void PoseFollower::reset() { joints_ = home_; }

FollowResult PoseFollower::moveTo(const Eigen::Isometry3d& tcp, const CollisionWorld* world,
                                  bool jump) {
    FollowResult out;
    out.joints = joints_;
    const Eigen::Isometry3d target = scene_.baseToWorld().inverse() * tcp;
    ArmPathOptions options;
    options.freeStart = jump;
    const TrajectoryIk ik = solveTrajectoryIk(chain_, {target}, joints_, options, &arm_);
    if (!ik.unreachable.empty()) {
        out.reason = ik.reasons.front();
        return out;
    }
    if (world != nullptr) {
        if (const auto hit = world->gripperHit(tcp)) {
            out.reason = "the gripper would be inside the " + hit->name;
            return out;
        }
    }
    joints_ = ik.joints.front();
    out.joints = joints_;
    out.ok = true;
    return out;
}

}  // namespace sb
