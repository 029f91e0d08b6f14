// Whole-demonstration assignment by decoder fit: the hard-EM step of discovery training.
// Nearest-latent assignment groups demos by where the object was as much as by what was done
// (docs/discovery.md, "One run"); the decoder's likelihood of a whole demo under a code asks the question that
// matters: which skill's trajectory explains this demo best.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <vector>

#include "core/model/vq_cnmp_net.h"
#include "core/util/rng.h"

namespace sb {

// Every demo resampled (linear interpolation in normalized time) at the same even grid, so one
// decoding per code scores all demos.
//
// Both the clustering and the fit measure a channel in units of its span (channelSpan in
// training_data.h: poses physically, plain channels by their own robust range), and the fit
// treats differences below `tolerance` of a span as noise. In standardized units a
// channel that moves in one skill only (a quaternion part while pouring) reaches 6-7 standard
// deviations, and a likelihood that rewards precision without bound then splits that skill by
// the timing of its tilt and merges pick with place, which differ in the gripper alone.
struct FitGrid {
    Eigen::VectorXf times;               // T even times in [0, 1]
    std::vector<Eigen::MatrixXf> demos;  // D x T standardized values per demo
    Eigen::VectorXf unit;                // per channel: 1 / span, in standardized units
    float tolerance = 0.1f;
};

// demos: (1 + D) x samples, [t; standardized values], t ascending in [0, 1]; span: per channel,
// as channelSpan (training_data.h) gives it.
FitGrid makeFitGrid(const std::vector<Eigen::MatrixXf>& demos, const Eigen::VectorXd& span,
                    int samples, float tolerance);

// codes x demos: Gaussian NLL of each demo under each code's decoding, in span units with
// sigma at least the tolerance; mean over the grid, summed over channels.
Eigen::MatrixXd codeFit(const VqCnmpNet<float>& net, const float* params, const FitGrid& grid);

// (D * T) x demos: every demo on the grid, in span units. The space the initial clustering
// and the splits run in: trajectories, not latents, whose distances mix what was done with where
// (docs/discovery.md). Raw data rather than the network's reconstructions: after a short warm-up the
// reconstructions have not yet learnt the gripper events that tell pick from place.
Eigen::MatrixXd gridFeatures(const FitGrid& grid);

// k-means (k-means++ seeding, Lloyd) with `restarts` restarts; returns the labels of the
// restart with the lowest inertia. Every label in 0..k-1 is used when there are >= k distinct
// points.
std::vector<int> kMeansLabels(const Eigen::MatrixXd& points, int k, int restarts, Rng& rng);

// The EM step: each demo moves from its current code (current, one per demo) to the code that
// fits it best (fit: codes x demos) when that is better by more than `margin`: two codes whose
// decoders have not yet told their skills apart fit alike, and without a margin demos would
// drift between them at random. A code left without demos takes the worse-fitting half of the
// code whose members fit worst in total (split by 2-means on `features`), so every code keeps
// explaining something.
std::vector<int> refitAssignment(const Eigen::MatrixXd& fit, const std::vector<int>& current,
                                 const Eigen::MatrixXd& features, double margin, Rng& rng);

}  // namespace sb
