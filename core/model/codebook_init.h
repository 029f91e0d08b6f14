// Data-dependent placement of the codebook: k-means++ on encoder outputs.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <vector>

#include "core/util/rng.h"

namespace sb {

// Mean of the encodings z (latent x demos) of the demos labelled k; count gets their number
// (the mean is zero when it is 0).
Eigen::VectorXd labelMean(const Eigen::MatrixXd& z, const std::vector<int>& labels, int k,
                          int& count);

// Places the codebook (latent x codes; `current` holds its present values) among the encodings
// z (latent x demos). A code that `labels` (one per demo, -1 = free; may be empty) names goes to
// the mean of its demos' encodings; the others are seeded by k-means++ (D^2 sampling) on the
// free demos and, without labels, refined by Lloyd iterations. With every demo labelled, the
// codes no label names keep their current values.
Eigen::MatrixXd seedCodebook(const Eigen::MatrixXd& z, const Eigen::MatrixXd& current,
                             const std::vector<int>& labels, Rng& rng, int lloydIterations = 10);

}  // namespace sb
