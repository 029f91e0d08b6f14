// Checks of model and training settings, with messages that name the field; the settings as
// JSON, and their comparison.
#include "core/model/model_config.h"

#include <climits>

#include "core/util/json_fields.h"
#include "core/util/resources.h"

namespace sb {

namespace {

constexpr const char* kTrainingFormat = "skillbench-training";
constexpr int kTrainingFormatVersion = 1;

// Every field once, so writing, reading and comparing cannot drift apart. `visit(name, field)`
// gets a reference (const when writing).
template <typename Model, typename Visit>
void modelFields(Model& m, Visit&& visit) {
    visit("latent", m.latent);
    visit("encoderHidden", m.encoderHidden);
    visit("decoderHidden", m.decoderHidden);
    visit("codes", m.codes);
    visit("beta", m.beta);
    visit("sigmaMin", m.sigmaMin);
    visit("sigmaFloorRel", m.sigmaFloorRel);
    visit("physicalFloor", m.physicalFloor);
    visit("timeFeatures", m.timeFeatures);
}

template <typename Train, typename Visit>
void trainFields(Train& t, Visit&& visit) {
    visit("iterations", t.iterations);
    visit("batch", t.batch);
    visit("maxObservations", t.maxObservations);
    visit("maxTargets", t.maxTargets);
    visit("learningRate", t.learningRate);
    visit("adamBeta1", t.adamBeta1);
    visit("adamBeta2", t.adamBeta2);
    visit("adamEpsilon", t.adamEpsilon);
    visit("clipFactor", t.clipFactor);
    visit("clipNorm", t.clipNorm);
    visit("codebookInit", t.codebookInit);
    visit("warmup", t.warmup);
    visit("restartDeadCodes", t.restartDeadCodes);
    visit("restartInterval", t.restartInterval);
    visit("restartUntil", t.restartUntil);
    visit("fitAssignment", t.fitAssignment);
    visit("fitDelay", t.fitDelay);
    visit("fitInterval", t.fitInterval);
    visit("fitUntil", t.fitUntil);
    visit("fitRestarts", t.fitRestarts);
    visit("fitMargin", t.fitMargin);
    visit("fitSamples", t.fitSamples);
    visit("fitTolerance", t.fitTolerance);
    visit("progressInterval", t.progressInterval);
    visit("plateauPatience", t.plateauPatience);
    visit("plateauTolerance", t.plateauTolerance);
    visit("assignment", t.assignment);
    visit("decodeEncoding", t.decodeEncoding);
}

// Reads one field of the visitors above, if the JSON has it.
struct FieldReader {
    const JsonFields& f;
    void operator()(const char* key, int& v) const {
        if (f.has(key)) v = int(f.integer(key, INT_MIN, INT_MAX));
    }
    void operator()(const char* key, double& v) const {
        if (f.has(key)) v = f.number(key);
    }
    void operator()(const char* key, bool& v) const {
        if (f.has(key)) v = f.flag(key);
    }
    void operator()(const char* key, std::vector<int>& v) const {
        if (f.has(key)) v = f.ints(key, INT_MIN);
    }
};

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
    // Far past what trains on a CPU, and small enough that no parameter count overflows (a
    // damaged model file can claim any size).
    constexpr int kMaxWidth = 1 << 16, kMaxLayers = 64;
    if (c.latent > kMaxWidth)
        return "latent must be at most 65536 (got " + std::to_string(c.latent) + ")";
    if (c.codes > kMaxWidth)
        return "codes must be at most 65536 (got " + std::to_string(c.codes) + ")";
    if (c.encoderHidden.empty()) return "encoderHidden needs at least one layer";
    if (c.decoderHidden.empty()) return "decoderHidden needs at least one layer";
    if (c.encoderHidden.size() > kMaxLayers || c.decoderHidden.size() > kMaxLayers)
        return "encoderHidden and decoderHidden have at most 64 layers each";
    for (int h : c.encoderHidden)
        if (h <= 0 || h > kMaxWidth) return "encoderHidden sizes must be in 1..65536";
    for (int h : c.decoderHidden)
        if (h <= 0 || h > kMaxWidth) return "decoderHidden sizes must be in 1..65536";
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

nlohmann::json trainingConfigJson(const ModelConfig& model, const TrainConfig& train) {
    nlohmann::json m = nlohmann::json::object(), t = nlohmann::json::object();
    modelFields(model, [&m](const char* key, const auto& v) { m[key] = v; });
    trainFields(train, [&t](const char* key, const auto& v) { t[key] = v; });
    return {{"format", kTrainingFormat},
            {"version", kTrainingFormatVersion},
            {"software", softwareVersion()},
            {"model", m},
            {"train", t}};
}

void readTrainingConfig(const nlohmann::json& json, const std::filesystem::path& file,
                        const std::string& field, ModelConfig& model, TrainConfig& train) {
    const JsonFields f(json, field, file);
    if (f.text("format") != kTrainingFormat)
        f.fail("format", "is '" + f.text("format") + "', not '" + kTrainingFormat + "'");
    const long long version = f.integer("version", 1, INT_MAX);
    if (version > kTrainingFormatVersion)
        f.fail("version", std::to_string(version) + " is newer than this build reads (" +
                              std::to_string(kTrainingFormatVersion) + "); written by skillbench " +
                              (f.has("software") ? f.text("software") : std::string("?")));
    const JsonFields m = f.child("model"), t = f.child("train");
    modelFields(model, FieldReader{m});
    trainFields(train, FieldReader{t});
}

std::optional<JsonDifference> trainingConfigDifference(const nlohmann::json& was,
                                                       const nlohmann::json& now,
                                                       const std::string& path) {
    return jsonDifference(was, now, path, {"software"});
}

}  // namespace sb
