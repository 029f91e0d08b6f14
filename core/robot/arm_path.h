// A trajectory of tool poses turned into a joint path the arm can follow: IK sample by sample,
// continuous, in the configuration family the arm starts in, and clear of the kitchen.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/robot/arm_collision.h"
#include "core/robot/kinematics.h"

namespace sb {

struct EeTrajectory;

struct ArmPathOptions {
    IkOptions ik;
    // No joint may move more than this from the last drawn sample (rad); more is a jump the
    // replay would teleport through, so the sample counts as unreachable.
    double maxJointStep = 0.5;
    // Restarts for a sample the descent from the last one cannot solve: from random joints within
    // maxJointStep of the last sample.
    int restarts = 12;
    // Whether the arm may move anywhere before the first sample (a replay, a step starting at
    // home): the first sample takes the solution nearest the seed, and when the path does not
    // get through, it is tried again from the other configurations of its first pose. Without,
    // the first sample is held to maxJointStep from the seed like any other.
    bool freeStart = true;
};

struct TrajectoryIk {
    // One per sample: the joints to draw. An unreachable sample keeps the last reachable one's
    // (the seed before any), so no drawn frame has a link inside a fixture or a jump.
    std::vector<Eigen::VectorXd> joints;
    std::vector<int> unreachable;      // sample indices, ascending
    std::vector<std::string> reasons;  // one per unreachable sample, e.g. "forearm_link in counter"
    int collisions = 0;                // unreachable samples whose only IK solutions hit a fixture
    double maxPositionError = 0.0;     // of the best attempt, over every sample
    double maxOrientationError = 0.0;
    double maxJointStep = 0.0;  // largest joint change between consecutive drawn samples
};

// IK of each target seeded by the last reachable sample (the first by `seed`). A sample is
// reachable when IK meets the tolerances, no joint jumps more than maxJointStep and (with a
// world) no moving link is inside a fixture. With freeStart, of the configurations the path can
// start in, the one nearest the seed that reaches the most samples.
TrajectoryIk solveTrajectoryIk(const KinematicChain& chain,
                               const std::vector<Eigen::Isometry3d>& targets,
                               const Eigen::VectorXd& seed, const ArmPathOptions& options = {},
                               const ArmCollision* world = nullptr);
// The same with the TCP pose of every sample as its target.
TrajectoryIk solveTrajectoryIk(const KinematicChain& chain, const EeTrajectory& trajectory,
                               const Eigen::VectorXd& seed, const ArmPathOptions& options = {},
                               const ArmCollision* world = nullptr);

// The joints the arm starts a scene's demonstrations from: IK of the scene's home tool pose
// seeded by homePosture (elbow up for the UR10), clear of the fixtures. homePosture itself when
// the home pose cannot be reached that way.
Eigen::VectorXd sceneHomePosture(const KinematicChain& chain, const KitchenScene& scene,
                                 const ArmCollision& world);

}  // namespace sb
