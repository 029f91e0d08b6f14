// End-effector trajectories (t, position, orientation, gripper) and their CSV form.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/pose_map.h"

namespace sb {

// One sample, in the robot base frame. gripper: 1 = open ... 0 = closed.
struct EeSample {
    double t = 0.0;  // seconds
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    double gripper = 1.0;
};

struct EeTrajectory {
    std::vector<EeSample> samples;
    bool hasGripper = true;  // false: made from data without a gripper (every sample open)

    std::size_t size() const { return samples.size(); }
};

// The demonstrator's columns, in this order.
const std::vector<std::string>& trajectoryColumns();  // t,x,y,z,qx,qy,qz,qw,gripper

// CSV text with a header row, 9 significant digits.
std::string trajectoryCsv(const EeTrajectory& trajectory);

// Reads CSV text with (at least) the nine columns in any order. Throws InputError naming the file,
// line and column for missing columns, non-numbers, zero quaternions, time going backwards.
EeTrajectory parseTrajectoryCsv(std::string_view text, const std::filesystem::path& file);
EeTrajectory loadTrajectoryCsv(const std::filesystem::path& file);

// Builds a trajectory from a samples x channels matrix with the given channel names (as models
// decode it), reading the pose channels import made (poseLayout): a position is needed; without
// an orientation every sample has the map's fixed one (defaultApproach() when it gives none),
// without a gripper it stays open. Throws sb::Error when there is no position.
// The default kitchen's robot home orientation in its base frame: the approach from above that a
// position-only log is replayed with (identity when the scene cannot be read).
const Eigen::Quaterniond& defaultApproach();

EeTrajectory trajectoryFromMatrix(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                  const std::vector<std::string>& channels,
                                  const PoseMap* map = nullptr);

}  // namespace sb
