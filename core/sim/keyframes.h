// Authored demonstrations: keyframes (pose, gripper, time) in a scene, their file, the motion
// through them and its run in the simulator.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/execution.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

// Where the tool point goes at `time`. The position is in the world frame, or, with `object`,
// an offset in world axes from that object's frame (its bottom centre) where it stands at the
// start, so the key moves with the object; with `region`, from the region's centre at its
// support height. The orientation is the gripper's in the world frame.
struct Keyframe {
    double time = 0.0;  // s from the start
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    double gripper = 1.0;  // 1 open ... 0 closed
    std::string object;
    std::string region;

    bool operator==(const Keyframe&) const = default;
};

struct AuthoredDemo {
    std::vector<Keyframe> keys;
    std::string label;   // the skill it shows, e.g. "pick(left cupboard)"; may be empty
    double rate = 20.0;  // samples per second of the motion
};

// Reads a keyframes file (docs/formats.md): JSON errors with line and column, fields by path
// ("keys[2].time"). Names of objects and regions are checked by checkKeyframes.
AuthoredDemo parseKeyframes(std::string_view text, const std::filesystem::path& file,
                            const KitchenScene& scene);
AuthoredDemo loadKeyframes(const std::filesystem::path& file, const KitchenScene& scene);
std::string keyframesJsonText(const AuthoredDemo& demo);

// Throws InputError naming the file and key when a key's object or region is not in the scene
// (listing those that are) or follows an object that is held at the start, or when the label
// is no skill of the scene.
void checkKeyframes(const AuthoredDemo& demo, const KitchenScene& scene,
                    const std::filesystem::path& file);

// A key within 15 cm of the grasp point of an object standing in `start` (only object `only`,
// when given) follows the nearest such object: its absolute position becomes relative to it.
void followNearObject(const KitchenScene& scene, const WorldState& start, Keyframe& key,
                      int only = -1);

// A key's tool pose in the world frame in the world `start`.
Eigen::Isometry3d keyPose(const KitchenScene& scene, const WorldState& start, const Keyframe& key);
// The motion through the keys in `start`, minimum jerk between keys (as the demonstrator
// moves), sampled at the demo's rate, in the robot base frame. Needs two keys or more.
EeTrajectory authoredTrajectory(const KitchenScene& scene, const WorldState& start,
                                const AuthoredDemo& demo);

// Keys that make nearly the same motion as a recorded demonstration (base frame, as the
// demonstrator writes it): its first and last samples and every sample where the tool comes to
// rest (a pause, a turn of direction, the end of a minimum-jerk segment, the gripper about to
// change); times as recorded from 0. Run in `scene` from its initial state, the keys within
// 15 cm of the grasp point of the object it grasps follow that object, so variations move them
// with it. Throws sb::Error for a trajectory of fewer than two samples.
AuthoredDemo keysFromDemonstration(const KitchenScene& scene, const EeTrajectory& trajectory,
                                   const std::string& label = {});

// The demo run in the simulator from the scene's initial state; with a label, a run without
// the label's effect fails (requireEffect).
struct AuthoredRun {
    EeTrajectory trajectory;
    ExecutionTrace trace;
};
AuthoredRun runAuthored(const KitchenScene& scene, CollisionWorld& world, const AuthoredDemo& demo);

}  // namespace sb
