// Inference on a trained VQ-CNMP: standardization applied on the way in, undone on the way out.
#include "core/model/vq_cnmp.h"
#include "core/util/diagnostic.h"

#include <stdexcept>

namespace sb {

VqCnmp::VqCnmp(ModelConfig config, std::vector<std::string> channels, Standardization stats,
               Eigen::VectorXd sigmaFloor, std::vector<float> parameters, TrainingRecord record)
    : config_(std::move(config)),
      channels_(std::move(channels)),
      stats_(std::move(stats)),
      floor_(std::move(sigmaFloor)),
      params_(std::move(parameters)),
      exact_(Eigen::Map<const Eigen::VectorXf>(params_.data(), Eigen::Index(params_.size()))
                 .cast<double>()),
      record_(record),
      net_(makeNetLayout(config_, int(channels_.size())), config_.beta, floor_) {
    const Eigen::Index d = Eigen::Index(channels_.size());
    if (stats_.mean.size() != d || stats_.scale.size() != d || floor_.size() != d)
        throw Error("model: standardization or sigma floor size differs from " +
                                    std::to_string(d) + " channels");
    if (Eigen::Index(params_.size()) != net_.layout().size)
        throw Error("model: " + std::to_string(params_.size()) +
                                    " parameters, the configuration needs " +
                                    std::to_string(net_.layout().size));
}

Eigen::VectorXd VqCnmp::code(int k) const {
    if (k < 0 || k >= config_.codes)
        throw std::out_of_range("code " + std::to_string(k) + " outside 0.." +
                                std::to_string(config_.codes - 1));
    const Eigen::Index at = net_.layout().codebook + Eigen::Index(k) * config_.latent;
    return Eigen::Map<const Eigen::VectorXd>(exact_.data() + at, config_.latent);
}

Eigen::MatrixXd VqCnmp::observations(const Eigen::VectorXd& times,
                                     const Eigen::MatrixXd& values) const {
    if (values.cols() != channelCount())
        throw Error("observations have " + std::to_string(values.cols()) +
                                    " channels, the model expects " +
                                    std::to_string(channelCount()));
    if (values.rows() != times.size() || times.size() == 0)
        throw Error("observations need one time per row and at least one row");
    Eigen::MatrixXd obs(1 + values.cols(), values.rows());
    obs.row(0) = times.transpose();
    obs.bottomRows(values.cols()) =
        ((values.rowwise() - stats_.mean.transpose()).array().rowwise() /
         stats_.scale.transpose().array())
            .transpose();
    return obs;
}

Encoding VqCnmp::encode(const Demonstration& demo) const { return encode(demo.time, demo.values); }

Encoding VqCnmp::encode(const Eigen::VectorXd& times, const Eigen::MatrixXd& values) const {
    Encoding e;
    e.latent = net_.encode(exact_.data(), observations(times, values));
    e.distances.resize(config_.codes);
    for (int k = 0; k < config_.codes; ++k) e.distances(k) = (code(k) - e.latent).norm();
    e.distances.minCoeff(&e.code);
    return e;
}

Decoding VqCnmp::decode(int k, const Eigen::VectorXd& times) const {
    return decode(code(k), times);
}

Decoding VqCnmp::decode(const Eigen::VectorXd& z, const Eigen::VectorXd& times) const {
    if (z.size() != config_.latent)
        throw Error("latent has " + std::to_string(z.size()) +
                                    " entries, the model expects " +
                                    std::to_string(config_.latent));
    Eigen::MatrixXd mean, sigma;
    net_.decode(exact_.data(), z, times, mean, sigma);
    Decoding d;
    d.times = times;
    d.mean = (mean.transpose().array().rowwise() * stats_.scale.transpose().array()).matrix();
    d.mean.rowwise() += stats_.mean.transpose();
    d.sigma = (sigma.transpose().array().rowwise() * stats_.scale.transpose().array()).matrix();
    return d;
}

Eigen::VectorXd VqCnmp::evenTimes(int samples) {
    if (samples <= 1) return Eigen::VectorXd::Zero(std::max(samples, 0));
    return Eigen::VectorXd::LinSpaced(samples, 0.0, 1.0);
}

double VqCnmp::meanLossGradient(const Eigen::VectorXd& z, const Eigen::VectorXd& times,
                                const std::vector<int>& channels, const Eigen::MatrixXd& targets,
                                Eigen::VectorXd& grad) const {
    if (z.size() != config_.latent) throw Error("latent size differs from model");
    if (targets.rows() != times.size() || targets.cols() != Eigen::Index(channels.size()))
        throw Error("targets must be times x chosen channels");
    for (int c : channels)
        if (c < 0 || c >= channelCount())
            throw std::out_of_range("channel index " + std::to_string(c) + " outside 0.." +
                                    std::to_string(channelCount() - 1));
    const Eigen::MatrixXd t = targets.transpose();
    return net_.meanLossGradient(exact_.data(), z, times, channels, t, stats_.scale, stats_.mean,
                                 grad);
}

}  // namespace sb
