// A trained VQ-CNMP model: encode demonstrations to skill codes, decode codes or free latents
// to trajectories in original units, and d/dz for the latent planner.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/model/model_config.h"
#include "core/model/vq_cnmp_net.h"

namespace sb {

// What a training run was and where it ended; stored in the checkpoint.
struct TrainingRecord {
    std::uint64_t seed = 0;
    int iterations = 0;  // iterations actually run
    double seconds = 0.0;
    int batch = 0;
    double learningRate = 0.0;
    bool forced = false;  // trained with a forced assignment
    LossTerms finalLoss;  // mean over the last progress interval
    // Every setting of the run (trainingConfigJson, as JSON text); empty in model files written
    // before version 4.
    std::string config;
};

struct Encoding {
    int code = -1;              // nearest codebook vector
    Eigen::VectorXd distances;  // Euclidean distance from z_e to every code
    Eigen::VectorXd latent;     // z_e itself
};

struct Decoding {
    Eigen::VectorXd times;  // normalized [0, 1]
    Eigen::MatrixXd mean;   // times x channels, original units
    Eigen::MatrixXd sigma;  // times x channels, original units
};

class VqCnmp {
public:
    // sigmaFloor: per-channel sigma floor in standardized units (see ModelConfig).
    VqCnmp(ModelConfig config, std::vector<std::string> channels, Standardization stats,
           Eigen::VectorXd sigmaFloor, std::vector<float> parameters, TrainingRecord record = {});

    const ModelConfig& config() const { return config_; }
    const std::vector<std::string>& channels() const { return channels_; }
    int channelCount() const { return int(channels_.size()); }
    const Standardization& standardization() const { return stats_; }
    const Eigen::VectorXd& sigmaFloor() const { return floor_; }
    const std::vector<float>& parameters() const { return params_; }
    const TrainingRecord& record() const { return record_; }
    // How the pose channels were made from the data's columns (empty for models from before
    // pose maps): lets results be shown in the log's units and be re-imported alike.
    const PoseMap& poseMap() const { return poseMap_; }
    void setPoseMap(PoseMap map) { poseMap_ = std::move(map); }
    int codes() const { return config_.codes; }
    Eigen::VectorXd code(int k) const;  // codebook vector k; throws std::out_of_range

    // All samples of the demo are the observations. Throws sb::Error when the
    // channel count differs from the model's.
    Encoding encode(const Demonstration& demo) const;
    // An observation set: times in [0, 1], values (points x channels) in original units.
    Encoding encode(const Eigen::VectorXd& times, const Eigen::MatrixXd& values) const;

    Decoding decode(int code, const Eigen::VectorXd& times) const;
    Decoding decode(const Eigen::VectorXd& z, const Eigen::VectorXd& times) const;
    // `samples` evenly spaced times from 0 to 1.
    static Eigen::VectorXd evenTimes(int samples);

    // L = sum over times t and chosen channels c of (mean_c(t) - target(t, c))^2, original
    // units; returns L and sets grad = dL/dz. targets: times x channels.size().
    double meanLossGradient(const Eigen::VectorXd& z, const Eigen::VectorXd& times,
                            const std::vector<int>& channels, const Eigen::MatrixXd& targets,
                            Eigen::VectorXd& grad) const;

private:
    Eigen::MatrixXd observations(const Eigen::VectorXd& times, const Eigen::MatrixXd& values) const;

    ModelConfig config_;
    std::vector<std::string> channels_;
    Standardization stats_;
    Eigen::VectorXd floor_;
    std::vector<float> params_;  // the trained float32 weights, as checkpointed
    Eigen::VectorXd exact_;      // the same values in double (Eigen-aligned), for inference
    TrainingRecord record_;
    PoseMap poseMap_;
    VqCnmpNet<double> net_;
};

}  // namespace sb
