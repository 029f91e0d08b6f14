// Checks of model and training settings, with messages that name the field.
#include "core/model/model_config.h"

namespace sb {

namespace {

std::string positive(const char* field, double value) {
    if (value > 0) return {};
    return std::string(field) + " must be positive (got " + std::to_string(value) + ")";
}

}  // namespace

void usePlanningModel(ModelConfig& model, TrainConfig& train) {
    model.timeFeatures = 8;
    model.physicalFloor = false;
    train.decodeEncoding = true;
}

std::string validateModelConfig(const ModelConfig& c) {
    for (const auto& e : {positive("latent", c.latent), positive("codes", c.codes),
                          positive("sigmaMin", c.sigmaMin)}) {
        if (!e.empty()) return e;
    }
    if (c.encoderHidden.empty()) return "encoderHidden needs at least one layer";
    if (c.decoderHidden.empty()) return "decoderHidden needs at least one layer";
    for (int h : c.encoderHidden)
        if (h <= 0) return "encoderHidden sizes must be positive";
    for (int h : c.decoderHidden)
        if (h <= 0) return "decoderHidden sizes must be positive";
    if (c.beta < 0) return "beta must not be negative";
    if (c.sigmaFloorRel < 0) return "sigmaFloorRel must not be negative";
    if (c.timeFeatures < 0 || c.timeFeatures > 64) return "timeFeatures must be in 0..64";
    return {};
}

std::string validateTrainConfig(const TrainConfig& c, const ModelConfig& model, int demos) {
    for (const auto& e :
         {positive("iterations", c.iterations), positive("batch", c.batch),
          positive("maxObservations", c.maxObservations), positive("maxTargets", c.maxTargets),
          positive("learningRate", c.learningRate),
          positive("progressInterval", c.progressInterval),
          positive("restartInterval", c.restartInterval), positive("fitInterval", c.fitInterval),
          positive("fitRestarts", c.fitRestarts)}) {
        if (!e.empty()) return e;
    }
    if (c.warmup < 0) return "warmup must not be negative";
    if (c.fitDelay < -1) return "fitDelay must be -1 (a quarter of the budget) or >= 0";
    if (c.fitSamples < 2) return "fitSamples must be at least 2";
    if (!(c.fitTolerance > 0)) return "fitTolerance must be positive";
    if (!(c.fitMargin >= 0)) return "fitMargin must not be negative";
    if (c.plateauPatience < 0) return "plateauPatience must not be negative";
    if (!c.assignment.empty()) {
        if (int(c.assignment.size()) != demos)
            return "assignment has " + std::to_string(c.assignment.size()) + " entries for " +
                   std::to_string(demos) + " demonstrations";
        for (size_t i = 0; i < c.assignment.size(); ++i) {
            if (c.assignment[i] < -1 || c.assignment[i] >= model.codes)
                return "assignment of demonstration " + std::to_string(i) + " is " +
                       std::to_string(c.assignment[i]) + ", outside 0.." +
                       std::to_string(model.codes - 1);
        }
    }
    return {};
}

}  // namespace sb
