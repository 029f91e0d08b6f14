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
    Eigen::VectorXd range;               // per channel: max - min, standardized units
    Eigen::VectorXd sigmaFloor;          // per channel, standardized units
    std::vector<Eigen::MatrixXf> demos;  // (1 + D) x samples: [t; standardized values]
};

// Throws std::invalid_argument naming the demo (and row) for empty, mis-shaped or non-finite
// data.
TrainingData prepareTrainingData(const Dataset& dataset, const ModelConfig& config);

// max - min of each channel over all samples of the demos ((1 + D) x samples: [t; values]).
Eigen::VectorXd channelRange(const std::vector<Eigen::MatrixXf>& demos);

// Mean and standard deviation per channel over all samples; a (near-)constant channel gets
// scale 1 so it is only shifted.
Standardization standardizationOf(const std::vector<Demonstration>& demos, int channels);

}  // namespace sb
