// Checking and standardizing a dataset for training, and the per-channel sigma floor.
#include "core/model/training_data.h"

#include <cmath>
#include <stdexcept>

namespace sb {

namespace {

bool usable(const Standardization& s, int channels) {
    return s.mean.size() == channels && s.scale.size() == channels && s.mean.allFinite() &&
           s.scale.allFinite() && (s.scale.array() > 0).all();
}

void check(const Demonstration& demo, int channels) {
    const std::string name = "demonstration '" + demo.id + "'";
    if (demo.values.rows() == 0) throw std::invalid_argument(name + " has no samples");
    if (demo.values.cols() != channels)
        throw std::invalid_argument(name + " has " + std::to_string(demo.values.cols()) +
                                    " channels, expected " + std::to_string(channels));
    if (demo.time.size() != demo.values.rows())
        throw std::invalid_argument(name + " has " + std::to_string(demo.time.size()) +
                                    " times for " + std::to_string(demo.values.rows()) +
                                    " samples");
    for (Eigen::Index r = 0; r < demo.values.rows(); ++r) {
        if (!std::isfinite(demo.time(r)) || !demo.values.row(r).allFinite())
            throw std::invalid_argument(name + " row " + std::to_string(r + 1) +
                                        " is not a finite number");
    }
}

}  // namespace

Standardization standardizationOf(const std::vector<Demonstration>& demos, int channels) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(channels), sq = Eigen::VectorXd::Zero(channels);
    double n = 0;
    for (const Demonstration& d : demos) {
        sum += d.values.colwise().sum().transpose();
        n += double(d.values.rows());
    }
    Standardization s;
    s.mean = sum / std::max(n, 1.0);
    for (const Demonstration& d : demos)
        sq += (d.values.rowwise() - s.mean.transpose()).colwise().squaredNorm().transpose();
    s.scale = (sq / std::max(n, 1.0)).cwiseSqrt();
    for (int c = 0; c < channels; ++c) {
        if (s.scale(c) <= 1e-9 * std::max(1.0, std::abs(s.mean(c)))) s.scale(c) = 1.0;
    }
    return s;
}

TrainingData prepareTrainingData(const Dataset& dataset, const ModelConfig& config) {
    if (dataset.demos.empty()) throw std::invalid_argument("the dataset has no demonstrations");
    TrainingData data;
    const int channels = dataset.channels.empty() ? int(dataset.demos.front().values.cols())
                                                  : dataset.channelCount();
    if (channels == 0) throw std::invalid_argument("the dataset has no channels");
    data.channels = dataset.channels;
    for (int c = int(data.channels.size()); c < channels; ++c)
        data.channels.push_back("channel" + std::to_string(c));
    for (const Demonstration& demo : dataset.demos) check(demo, channels);
    data.stats = usable(dataset.stats, channels) ? dataset.stats
                                                 : standardizationOf(dataset.demos, channels);
    for (const Demonstration& demo : dataset.demos) {
        Eigen::MatrixXd standardized =
            (demo.values.rowwise() - data.stats.mean.transpose()).array().rowwise() /
            data.stats.scale.transpose().array();
        Eigen::MatrixXf columns(1 + channels, demo.values.rows());
        columns.row(0) = demo.time.transpose().cast<float>();
        columns.bottomRows(channels) = standardized.transpose().cast<float>();
        data.demos.push_back(std::move(columns));
        data.ids.push_back(demo.id);
    }
    // The floor follows each channel's range: a channel that moves in one skill only (a
    // quaternion part while pouring) has a small standard deviation but a wide range, and a
    // floor that small lets the likelihood reward predicting its flat stretches almost exactly,
    // whose gradients then drown the other channels for thousands of iterations.
    data.range = channelRange(data.demos);
    data.sigmaFloor = config.sigmaMin + config.sigmaFloorRel * data.range.array();
    return data;
}

Eigen::VectorXd channelRange(const std::vector<Eigen::MatrixXf>& demos) {
    const Eigen::Index channels = demos.empty() ? 0 : demos.front().rows() - 1;
    Eigen::VectorXd lo = Eigen::VectorXd::Constant(channels, INFINITY), hi = -lo;
    for (const Eigen::MatrixXf& demo : demos) {
        lo = lo.cwiseMin(demo.bottomRows(channels).rowwise().minCoeff().cast<double>());
        hi = hi.cwiseMax(demo.bottomRows(channels).rowwise().maxCoeff().cast<double>());
    }
    return hi - lo;
}

}  // namespace sb
