// Running a fold: independent training runs pulled one by one by a pool of worker threads.
#include "core/discovery/fold.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace sb {

std::vector<RunKey> foldRuns(const FoldSettings& settings) {
    std::vector<RunKey> keys;
    for (int size : settings.sizes) {
        for (int s = 0; s < settings.seeds; ++s)
            keys.push_back({size, settings.firstSeed + std::uint64_t(s)});
    }
    return keys;
}

std::string validateFoldSettings(const FoldSettings& settings, int demos) {
    if (settings.sizes.empty()) return "sizes: give at least one skill-space size";
    std::set<int> seen;
    for (int size : settings.sizes) {
        if (size < 1) return "sizes: " + std::to_string(size) + " is not a positive size";
        if (!seen.insert(size).second) return "sizes: " + std::to_string(size) + " is given twice";
    }
    if (settings.seeds < 1)
        return "seeds must be at least 1 (got " + std::to_string(settings.seeds) + ")";
    if (settings.jobs < 0)
        return "jobs must not be negative (got " + std::to_string(settings.jobs) + ")";
    if (!settings.train.assignment.empty())
        return "train.assignment must be empty: the fold is what finds the assignment";
    if (demos < 1) return "the dataset has no demonstrations";
    ModelConfig model = settings.model;
    model.codes = *std::max_element(settings.sizes.begin(), settings.sizes.end());
    if (const std::string e = validateModelConfig(model); !e.empty()) return "model: " + e;
    if (const std::string e = validateTrainConfig(settings.train, model, demos); !e.empty())
        return "training: " + e;
    return {};
}

namespace {

RunResult resultOf(const RunKey& key, const TrainResult& trained) {
    RunResult r;
    r.size = key.size;
    r.seed = key.seed;
    const TrainingRecord& record = trained.model.record();
    r.loss = record.finalLoss;
    r.commitment = trained.model.config().beta * record.finalLoss.vq;
    r.assignment = trained.assignment;
    r.usage.assign(size_t(key.size), 0);
    for (int code : r.assignment) {
        if (code >= 0 && code < key.size) ++r.usage[size_t(code)];
    }
    r.codesUsed = int(std::count_if(r.usage.begin(), r.usage.end(), [](int u) { return u > 0; }));
    r.iterations = record.iterations;
    r.seconds = record.seconds;
    return r;
}

RunResult failedRun(const RunKey& key, const TrainingDiverged& e, std::vector<LossPoint> curve) {
    const double nan = std::nan("");
    RunResult r;
    r.size = key.size;
    r.seed = key.seed;
    r.loss = {nan, nan, nan};
    r.commitment = nan;
    r.usage.assign(size_t(key.size), 0);
    r.iterations = e.iteration();
    r.curve = std::move(curve);
    r.failure = e.what();
    return r;
}

std::function<void(const TrainProgress&)> progressOf(const FoldCallbacks& callbacks, int run) {
    if (!callbacks.progress) return {};
    return [&callbacks, run](const TrainProgress& p) { callbacks.progress(run, p); };
}

// One run of the fold, its loss curve kept in `curve`.
TrainResult trainRun(const Dataset& dataset, const FoldSettings& settings, const RunKey& key,
                     std::vector<LossPoint>& curve, const TrainProgressFn& report,
                     std::stop_token stop) {
    ModelConfig model = settings.model;
    model.codes = key.size;
    const TrainProgressFn progress = [&](const TrainProgress& p) {
        // The VQ term is not trained in the warm-up: no point to draw there.
        curve.push_back({p.iteration, p.loss.total, p.warmup ? std::nan("") : p.loss.vq});
        if (report) report(p);
    };
    return train(dataset, model, settings.train, key.seed, progress, stop);
}

std::optional<TrainedRun> trainKey(const Dataset& dataset, const FoldSettings& settings,
                                   const RunKey& key, const TrainProgressFn& progress,
                                   std::stop_token stop) {
    std::vector<LossPoint> curve;
    TrainedRun run;
    try {
        TrainResult trained = trainRun(dataset, settings, key, curve, progress, stop);
        if (trained.cancelled) return std::nullopt;
        run.result = resultOf(key, trained);
        run.result.curve = std::move(curve);
        run.model = std::move(trained.model);
    } catch (const TrainingDiverged& e) {
        run.result = failedRun(key, e, std::move(curve));
    }
    return run;
}

// Trains run `index` into `result` (a diverged run as failed) and reports it; false when the
// run was stopped, which leaves `result` empty.
bool trainOne(const Dataset& dataset, const FoldSettings& settings, const RunKey& key, int index,
              const FoldCallbacks& callbacks, const std::stop_source& halt,
              std::optional<RunResult>& result) {
    std::optional<TrainedRun> run =
        trainKey(dataset, settings, key, progressOf(callbacks, index), halt.get_token());
    if (!run) return false;
    result = std::move(run->result);
    if (callbacks.finished) callbacks.finished(index, *result, run->model ? &*run->model : nullptr);
    return true;
}

}  // namespace

std::optional<TrainedRun> trainFoldRun(const Dataset& dataset, const FoldSettings& settings,
                                       int index, const TrainProgressFn& progress,
                                       std::stop_token stop) {
    if (const std::string e = validateFoldSettings(settings, int(dataset.demos.size())); !e.empty())
        throw Error("fold settings: " + e);
    const std::vector<RunKey> keys = foldRuns(settings);
    if (index < 0 || size_t(index) >= keys.size())
        throw Error("run index " + std::to_string(index) + " is not a run of the fold (0 to " +
                    std::to_string(keys.size() - 1) + ")");
    return trainKey(dataset, settings, keys[size_t(index)], progress, stop);
}

std::vector<RunResult> runFold(const Dataset& dataset, const FoldSettings& settings,
                               const std::vector<RunResult>& done, const FoldCallbacks& callbacks,
                               std::stop_token stop) {
    // Validating here keeps the trainer's errors out of the worker threads.
    if (const std::string e = validateFoldSettings(settings, int(dataset.demos.size())); !e.empty())
        throw Error("fold settings: " + e);
    const std::vector<RunKey> keys = foldRuns(settings);
    std::vector<std::optional<RunResult>> results(keys.size());
    for (const RunResult& r : done) {
        const auto it = std::find(keys.begin(), keys.end(), RunKey{r.size, r.seed});
        if (it != keys.end()) results[size_t(it - keys.begin())] = r;
    }
    std::vector<size_t> pending;
    for (size_t i = 0; i < keys.size(); ++i)
        if (!results[i]) pending.push_back(i);

    // One source stops every worker, whether the caller asked or a run failed.
    std::stop_source halt;
    const std::stop_callback forward(stop, [&halt] { halt.request_stop(); });
    std::atomic<size_t> next{0};
    std::mutex errorMutex;
    std::exception_ptr error;
    auto work = [&] {
        while (!halt.stop_requested()) {
            const size_t n = next.fetch_add(1);
            if (n >= pending.size()) return;
            const size_t i = pending[n];
            try {
                if (!trainOne(dataset, settings, keys[i], int(i), callbacks, halt, results[i]))
                    return;  // stopped
            } catch (...) {
                const std::lock_guard lock(errorMutex);
                if (!error) error = std::current_exception();
                halt.request_stop();
                return;
            }
        }
    };
    const unsigned wanted = settings.jobs > 0 ? unsigned(settings.jobs)
                                              : std::max(1u, std::thread::hardware_concurrency());
    const size_t workers = std::min<size_t>(wanted, pending.size());
    {
        std::vector<std::jthread> pool;
        for (size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    }  // joins
    if (error) std::rethrow_exception(error);

    std::vector<RunResult> runs;
    for (std::optional<RunResult>& r : results)
        if (r) runs.push_back(std::move(*r));
    return runs;
}

}  // namespace sb
