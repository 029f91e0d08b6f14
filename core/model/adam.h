// Adam over one flat float parameter vector, with bias correction as in Kingma & Ba.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <vector>

namespace sb {

class Adam {
public:
    Adam(Eigen::Index size, double learningRate, double beta1, double beta2, double epsilon);

    // One update of params (size entries) from grad.
    void step(float* params, const float* grad);
    // Forget the moments of [from, from + count), e.g. for a restarted codebook vector.
    void reset(Eigen::Index from, Eigen::Index count);
    long long steps() const { return t_; }

private:
    Eigen::ArrayXf m_, v_;
    double lr_, beta1_, beta2_, eps_;
    double beta1Power_ = 1.0, beta2Power_ = 1.0;
    long long t_ = 0;
};

}  // namespace sb
