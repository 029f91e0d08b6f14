// A trajectory replayed in the kitchen: the world after every sample (a grasped object follows
// the gripper), and the scene description at any moment of it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/render/robot_visuals.h"
#include "core/render/scene_description.h"
#include "core/robot/kinematics.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

// The paths drawn beside a replay: the demonstrations thin (grey beside a mean, one colour each
// without), the decoded mean thick, sigma as a band around the mean (one radius per mean
// sample, in metres; empty for none).
struct ReplayPaths {
    std::vector<EeTrajectory> demos;
    EeTrajectory mean;
    std::vector<double> sigma;
};

// The arm's joints at q plus the fingers opened as the gripper marker's are at `gripper`.
JointValues armJointValues(const RobotModel& robot, const KinematicChain& chain,
                           const Eigen::VectorXd& q, const GripperSpec& spec, double gripper);
// The robot a replay draws: `robot`, or the bundled UR10 when null (null when it did not load).
std::shared_ptr<const RobotModel> replayRobot(std::shared_ptr<const RobotModel> robot);

class KitchenReplay {
public:
    // Runs `played` from `start` once, keeping the world after each sample, and solves IK for
    // every sample (robot/arm_path.h: from the scene's home posture, continuous, no link inside
    // a fixture) so the arm can be drawn. The gripper's collisions with the world are not
    // checked: a replay shows what the trajectory does even where execution would stop.
    // `robot` null: the bundled UR10. A robot without a chain from its root to its default tip
    // is not drawn; the gripper marker stands in for it.
    // `segments`: the samples where a new motion begins (a plan's steps, ascending); at each
    // the arm may change configuration, as the executor lets it between steps.
    KitchenReplay(KitchenScene scene, const WorldState& start, EeTrajectory played,
                  ReplayPaths paths = {}, std::shared_ptr<const RobotModel> robot = nullptr,
                  std::vector<std::size_t> segments = {});

    std::size_t samples() const { return played_.size(); }
    const EeTrajectory& played() const { return played_; }
    // Seconds from the first sample to the last.
    double duration() const;
    // The sample at normalized time t in [0, 1] (clamped), nearest in time.
    std::size_t sampleAt(double t) const;
    const WorldState& stateAt(std::size_t sample) const { return states_[sample]; }
    // The normalized time at which each segment (plan step) begins; empty without segments.
    std::vector<double> segmentStarts() const;
    // The segment playing at normalized time t; -1 without segments.
    int segmentAt(double t) const;

    // Whether the arm is drawn; false when the robot had no usable chain.
    bool hasRobot() const { return chain_.has_value(); }
    // Why no arm is drawn (the bundled robot did not load, no chain to the tip); empty with one.
    const std::string& armProblem() const { return armProblem_; }
    // Joint values at a sample (empty without a robot). An unreachable sample keeps the values
    // of the last reachable one.
    const JointValues& jointsAt(std::size_t sample) const { return joints_[sample]; }
    // Indices of the samples the arm cannot follow (out of reach, a link inside a fixture, a
    // joint jump), ascending; they are drawn with the arm in red where it was last clear.
    const std::vector<int>& unreachableSamples() const { return unreachable_; }
    // Why the arm cannot follow this sample ("forearm_link would be inside the counter"); empty
    // when it can.
    std::string unreachableReason(std::size_t sample) const;
    // How many of them IK reaches, but only with a link inside a fixture.
    int collisionSamples() const { return collisions_; }

    // Kitchen, robot at the sample (plus the gripper marker at the target where the sample is
    // unreachable or no robot is drawn) and the paths. The camera frames the whole kitchen.
    SceneDescription describe(double t) const;

private:
    void solveJoints();
    JointValues jointValues(const Eigen::VectorXd& q, double gripper) const;
    void addPaths(SceneDescription& out) const;

    KitchenScene scene_;
    EeTrajectory played_;
    ReplayPaths paths_;
    std::vector<std::size_t> segments_;
    WorldState start_;
    std::vector<WorldState> states_;  // one per sample of played_
    std::shared_ptr<const RobotModel> robot_;
    std::optional<KinematicChain> chain_;
    std::vector<JointValues> joints_;  // one per sample of played_ when there is a chain
    std::vector<int> unreachable_;
    std::vector<std::string> reasons_;  // one per unreachable sample
    int collisions_ = 0;
    JointValues home_;
    std::string armProblem_;
};

}  // namespace sb
