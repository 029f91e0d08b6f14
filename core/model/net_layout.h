// Where each parameter of a VQ-CNMP network lives in one flat vector, and how it starts.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/model/model_config.h"

namespace sb {

// One dense layer: weight (out x in, column-major) at `weight`, bias (out) at `bias`.
struct DenseLayout {
    int in = 0;
    int out = 0;
    Eigen::Index weight = 0;
    Eigen::Index bias = 0;
};

struct NetLayout {
    int channels = 0;
    int latent = 0;
    int codes = 0;
    int timeFeatures = 0;  // decoder input [z; t; sin(pi k t); cos(pi k t)], k = 1..timeFeatures
    std::vector<DenseLayout> encoder;  // (1 + D) -> ... -> latent; ReLU after all but the last
    std::vector<DenseLayout> decoder;  // (latent + 1 + 2F) -> ... -> 2D; [z; time features]
    Eigen::Index codebook = 0;         // latent x codes, column-major: column k is code k
    Eigen::Index size = 0;             // total number of parameters
};

NetLayout makeNetLayout(const ModelConfig& config, int channels);

// Weights and biases U(-1/sqrt(in), 1/sqrt(in)) (PyTorch's default for Linear), codebook
// U(-1/K, 1/K) (as in VQ-VAE). Deterministic in the seed.
std::vector<float> initialParameters(const NetLayout& layout, std::uint64_t seed);

}  // namespace sb
