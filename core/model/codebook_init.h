// Data-dependent placement of the codebook: k-means++ on encoder outputs.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <vector>

#include "core/model/rng.h"

namespace sb {

// Places `codes` vectors among the encodings z (latent x demos). A code that `labels` (one per
// demo, -1 = free; may be empty) names goes to the mean of its demos' encodings; the others are
// seeded by k-means++ (D^2 sampling) and, without labels, refined by Lloyd iterations.
Eigen::MatrixXd seedCodebook(const Eigen::MatrixXd& z, int codes, const std::vector<int>& labels,
                             Rng& rng, int lloydIterations = 10);

}  // namespace sb
