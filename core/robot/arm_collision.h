// The links of an arm against the fixtures of a kitchen, on FCL geometry: what every replay and
// plan run checks an IK solution with before it draws or runs it.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "core/robot/kinematics.h"
#include "core/sim/scene.h"

namespace sb {

struct ArmHit {
    std::string link;     // of the arm
    std::string fixture;  // of the scene
};

// A link may touch a fixture this deep before it counts: a cylinder drawn around a joint
// housing grazing a shelf edge is not a robot inside the furniture.
inline constexpr double kArmContactTolerance = 0.005;  // m

// Checks the chain's moving links (KinematicChain::movingVisuals: boxes, cylinders, spheres,
// meshes) against the scene's fixtures with the robot standing at the scene's base pose. Objects
// are left out: the gripper's contact with them is the execution's to judge (sim/execution.h).
// Not thread-safe (one per thread); the chain must outlive it.
class ArmCollision {
public:
    ArmCollision(const KinematicChain& chain, const KitchenScene& scene);
    ~ArmCollision();
    ArmCollision(const ArmCollision&) = delete;
    ArmCollision& operator=(const ArmCollision&) = delete;

    // The first link found inside a fixture at joint values q, or nothing when the arm is clear.
    std::optional<ArmHit> hit(const Eigen::VectorXd& q) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sb
