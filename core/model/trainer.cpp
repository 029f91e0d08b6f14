// One VQ-CNMP training run: sampling, optimization, codebook upkeep, reporting.
#include "core/model/trainer.h"
#include "core/util/diagnostic.h"
#include "core/util/number_text.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/model/codebook_init.h"

namespace sb {

namespace {

TrainingData checkedData(const Dataset& dataset, const ModelConfig& model,
                         const TrainConfig& train) {
    if (const std::string e = validateModelConfig(model); !e.empty())
        throw Error("model settings: " + e);
    if (const std::string e = validateTrainConfig(train, model, int(dataset.demos.size()));
        !e.empty())
        throw Error("training settings: " + e);
    return prepareTrainingData(dataset, model);
}

// Sampling draws from its own stream so it does not replay the initialization's numbers.
constexpr std::uint64_t kSamplingStream = 0x9e3779b97f4a7c15ULL;

}  // namespace

Trainer::Trainer(const Dataset& dataset, ModelConfig model, TrainConfig train, std::uint64_t seed)
    : modelConfig_(std::move(model)),
      config_(std::move(train)),
      data_(checkedData(dataset, modelConfig_, config_)),
      rng_(seed ^ kSamplingStream),
      net_(makeNetLayout(modelConfig_, int(data_.channels.size())), modelConfig_.beta,
           data_.sigmaFloor),
      params_(Eigen::Map<const Eigen::VectorXf>(initialParameters(net_.layout(), seed).data(),
                                                net_.layout().size)),
      grad_(Eigen::VectorXf::Zero(params_.size())),
      adam_(Eigen::Index(params_.size()), config_.learningRate, config_.adamBeta1,
            config_.adamBeta2, config_.adamEpsilon),
      usageSinceRestart_(size_t(modelConfig_.codes), 0),
      warmup_(std::min(config_.warmup, config_.iterations / 4)) {
    const int channels = int(data_.channels.size());
    const int b = config_.batch;
    batch_.reserve(channels, b, b * config_.maxObservations, b * config_.maxTargets);
    net_.reserve(b, b * config_.maxObservations, b * config_.maxTargets);
    demoOrder_.resize(data_.demos.size());
    std::iota(demoOrder_.begin(), demoOrder_.end(), 0);
    for (const Eigen::MatrixXf& demo : data_.demos) {
        sampleOrder_.emplace_back(size_t(demo.cols()));
        std::iota(sampleOrder_.back().begin(), sampleOrder_.back().end(), 0);
    }
    if (config_.codebookInit && warmup_ == 0) initCodebook();
    if (fitting()) {
        fitGrid_ =
            makeFitGrid(data_.demos, data_.span, config_.fitSamples, float(config_.fitTolerance));
        fitFeatures_ = gridFeatures(fitGrid_);
        if (fitStart() == 0) startFit();
    }
}

int Trainer::fitStart() const { return config_.codebookInit ? warmup_ : 0; }

bool Trainer::inWarmup() const { return config_.codebookInit && iteration_ < warmup_; }

// Copies `count` distinct samples of a demo, drawn by a partial Fisher-Yates shuffle, into the
// batch from `column` on. The shuffle continues on the last order, which keeps it uniform.
void Trainer::pick(int demo, int count, int column, bool targets) {
    std::vector<int>& order = sampleOrder_[size_t(demo)];
    const Eigen::MatrixXf& source = data_.demos[size_t(demo)];
    const int size = int(order.size());
    for (int i = 0; i < count; ++i) {
        std::swap(order[size_t(i)], order[size_t(i + rng_.belowInt(size - i))]);
        const int s = order[size_t(i)];
        if (targets) {
            batch_.targetTime(0, column + i) = source(0, s);
            batch_.targetValue.col(column + i) = source.col(s).tail(source.rows() - 1);
        } else {
            batch_.obs.col(column + i) = source.col(s);
        }
    }
}

void Trainer::sampleBatch() {
    const int demos = int(data_.demos.size()), b = config_.batch;
    batch_.demos = b;
    batch_.obsStart.assign(1, 0);
    batch_.targetStart.assign(1, 0);
    batch_.forced.clear();
    for (int i = 0; i < b; ++i) {
        int d;
        if (demos >= b) {  // B distinct demos
            std::swap(demoOrder_[size_t(i)], demoOrder_[size_t(i + rng_.belowInt(demos - i))]);
            d = demoOrder_[size_t(i)];
        } else {
            d = rng_.belowInt(demos);
        }
        const int samples = int(data_.demos[size_t(d)].cols());
        const int n = 1 + rng_.belowInt(std::min(config_.maxObservations, samples));
        const int m = 1 + rng_.belowInt(std::min(config_.maxTargets, samples));
        pick(d, n, batch_.obsStart.back(), false);
        batch_.obsStart.push_back(batch_.obsStart.back() + n);
        pick(d, m, batch_.targetStart.back(), true);
        batch_.targetStart.push_back(batch_.targetStart.back() + m);
        const std::vector<int>& forced = config_.assignment.empty() ? fitted_ : config_.assignment;
        batch_.forced.push_back(forced.empty() ? -1 : forced[size_t(d)]);
    }
    batch_.quantize = !inWarmup();
    batch_.decodeEncoding = config_.decodeEncoding && !config_.assignment.empty();
}

LossTerms Trainer::step() {
    sampleBatch();
    const LossTerms loss = net_.lossAndGradient(params_.data(), batch_, grad_.data());
    const float norm = grad_.norm();  // not finite when any element is not
    checkFinite(loss, norm);
    clipGradient(norm);
    adam_.step(params_.data(), grad_.data());
    ++iteration_;
    for (int i = 0; i < batch_.demos; ++i) {
        const int k = lastCodes()[size_t(i)];
        if (k >= 0) ++usageSinceRestart_[size_t(k)];
    }
    if (config_.codebookInit && iteration_ == warmup_) initCodebook();
    if (fitting()) {
        const int fitUntil =
            config_.fitUntil >= 0 ? config_.fitUntil : int(0.6 * config_.iterations);
        // Relative by default, so a short budget still reassigns (2,500 fixed iterations never
        // came within a 3,000-iteration run).
        const int delay = config_.fitDelay >= 0 ? config_.fitDelay : config_.iterations / 4;
        const int since = iteration_ - fitStart() - delay;
        if (iteration_ == fitStart())
            startFit();
        else if (since >= 0 && iteration_ <= fitUntil && since % config_.fitInterval == 0)
            refit();
        return loss;
    }
    const int until =
        config_.restartUntil >= 0 ? config_.restartUntil : int(0.8 * config_.iterations);
    if (config_.restartDeadCodes && config_.assignment.empty() && !inWarmup() &&
        iteration_ <= until && iteration_ - lastRestartCheck_ >= config_.restartInterval)
        restartDeadCodes();
    return loss;
}

void Trainer::checkFinite(const LossTerms& loss, float gradientNorm) const {
    const bool lossOk =
        std::isfinite(loss.total) && std::isfinite(loss.nll) && std::isfinite(loss.vq);
    if (lossOk && std::isfinite(gradientNorm)) return;
    const std::string what =
        lossOk ? "the gradient's norm is not finite (loss " + numberText("%.4g", loss.total) + ")"
               : "the loss is " + numberText("%g", loss.total) + " (nll " +
                     numberText("%g", loss.nll) + ", vq " + numberText("%g", loss.vq) + ")";
    throw TrainingDiverged("training diverged at iteration " + std::to_string(iteration_ + 1) +
                               " of " + std::to_string(config_.iterations) + ": " + what +
                               "; lower the learning rate (now " +
                               numberText("%g", config_.learningRate) + ")",
                           iteration_ + 1);
}

void Trainer::clipGradient(float norm) {
    if (config_.clipFactor <= 0 && config_.clipNorm <= 0) return;
    float limit = std::numeric_limits<float>::infinity();
    if (config_.clipNorm > 0) limit = float(config_.clipNorm);
    if (config_.clipFactor > 0 && normAverage_ > 0)
        limit = std::min(limit, float(config_.clipFactor) * normAverage_);
    if (norm > limit) grad_ *= limit / norm;
    const float kept = std::min(norm, limit);
    normAverage_ = normAverage_ > 0 ? 0.99f * normAverage_ + 0.01f * kept : kept;
}

Eigen::MatrixXd Trainer::encodings() const {
    Eigen::MatrixXd z(net_.layout().latent, Eigen::Index(data_.demos.size()));
    for (size_t d = 0; d < data_.demos.size(); ++d)
        z.col(Eigen::Index(d)) = net_.encode(params_.data(), data_.demos[d]).cast<double>();
    return z;
}

void Trainer::initCodebook() {
    const NetLayout& layout = net_.layout();
    const Eigen::MatrixXd z = encodings();
    Eigen::Map<Eigen::MatrixXf> codebook(params_.data() + layout.codebook, layout.latent,
                                         layout.codes);
    const Eigen::MatrixXd current = codebook.cast<double>();
    codebook = seedCodebook(z, current, config_.assignment, rng_).cast<float>();
    adam_.reset(layout.codebook, Eigen::Index(layout.latent) * layout.codes);
    std::fill(usageSinceRestart_.begin(), usageSinceRestart_.end(), 0);
    lastRestartCheck_ = iteration_;
}

// Moves each code no batch used since the last check onto the batch encoding its own code
// explains worst, so it starts where the quantization error is largest.
void Trainer::restartDeadCodes() {
    const NetWorkspace<float>& ws = net_.workspace();
    std::vector<int> order(size_t(batch_.demos));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return ws.dist(ws.codes[size_t(a)], a) > ws.dist(ws.codes[size_t(b)], b);
    });
    const NetLayout& layout = net_.layout();
    size_t next = 0;
    for (int k = 0; k < layout.codes && next < order.size(); ++k) {
        if (usageSinceRestart_[size_t(k)] > 0) continue;
        const Eigen::Index at = layout.codebook + Eigen::Index(k) * layout.latent;
        Eigen::Map<Eigen::VectorXf>(params_.data() + at, layout.latent) = ws.ze.col(order[next++]);
        adam_.reset(at, layout.latent);
    }
    std::fill(usageSinceRestart_.begin(), usageSinceRestart_.end(), 0);
    lastRestartCheck_ = iteration_;
}

// The first assignment: k-means on the demos' trajectories, then every code at the mean
// encoding of its demos.
void Trainer::startFit() {
    const NetLayout& layout = net_.layout();
    fitted_ = kMeansLabels(fitFeatures_, layout.codes, config_.fitRestarts, rng_);
    Eigen::Map<Eigen::MatrixXf> codebook(params_.data() + layout.codebook, layout.latent,
                                         layout.codes);
    codebook = seedCodebook(encodings(), codebook.cast<double>(), fitted_, rng_).cast<float>();
    adam_.reset(layout.codebook, Eigen::Index(layout.latent) * layout.codes);
}

// The EM step. A code that keeps none of its demos (it was emptied, then took half of another
// code) starts from its new demos' mean encoding, so its decoding can move away from the code
// it split from.
void Trainer::refit() {
    const NetLayout& layout = net_.layout();
    const Eigen::MatrixXd fit = codeFit(net_, params_.data(), fitGrid_);
    const std::vector<int> before = fitted_;
    fitted_ = refitAssignment(fit, before, fitFeatures_, config_.fitMargin, rng_);
    std::vector<bool> kept(size_t(layout.codes), false);
    for (size_t d = 0; d < fitted_.size(); ++d)
        if (before[d] == fitted_[d]) kept[size_t(fitted_[d])] = true;
    const Eigen::MatrixXd z = encodings();
    for (int k = 0; k < layout.codes; ++k) {
        if (kept[size_t(k)]) continue;
        int count = 0;
        const Eigen::VectorXd mean = labelMean(z, fitted_, k, count);
        if (count == 0) continue;
        const Eigen::Index at = layout.codebook + Eigen::Index(k) * layout.latent;
        Eigen::Map<Eigen::VectorXf>(params_.data() + at, layout.latent) = mean.cast<float>();
        adam_.reset(at, layout.latent);
    }
}

VqCnmp Trainer::model(const TrainingRecord& record) const {
    VqCnmp model(modelConfig_, data_.channels, data_.stats, data_.sigmaFloor,
                 std::vector<float>(params_.begin(), params_.end()), record);
    model.setPoseMap(data_.poseMap);
    return model;
}

}  // namespace sb
