// Checking and standardizing a dataset for training, and the per-channel sigma floor.
#include "core/model/training_data.h"
#include "core/util/diagnostic.h"

#include <algorithm>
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
    if (demo.values.rows() == 0) throw Error(name + " has no samples");
    if (demo.values.cols() != channels)
        throw Error(name + " has " + std::to_string(demo.values.cols()) +
                                    " channels, expected " + std::to_string(channels));
    if (demo.time.size() != demo.values.rows())
        throw Error(name + " has " + std::to_string(demo.time.size()) +
                                    " times for " + std::to_string(demo.values.rows()) +
                                    " samples");
    for (Eigen::Index r = 0; r < demo.values.rows(); ++r) {
        if (!std::isfinite(demo.time(r)) || !demo.values.row(r).allFinite())
            throw Error(name + " row " + std::to_string(r + 1) +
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
    if (dataset.demos.empty()) throw Error("the dataset has no demonstrations");
    TrainingData data;
    const int channels = dataset.channels.empty() ? int(dataset.demos.front().values.cols())
                                                  : dataset.channelCount();
    if (channels == 0) throw Error("the dataset has no channels");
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
    // The floor follows each channel's span: a channel that moves in one skill only (a
    // quaternion part while pouring) has a small standard deviation but a wide range, and a
    // floor that small lets the likelihood reward predicting its flat stretches almost exactly,
    // whose gradients then drown the other channels for thousands of iterations. Measured
    // physically (ModelConfig::physicalFloor), a few degrees of wrist yaw that differ from demo
    // to demo stay under the floor instead of counting like half a metre.
    data.poseMap = dataset.poseMap;
    data.span = channelSpan(dataset, data.stats);
    const Eigen::VectorXd floorSpan = config.physicalFloor ? data.span : channelRange(data.demos);
    data.sigmaFloor = config.sigmaMin + config.sigmaFloorRel * floorSpan.array();
    return data;
}

namespace {

// The 5th to 95th percentile range of channel c over every sample (0 without samples).
double robustRange(const std::vector<Demonstration>& demos, Eigen::Index c) {
    std::vector<double> v;
    for (const Demonstration& d : demos)
        for (Eigen::Index r = 0; r < d.values.rows(); ++r) v.push_back(d.values(r, c));
    if (v.empty()) return 0.0;
    auto at = [&](double q) {
        const auto k = std::size_t(q * double(v.size() - 1));
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        return v[k];
    };
    const double lo = at(0.05), hi = at(0.95);
    return hi - lo;
}

// The full range, where the robust one is (nearly) zero: a channel that moves in few samples.
double spread(const std::vector<Demonstration>& demos, Eigen::Index c) {
    const double robust = robustRange(demos, c);
    if (robust > 1e-9) return robust;
    double lo = INFINITY, hi = -INFINITY;
    for (const Demonstration& d : demos)
        for (Eigen::Index r = 0; r < d.values.rows(); ++r)
            lo = std::min(lo, d.values(r, c)), hi = std::max(hi, d.values(r, c));
    return hi > lo ? hi - lo : 1.0;
}

}  // namespace

Eigen::VectorXd channelSpan(const Dataset& dataset, const Standardization& stats) {
    const Eigen::Index channels = stats.scale.size();
    const PoseLayout pose = poseLayout(dataset.channels);
    std::vector<int> kind(std::size_t(channels), 0);  // 0 plain, 1 position, 2 orientation, 3 grip
    auto mark = [&](int first, int count, int k) {
        for (int i = 0; first >= 0 && i < count; ++i) kind[std::size_t(first + i)] = k;
    };
    mark(pose.position, 3, 1);
    mark(pose.orientation, 4, 2);
    mark(pose.gripper, 1, 3);
    double extent = 1.0;  // metres
    if (pose.position >= 0) {
        extent = 0.01;
        for (int a = 0; a < 3; ++a)
            extent = std::max(extent, spread(dataset.demos, pose.position + a));
    }
    const auto plain = std::count(kind.begin(), kind.end(), 0);
    const bool anyPose = plain < channels;
    const double plainWeight =
        anyPose ? kPlainWeight / std::sqrt(double(std::max<long>(plain, 1))) : 1.0;
    Eigen::VectorXd span(channels);
    for (Eigen::Index c = 0; c < channels; ++c) {
        // The raw amount that counts as one unit of distance, then in standardized units.
        double raw = 0;
        switch (kind[std::size_t(c)]) {
            case 1:
                raw = extent;
                break;
            case 2:
                raw = extent / (2.0 * kOrientationLever);
                break;
            case 3:
                raw = 1.0;
                break;
            default:
                raw = spread(dataset.demos, c) / plainWeight;
                break;
        }
        span[c] = raw / stats.scale[c];
    }
    return span;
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
