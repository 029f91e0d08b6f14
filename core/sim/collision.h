// Collision checks of the gripper and of objects against the kitchen, on FCL geometry.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/scene.h"

namespace sb {

struct CollisionHit {
    enum class Kind { Fixture, Object };
    Kind kind = Kind::Fixture;
    int index = -1;    // into scene.fixtures or scene.objects
    std::string name;  // of what was hit
};

// Objects are shrunk by this much on every side so that an object resting on a shelf, or two
// objects standing side by side, do not count as touching.
inline constexpr double kCollisionSkin = 0.001;
// A held object may press this far into something before it counts as a collision: a grasp
// closes on an object standing on a shelf, and the hand's small tremor must not fail it.
inline constexpr double kHeldContactTolerance = 0.005;

// The fixtures of a scene plus the objects currently standing in it, in an FCL broad-phase
// tree. Objects that are held, in the pot or absent are not in the tree. Built once per scene,
// then updated as objects move; not thread-safe (one per thread). The scene must outlive it.
class CollisionWorld {
public:
    explicit CollisionWorld(const KitchenScene& scene);
    ~CollisionWorld();
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;

    // Puts object i into the tree at pose (world frame, object frame at its bottom center), or
    // takes it out when pose is nullptr.
    void setObject(int i, const Pose* pose);
    void removeAllObjects();

    // What the gripper (palm and two open fingers) at this TCP pose (world) would touch.
    std::optional<CollisionHit> gripperHit(const Eigen::Isometry3d& tcp) const;
    // What object i at this pose would touch, itself excluded.
    std::optional<CollisionHit> objectHit(int i, const Eigen::Isometry3d& pose) const;
    // The same for object i held in the gripper, with kHeldContactTolerance.
    std::optional<CollisionHit> heldObjectHit(int i, const Eigen::Isometry3d& pose) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sb
