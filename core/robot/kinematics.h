// Kinematics of a chain from a base link to a tip link: FK, geometric Jacobian, IK.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/robot/robot_model.h"

namespace sb {

struct EeSample;

// The motion of a joint of this type about (or along) its unit axis at `value` (rad or m), in
// the joint frame; identity for a fixed joint.
Eigen::Isometry3d jointMotion(JointType type, const Eigen::Vector3d& axis, double value);

// The joints between two links of a RobotModel. Its variables are the chain's revolute,
// continuous and prismatic joints that mimic nothing; a mimic joint follows its master when the
// master is in the chain and stays at its offset otherwise.
class KinematicChain {
public:
    // Throws InputError naming the robot file when a link is unknown or tip is not below base.
    KinematicChain(const RobotModel& robot, const std::string& base, const std::string& tip);

    int dof() const { return static_cast<int>(names_.size()); }
    const std::vector<std::string>& jointNames() const { return names_; }
    const Eigen::VectorXd& lower() const { return lower_; }
    const Eigen::VectorXd& upper() const { return upper_; }
    const std::string& base() const { return base_; }
    const std::string& tip() const { return tip_; }

    // The tip frame in the base frame.
    Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
    // Every link frame along the chain (base excluded), in the base frame, with their names.
    std::vector<std::pair<std::string, Eigen::Isometry3d>> linkPoses(
        const Eigen::VectorXd& q) const;
    // 6 x dof, linear velocity of the tip origin on top, angular below, in the base frame.
    Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::VectorXd& q) const;
    // Clamps to the joint limits.
    Eigen::VectorXd clamp(const Eigen::VectorXd& q) const;

    // A visual of a link that a joint of the chain moves, with the index of its link in
    // linkPoses(). Links fixed to the base (standing on what the robot is mounted on) have none.
    struct MovingVisual {
        std::size_t link;
        std::string name;  // of the link
        Visual visual;
    };
    const std::vector<MovingVisual>& movingVisuals() const { return visuals_; }

private:
    struct Step {
        Eigen::Isometry3d origin;
        JointType type;
        Eigen::Vector3d axis;
        int variable;  // -1: does not move
        double multiplier;
        double offset;
        std::string child;
    };
    double value(const Step& s, const Eigen::VectorXd& q) const;
    Eigen::Isometry3d motion(const Step& s, const Eigen::VectorXd& q) const;

    std::string base_;
    std::string tip_;
    std::vector<Step> steps_;
    std::vector<std::string> names_;
    std::vector<MovingVisual> visuals_;
    Eigen::VectorXd lower_;
    Eigen::VectorXd upper_;
};

// Elbow up, tool pointing down for a 6-joint arm: the posture the kitchen's UR10 starts a demo
// from, and the seed of its trajectory IK. Zero for other chains; clamped to the limits.
Eigen::VectorXd homePosture(const KinematicChain& chain);

// The tip a chain ends at when the user names none: a link called tcp or tool0 if the robot has
// one, else the last link of the file's tree order (a leaf).
std::string defaultTipLink(const RobotModel& robot);

struct IkOptions {
    double positionTolerance = 1e-5;     // m
    double orientationTolerance = 1e-4;  // rad
    int iterations = 60;                 // per attempt
    int restarts = 20;                   // attempts from random configurations after the seed
    double postureGain = 0.05;           // pull toward `posture` in the task's null space
    std::uint64_t seed = 1;              // of the random restarts
};

struct IkResult {
    Eigen::VectorXd q;
    bool success = false;
    double positionError = 0.0;     // m
    double orientationError = 0.0;  // rad
    int attempts = 0;
};

// Damped least squares (Levenberg-Marquardt damping) on position and orientation, clamped to
// the joint limits; restarts from random configurations when an attempt stalls. `posture`
// (empty: the seed) is the preferred configuration for redundant chains. Returns the best
// attempt when none succeeds.
IkResult solveIk(const KinematicChain& chain, const Eigen::Isometry3d& target,
                 const Eigen::VectorXd& seed, const IkOptions& options = {},
                 const Eigen::VectorXd& posture = {});

// A sample's TCP pose in the robot base frame, the frame trajectories are written in.
Eigen::Isometry3d tcpPose(const EeSample& sample);

}  // namespace sb
