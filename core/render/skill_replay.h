// A discovered skill as a kitchen replay: its decoded mean played by the robot, next to the
// demonstrations that formed it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/discovery/discovery.h"
#include "core/model/vq_cnmp.h"
#include "core/render/kitchen_replay.h"

namespace sb {

// Throws sb::Error saying why when the model or the dataset has no position channels (the pose
// map made none) or the skill has no decoding. Without orientation the map's fixed one is used.
// `channels`: the model's, which the decoded mean's columns follow. The decoded mean is played over
// the members' mean duration, from sb::replayStart (holding an object for a place or a pour), by
// `robot` (null: the bundled UR10).
std::shared_ptr<const KitchenReplay> skillReplay(const KitchenScene& scene, const Dataset& dataset,
                                                 const DiscoveredSkill& skill,
                                                 const std::vector<std::string>& channels,
                                                 std::shared_ptr<const RobotModel> robot = nullptr);

// Demonstrations as a replay: the first of `demos` (indices into the dataset) played by `robot`
// (null: the bundled UR10) from sb::replayStart, every one of them drawn as a path. Each is
// thinned to at most `maxSamples` evenly spaced samples (the last kept), so IK stays quick.
// Throws sb::Error when the pose map gives no position.
std::shared_ptr<const KitchenReplay> demoReplay(const KitchenScene& scene, const Dataset& dataset,
                                                const std::vector<int>& demos,
                                                std::size_t maxSamples,
                                                std::shared_ptr<const RobotModel> robot = nullptr);

// The two halves of demoReplay: the demos' paths (quick: each thinned to `maxSamples`; throws
// like demoReplay), and the replay of the first path with the arm's IK (the slow half, which
// the GUI runs on a worker thread).
ReplayPaths demoPaths(const Dataset& dataset, const std::vector<int>& demos,
                      std::size_t maxSamples);
std::shared_ptr<const KitchenReplay> demoReplay(const KitchenScene& scene, ReplayPaths paths,
                                                std::shared_ptr<const RobotModel> robot = nullptr);

// The skill's decoded mean as a base-frame trajectory over its members' mean duration (1 s for
// a member without one), as the replay, the snapshot grid and the labelers play it. Throws
// sb::Error when the skill has no decoding or `channels` (the model's) hold no position.
EeTrajectory playedSkillTrajectory(const Dataset& dataset, const DiscoveredSkill& skill,
                                   const std::vector<std::string>& channels);

// The decoded mean of `code` as a base-frame trajectory of `samples` samples over `duration`
// seconds (models store no time span), through the model's pose map. Throws
// sb::Error naming the channels when the model has no position.
EeTrajectory decodedSkillTrajectory(const VqCnmp& model, int code, int samples, double duration);

}  // namespace sb
