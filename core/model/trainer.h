// Training a VQ-CNMP: CNMP-style batch sampling, Adam, codebook init and dead-code restart,
// progress reports and cooperative cancellation.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <cstdint>
#include <functional>
#include <stop_token>
#include <vector>

#include "core/data/demonstration.h"
#include "core/model/adam.h"
#include "core/model/fit_assignment.h"
#include "core/model/model_config.h"
#include "core/model/training_data.h"
#include "core/model/vq_cnmp.h"
#include "core/model/vq_cnmp_net.h"
#include "core/util/diagnostic.h"
#include "core/util/rng.h"

namespace sb {

struct TrainProgress {
    int iteration = 0;       // iterations done
    int iterations = 0;      // the budget
    bool warmup = false;     // still training without quantization
    LossTerms loss;          // mean over the iterations since the last report
    std::vector<int> usage;  // batch elements per code since the last report
    int codesUsed = 0;
    double seconds = 0.0;
};
using TrainProgressFn = std::function<void(const TrainProgress&)>;

struct TrainResult {
    VqCnmp model;
    std::vector<int> assignment;  // nearest code per demo (dataset order); empty if cancelled
    bool cancelled = false;
    bool plateaued = false;
};

// A loss or gradient that is no longer finite: the run cannot continue and its parameters are
// useless, so nothing of it may be saved or selected. The message names the iteration, the
// term and the learning rate.
class TrainingDiverged : public Error {
public:
    TrainingDiverged(const std::string& message, int iteration)
        : Error(message), iteration_(iteration) {}
    int iteration() const { return iteration_; }

private:
    int iteration_;
};

// One training run, stepped by the caller. No global state: runs in different threads do not
// interact. Throws sb::Error for unusable data or settings.
class Trainer {
public:
    Trainer(const Dataset& dataset, ModelConfig model, TrainConfig train, std::uint64_t seed);

    // One iteration: sample a batch, loss and gradient, clip, Adam, codebook upkeep. Throws
    // TrainingDiverged (before touching the parameters) when the loss or gradient is not finite.
    LossTerms step();
    int iteration() const { return iteration_; }
    bool inWarmup() const;
    // Code chosen for each element of the last batch (-1 in the warm-up).
    const std::vector<int>& lastCodes() const { return net_.workspace().codes; }
    int lastBatchSize() const { return batch_.demos; }
    // The decoder-fit assignment (dataset order); empty when not fitting.
    const std::vector<int>& fitted() const { return fitted_; }
    const Eigen::VectorXf& parameters() const { return params_; }
    VqCnmp model(const TrainingRecord& record) const;

private:
    void sampleBatch();
    void pick(int demo, int count, int column, bool targets);
    void checkFinite(const LossTerms& loss, float gradientNorm) const;
    void clipGradient(float norm);
    void initCodebook();
    void restartDeadCodes();
    int fitStart() const;  // the iteration the decoder-fit assignment starts at
    bool fitting() const { return config_.fitAssignment && config_.assignment.empty(); }
    Eigen::MatrixXd encodings() const;  // latent x demos
    void startFit();
    void refit();

    ModelConfig modelConfig_;
    TrainConfig config_;
    TrainingData data_;
    Rng rng_;
    VqCnmpNet<float> net_;
    // Eigen-owned so every run sees the same alignment: vectorized reductions sum in an order
    // that depends on it, and bit-identical runs need the same order.
    Eigen::VectorXf params_, grad_;
    Adam adam_;
    NetBatch<float> batch_;
    std::vector<int> demoOrder_;
    std::vector<std::vector<int>> sampleOrder_;
    std::vector<int> usageSinceRestart_;
    FitGrid fitGrid_;
    Eigen::MatrixXd fitFeatures_;
    std::vector<int> fitted_;  // the decoder-fit assignment; empty before it starts
    int warmup_ = 0;           // the configured warm-up, at most a quarter of the budget
    int iteration_ = 0;
    int lastRestartCheck_ = 0;
    float normAverage_ = 0.0f;  // running mean of (clipped) gradient norms
};

// Runs the whole budget (or until a plateau or stop); TrainingDiverged passes through. progress is
// called every config.progressInterval iterations and at the end, on the calling thread. stop is
// checked every iteration, so a request ends the run within one iteration (well under 50 ms).
TrainResult train(const Dataset& dataset, const ModelConfig& model, const TrainConfig& config,
                  std::uint64_t seed, const TrainProgressFn& progress = {},
                  std::stop_token stop = {});

}  // namespace sb
