// A fold: S seeds x a list of skill-space sizes K, each run one VQ-CNMP training, run side by
// side on a pool of worker threads. Results are independent of the number of workers.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/model/model_config.h"
#include "core/model/trainer.h"

namespace sb {

struct FoldSettings {
    std::vector<int> sizes{10};  // skill-space sizes K to try
    int seeds = 10;              // runs per size, seeds firstSeed, firstSeed + 1, ...
    std::uint64_t firstSeed = 1;
    ModelConfig model;  // `codes` is replaced by each size
    TrainConfig train;  // `assignment` must be empty
    int jobs = 0;       // worker threads; 0 = std::thread::hardware_concurrency()
};

// A point of a run's loss curve, as reported every progress interval.
struct LossPoint {
    int iteration = 0;
    double total = 0.0;
    double vq = 0.0;  // NaN in the warm-up, when the VQ term is not trained
    bool operator==(const LossPoint&) const = default;
};

// One finished run, or one that failed (diverged): then `failure` says why, the losses are NaN,
// the assignment is empty, and selection, the skill count and the metrics leave it out.
struct RunResult {
    int size = 0;
    std::uint64_t seed = 0;
    LossTerms loss;               // final losses (mean over the last progress interval)
    double commitment = 0.0;      // beta * vq, the commitment part of the loss
    std::vector<int> assignment;  // code per demonstration, dataset order
    std::vector<int> usage;       // demonstrations per code (size entries)
    int codesUsed = 0;
    int iterations = 0;
    double seconds = 0.0;
    std::vector<LossPoint> curve;  // the loss every progress interval, for the loss charts
    std::string failure;           // empty for a run that finished
    bool failed() const { return !failure.empty(); }
};

// The runs of a fold in a fixed order: size-major, then seed.
struct RunKey {
    int size = 0;
    std::uint64_t seed = 0;
    bool operator==(const RunKey&) const = default;
};
std::vector<RunKey> foldRuns(const FoldSettings& settings);

// Called from worker threads (never two calls at once for the same run; calls for different
// runs may be concurrent: the callee synchronizes). `run` indexes foldRuns(settings).
struct FoldCallbacks {
    std::function<void(int run, const TrainProgress&)> progress;
    // A run finished or failed (not called for cancelled runs). The model is the run's trained
    // model; null when the run failed (RunResult::failure says why).
    std::function<void(int run, const RunResult&, const VqCnmp* model)> finished;
};

// Trains every run of foldRuns(settings) except those already in `done` (matched by size and
// seed; used to resume; done runs that are not part of the fold are dropped). Returns done + the
// new runs, in foldRuns order. A stop request ends the running trainings within one iteration
// each; finished runs are kept, cancelled ones dropped. A run that diverges is kept as failed and
// the others go on. Throws sb::Error for unusable settings (before any run starts); any other
// exception in a run stops the others and is rethrown here.
std::vector<RunResult> runFold(const Dataset& dataset, const FoldSettings& settings,
                               const std::vector<RunResult>& done, const FoldCallbacks& callbacks,
                               std::stop_token stop = {});

// Run `index` of foldRuns(settings) on its own, trained as runFold trains it: the same result
// and model, all but the measured seconds. nullopt when stopped; no model for a failed run.
// Throws sb::Error for unusable settings or an index outside the fold.
struct TrainedRun {
    RunResult result;
    std::optional<VqCnmp> model;
};
std::optional<TrainedRun> trainFoldRun(const Dataset& dataset, const FoldSettings& settings,
                                       int index, const TrainProgressFn& progress = {},
                                       std::stop_token stop = {});

// The empty string when usable; otherwise a sentence naming the field.
std::string validateFoldSettings(const FoldSettings& settings, int demos);

}  // namespace sb
