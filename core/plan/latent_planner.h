// The low-level planner: gradient descent (Adam) on a skill's latent vector z, the model's weights
// fixed, until the decoded trajectory meets its target at the contact time.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/sim/demonstrator.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

struct LatentPlanOptions {
    double tolerance = 0.02;  // m: done when the contact point is this close to the target
    int maxIterations = 300;
    double learningRate = 0.05;
    int samples = 100;          // of the decoded trajectory
    double duration = 10.0;     // s the decoded trajectory is played over (models store no span)
    int redetectInterval = 10;  // iterations between searches for the moved contact sample
    // Weight of the path term: the mean squared change of the decoded positions and gripper at
    // pathSamples even times from the skill's own decoding (0: contact only, as in the paper).
    double pathWeight = 0.03;
    int pathSamples = 20;
    double endWeight = 1.0;  // of the first and last positions (home), relative to the contact
    // Weight of the approach term: around the contact (approachWindow of the normalized time on
    // either side) the path keeps the skill's own shape relative to its contact point, across
    // the direction it arrives from. The fingers come down (or in) over the object, not onto it,
    // while the depth of the stroke stays free.
    double approachWeight = 10.0;
    double approachWindow = 0.2;
    int approachSamples = 12;
    // Once the contact is within tolerance, this many more iterations let the path and approach
    // terms settle, the contact now a plain squared distance with weight settleContactWeight;
    // the plan is the last latent found within tolerance. Stopping at the tolerance (0) leaves
    // the approach where the contact's pull dragged it.
    int settleIterations = 100;
    double settleContactWeight = 10.0;
    // Weight of the clearance term (with a PlanScene): at clearanceSamples even times, the
    // squared depth by which points on the gripper come closer than their radius to an obstacle,
    // evaluated every clearanceInterval iterations (the last gradient is reused in between).
    double clearanceWeight = 30.0;
    int clearanceSamples = 40;
    int clearanceInterval = 4;
};

// A solid the planned gripper keeps clear of, robot base frame: a box (half extents) or a
// cylinder along its z axis (half = radius, radius, half height).
struct Obstacle {
    ShapeKind kind = ShapeKind::Box;
    Eigen::Isometry3d center = Eigen::Isometry3d::Identity();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

// A sphere on the gripper, tool frame.
struct GripperPoint {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    double radius = 0.0;
};

// What the latent planner knows of the scene: the obstacles, and the gripper as spheres placed
// with the tool orientation the skills keep (the home orientation).
struct PlanScene {
    std::vector<Obstacle> obstacles;
    std::vector<GripperPoint> gripper;
    Eigen::Quaterniond toolOrientation = Eigen::Quaterniond::Identity();  // base frame
};

// The kitchen's fixtures and the objects standing in `state` (not the held one), robot base
// frame; the gripper's fingers and palm as spheres of their half width.
PlanScene planScene(const KitchenScene& scene, const WorldState& state);

struct LatentPlan {
    Eigen::VectorXd z;             // the adjusted latent
    double contactTime = 0.0;      // normalized [0, 1]: where the decoded gripper changes state
                                   // (the mid-point for pour)
    double residual = 0.0;         // m between the contact point and the target, after planning
    double initialResidual = 0.0;  // the same before planning (z = the skill's code)
    int iterations = 0;
    bool reached = false;     // residual <= tolerance
    EeTrajectory trajectory;  // decoded from z, robot base frame
};

// Starts from `start` (a skill's code vector) and moves the decoded mean position at the contact
// time onto `target` (robot base frame): the object's grasp point for a pick, the tool point over
// the place position for a place, the pour point for a pour. Throws sb::Error when
// the model lacks the position or gripper channels. With `scene`, the path also keeps the
// gripper clear of its obstacles (LatentPlanOptions::clearanceWeight).
LatentPlan planLatent(const VqCnmp& model, const Eigen::VectorXd& start, SkillAction action,
                      const Eigen::Vector3d& target, const LatentPlanOptions& options = {},
                      const PlanScene* scene = nullptr);

}  // namespace sb
