// A dataset turned into what the network trains on: standardized float columns per demo.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/model/model_config.h"

namespace sb {

struct TrainingData {
    std::vector<std::string> channels;
    std::vector<std::string> ids;
    Standardization stats;               // the dataset's, or computed here when it has none
    PoseMap poseMap;                     // the dataset's, handed on to the model
    Eigen::VectorXd span;                // per channel: see channelSpan
    Eigen::VectorXd sigmaFloor;          // per channel, standardized units
    std::vector<Eigen::MatrixXf> demos;  // (1 + D) x samples: [t; standardized values]
};

// Throws sb::Error naming the demo (and row) for empty, mis-shaped or non-finite
// data.
TrainingData prepareTrainingData(const Dataset& dataset, const ModelConfig& config);

// max - min of each channel over all samples of the demos ((1 + D) x samples: [t; values]).
Eigen::VectorXd channelRange(const std::vector<Eigen::MatrixXf>& demos);

// How the discovery measures a difference in each channel: the standardized amount that counts
// as one unit of distance. Poses are measured physically, over the workspace's extent L (the
// largest position range, in metres): position in metres; orientation as the angle between two
// orientations times a lever arm of kOrientationLever (a quaternion part moves by about half
// the angle); the gripper by its travel (0 closed .. 1 open, so closing weighs as much as a move
// across the workspace). A plain channel is measured over its own robust range (5th to 95th
// percentile) and weighted so that all of them together weigh at most kPlainWeight of one
// position axis: a force, a temperature or a joint reading cannot outweigh the pose. Without pose
// channels every channel is measured over its own robust range.
Eigen::VectorXd channelSpan(const Dataset& dataset, const Standardization& stats);
inline constexpr double kOrientationLever = 0.1;  // metres
inline constexpr double kPlainWeight = 0.1;

// Mean and standard deviation per channel over all samples; a (near-)constant channel gets
// scale 1 so it is only shifted.
Standardization standardizationOf(const std::vector<Demonstration>& demos, int channels);

}  // namespace sb
