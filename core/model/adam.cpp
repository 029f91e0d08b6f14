// Adam update with bias-corrected moments (the same arithmetic as PyTorch's Adam).
#include "core/model/adam.h"

#include <cmath>

namespace sb {

Adam::Adam(Eigen::Index size, double learningRate, double beta1, double beta2, double epsilon)
    : m_(Eigen::ArrayXf::Zero(size)),
      v_(Eigen::ArrayXf::Zero(size)),
      lr_(learningRate),
      beta1_(beta1),
      beta2_(beta2),
      eps_(epsilon) {}

void Adam::step(float* params, const float* grad) {
    ++t_;
    beta1Power_ *= beta1_;
    beta2Power_ *= beta2_;
    const Eigen::Index n = m_.size();
    Eigen::Map<Eigen::ArrayXf> p(params, n);
    const Eigen::Map<const Eigen::ArrayXf> g(grad, n);
    const float b1 = float(beta1_), b2 = float(beta2_);
    m_ = b1 * m_ + (1.0f - b1) * g;
    v_ = b2 * v_ + (1.0f - b2) * g.square();
    const float stepSize = float(lr_ / (1.0 - beta1Power_));
    const float invRoot = float(1.0 / std::sqrt(1.0 - beta2Power_));
    const float eps = float(eps_);
    p -= stepSize * m_ / (v_.sqrt() * invRoot + eps);
}

void Adam::reset(Eigen::Index from, Eigen::Index count) {
    m_.segment(from, count).setZero();
    v_.segment(from, count).setZero();
}

}  // namespace sb
