// Settings of a VQ-CNMP model (its shape and loss) and of one training run.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/util/json_fields.h"

namespace sb {

// What the network looks like and what it minimizes. Defaults follow the paper.
struct ModelConfig {
    int latent = 128;                          // size of z (encoder output, codebook vectors)
    std::vector<int> encoderHidden{128, 128};  // (1 + D) -> hidden... -> latent, ReLU between
    std::vector<int> decoderHidden{128, 128};  // (latent + 1) -> hidden... -> 2D, ReLU between
    int codes = 10;                            // K, the size of the skill space
    double beta = 0.25;                        // weight of the commitment term
    double sigmaMin = 1e-3;                    // sigma = softplus(raw) + floor, floor >= sigmaMin
    // Per-channel sigma floor, relative to the channel's span in the training data (in
    // standardized units, channelSpan in training_data.h, or its range: physicalFloor):
    // floor_c = sigmaMin + sigmaFloorRel * span_c.
    // Keeps channels that are predictable almost exactly (a quaternion part that moves only in
    // one skill) from dominating the likelihood. 0 reproduces the paper's sigma_min only.
    double sigmaFloorRel = 0.05;
    // Which span the floor follows: the physical one of channelSpan (discovery: a few degrees of
    // wrist yaw that differ from demo to demo stay under it), or each channel's own range (the
    // planning model, whose means must be right to the centimetre in each axis; with the
    // physical floor its cupboard entries met the walls).
    bool physicalFloor = true;
    // Besides t, the decoder sees sin(pi k t) and cos(pi k t) for k = 1..timeFeatures. A plain
    // [z; t] input (0, the paper's) fits the sharp turns of a motion only after long training:
    // its means cut the corners into the furniture.
    int timeFeatures = 0;
};

// How one training run proceeds. Every field has a usable default.
struct TrainConfig {
    int iterations = 10000;      // budget
    int batch = 8;               // B demonstrations per iteration
    int maxObservations = 10;    // n ~ U{1..n_max} per demonstration
    int maxTargets = 10;         // m ~ U{1..m_max} per demonstration
    double learningRate = 1e-3;  // Adam
    double adamBeta1 = 0.9;
    double adamBeta2 = 0.999;
    double adamEpsilon = 1e-8;
    // Global gradient-norm clipping against the explosions the paper saw at larger beta. The
    // limit is clipFactor times the running mean of earlier norms (adapts to the scale of the
    // NLL, whose gradients are large when sigma is small), and at most clipNorm. A fixed limit
    // of 1 clipped nearly every step and slowed training; <= 0 turns either part off.
    double clipFactor = 5.0;
    double clipNorm = 0.0;

    // Data-dependent codebook init: train `warmup` iterations (at most a quarter of the budget)
    // without quantization, then place the codes with k-means++ on the encodings (forced
    // assignment: each code at the mean encoding of its demos).
    bool codebookInit = true;
    int warmup = 500;
    // Dead-code restart: a code no batch used during the last `restartInterval` iterations is
    // moved onto the encoding that its code explains worst in the current batch.
    bool restartDeadCodes = true;
    int restartInterval = 250;
    int restartUntil = -1;  // no restarts after this iteration; -1 = 80 % of the budget

    // Decoder-fit assignment (hard EM over whole demos, see fit_assignment.h): at the end of the
    // warm-up the demos are clustered by k-means (fitRestarts restarts) on their
    // trajectories, and training uses that assignment; fitDelay iterations later (once the
    // decoder has learnt the skills' shapes: judged by an untrained decoder, demos move at
    // random) and then every fitInterval iterations until fitUntil, each demo moves to the code
    // whose decoding explains it best, and a code left empty takes half of the worst-fitting
    // one. Replaces dead-code restart. Off = plain nearest-code VQ. Ignored with a forced
    // assignment.
    bool fitAssignment = true;
    int fitDelay = -1;  // -1 = a quarter of the budget (2,500 of 10,000)
    int fitInterval = 1000;
    int fitUntil = -1;          // no reassignment after this iteration; -1 = 60 % of the budget
    int fitRestarts = 40;       // k-means restarts (cheap: demos x grid points)
    double fitMargin = 0.5;     // a demo moves only for a fit better by this (NLL per point)
    int fitSamples = 50;        // grid points per demo for the fit
    double fitTolerance = 0.1;  // differences below this fraction of a channel's span are noise

    int progressInterval = 100;  // iterations between progress reports (and plateau checks)
    // Plateau stop: end when the interval-mean loss has not improved by plateauTolerance
    // (absolute) for plateauPatience consecutive intervals. 0 = off.
    int plateauPatience = 0;
    double plateauTolerance = 1e-3;

    // Forced assignment (self-supervised retraining): code per demonstration, in dataset order.
    // Empty = nearest code. A value of -1 leaves that demonstration free.
    std::vector<int> assignment;
    // With a forced assignment: the decoder sees the encoding z_e (kept near its code by the
    // commitment term) instead of the code, so a skill's neighbourhood in latent space decodes
    // to its demonstrated variations, which is where the latent planner searches.
    bool decodeEncoding = false;
};

// The self-supervised model the latent planner searches (skills.model): the decoder sees the
// encodings, so it learns how each skill varies with where its object is, and time features,
// so its means follow the sharp turns of an approach. Discovery keeps the paper's model.
void usePlanningModel(ModelConfig& model, TrainConfig& train);

// Every setting of a training run, named as in the structs above, with the format and the
// version of the software that trained it: {"format": "skillbench-training", "version": 1,
// "software": "0.1.0", "model": {...}, "train": {...}}. Models and discovery reports store it.
nlohmann::json trainingConfigJson(const ModelConfig& model, const TrainConfig& train);
// Reads it back into model and train. A setting the JSON lacks (a file from an older version)
// keeps the value already there; a mistyped one throws InputError naming `file` and the field.
void readTrainingConfig(const nlohmann::json& json, const std::filesystem::path& file,
                        const std::string& field, ModelConfig& model, TrainConfig& train);
// The first setting in which two stored configurations differ (path "train.batch"), or nothing
// when they train the same way. The software version is not compared.
std::optional<JsonDifference> trainingConfigDifference(const nlohmann::json& was,
                                                       const nlohmann::json& now,
                                                       const std::string& path);

// Empty when usable; otherwise a sentence naming the offending field.
std::string validateModelConfig(const ModelConfig& config);
std::string validateTrainConfig(const TrainConfig& config, const ModelConfig& model, int demos);

}  // namespace sb
