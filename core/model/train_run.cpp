// train(): a whole run with progress reports, plateau stop and cancellation.
#include <algorithm>
#include <chrono>
#include <limits>

#include "core/model/trainer.h"

namespace sb {

namespace {

// Running mean of loss terms and code usage over one report interval.
struct Interval {
    LossTerms sum;
    int count = 0;
    std::vector<int> usage;

    void add(const LossTerms& l) {
        sum.nll += l.nll;
        sum.vq += l.vq;
        sum.total += l.total;
        ++count;
    }
    LossTerms mean() const {
        const double n = count > 0 ? count : 1;
        return {sum.nll / n, sum.vq / n, sum.total / n};
    }
    void clear() {
        sum = {};
        count = 0;
        std::fill(usage.begin(), usage.end(), 0);
    }
};

TrainProgress report(int iteration, int iterations, bool warmup, const LossTerms& loss,
                     const std::vector<int>& usage, double seconds) {
    TrainProgress p;
    p.iteration = iteration;
    p.iterations = iterations;
    p.warmup = warmup;
    p.loss = loss;
    p.usage = usage;
    p.codesUsed = int(std::count_if(usage.begin(), usage.end(), [](int u) { return u > 0; }));
    p.seconds = seconds;
    return p;
}

}  // namespace

TrainResult train(const Dataset& dataset, const ModelConfig& model, const TrainConfig& config,
                  std::uint64_t seed, const TrainProgressFn& progress, std::stop_token stop) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    Trainer trainer(dataset, model, config, seed);
    Interval interval;
    interval.usage.assign(size_t(model.codes), 0);
    LossTerms last;
    double best = std::numeric_limits<double>::infinity();
    int stale = 0;
    bool cancelled = false, plateaued = false;
    while (trainer.iteration() < config.iterations && !plateaued) {
        if (stop.stop_requested()) {
            cancelled = true;
            break;
        }
        const bool warmup = trainer.inWarmup();
        interval.add(trainer.step());
        for (int i = 0; i < trainer.lastBatchSize(); ++i) {
            const int k = trainer.lastCodes()[size_t(i)];
            if (k >= 0) ++interval.usage[size_t(k)];
        }
        const int it = trainer.iteration();
        if (it % config.progressInterval != 0 && it != config.iterations) continue;
        last = interval.mean();
        if (progress)
            progress(report(it, config.iterations, warmup, last, interval.usage, seconds()));
        if (config.plateauPatience > 0 && !warmup) {
            if (last.total < best - config.plateauTolerance) {
                best = last.total;
                stale = 0;
            } else if (++stale >= config.plateauPatience) {
                plateaued = true;
            }
        }
        interval.clear();
    }
    if (interval.count > 0) last = interval.mean();

    TrainingRecord record;
    record.seed = seed;
    record.iterations = trainer.iteration();
    record.seconds = seconds();
    record.batch = config.batch;
    record.learningRate = config.learningRate;
    record.forced = !config.assignment.empty();
    record.finalLoss = last;
    record.config = trainingConfigJson(model, config).dump();
    TrainResult result{trainer.model(record), {}, cancelled, plateaued};
    if (!cancelled) {
        for (const Demonstration& demo : dataset.demos)
            result.assignment.push_back(result.model.encode(demo).code);
    }
    return result;
}

}  // namespace sb
