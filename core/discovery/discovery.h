// The whole discovery: fold, skill count, selection, discovered skills, self-supervised
// retraining, metrics; and its report as JSON. One implementation for the CLI and the GUI.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/data/ground_truth.h"
#include "core/discovery/fold.h"
#include "core/discovery/metrics.h"
#include "core/discovery/selection.h"
#include "core/model/vq_cnmp.h"
#include "core/util/json_fields.h"

namespace sb {

// A used code of the selected model. Ids are 0.. in the order of each skill's first member
// demo (dataset order), so they do not depend on the code numbering of the run; the
// self-supervised model uses code = id.
struct DiscoveredSkill {
    int id = 0;
    int code = 0;                      // the code in the selected model
    std::vector<std::string> members;  // demo ids
    Decoding decoded;                  // selected model, decode(code) at 100 even times
};

std::vector<DiscoveredSkill> discoveredSkills(const VqCnmp& model, const Dataset& dataset,
                                              const std::vector<int>& assignment);

// Per size, against the ground truth.
struct SizeMetrics {
    int size = 0;
    int runs = 0;
    int perfect = 0;  // runs whose partition equals the true one
    double meanAccuracy = 0.0;
    double meanAri = 0.0;
    bool selectedPerfect = false;  // the consensus selection among this size's runs
    bool lowestLossPerfect = false;
};

struct DiscoveryReport {
    std::vector<std::string> demoIds;  // dataset order
    std::vector<std::string> channels;
    FoldSettings settings;
    std::vector<RunResult> runs;
    SkillCountEstimate count;
    Selection selection;   // consensus, among runs of count.size
    Selection lowestLoss;  // the paper's rule, same runs
    std::vector<DiscoveredSkill> skills;
    std::vector<SizeMetrics> metrics;  // empty without ground truth
    std::filesystem::path truth;       // the labels file the metrics used
    bool retrained = false;            // skills.model exists
};

// Files in a discovery folder.
struct DiscoveryFiles {
    std::filesystem::path dir;
    std::filesystem::path report() const { return dir / "report.json"; }
    std::filesystem::path selected() const { return dir / "selected.model"; }
    std::filesystem::path skills() const { return dir / "skills.model"; }
    // Every finished run's model, kept so a resumed fold can still select any run.
    std::filesystem::path run(int size, std::uint64_t seed) const;
};

struct DiscoveryCallbacks {
    // Once, before the fold trains (calling thread): its runs already finished (those a resume
    // keeps) and its runs in all.
    std::function<void(size_t finished, size_t total)> foldStarting;
    FoldCallbacks fold;                                         // see runFold
    std::function<void(const TrainProgress&)> retrainProgress;  // calling thread
    std::function<void(const std::string&)> log;                // calling thread
};

// The first difference that keeps `now` from resuming `old`'s fold: the demonstrations, the
// channels or any training setting (path "settings.training.train.batch"); nothing when it
// can. The CLI's --resume and the GUI's Resume both ask this.
std::optional<JsonDifference> foldDifference(const DiscoveryReport& old,
                                             const DiscoveryReport& now);

// The self-supervised retraining's iteration budget: three times a discovery run's. Its decoder
// learns each skill's variations, not only its mean (see docs/planning.md).
int retrainIterations(int discoveryIterations);

// Runs (or, with resume, continues) the fold in `dir`, writing report.json after every finished
// run (atomically) and the run models; then estimates the skill count, selects, writes
// selected.model, retrains self-supervised (skills.model) and writes the final report.
// `truth` (optional) only feeds the metrics. A stop request returns the report so far with the
// finished runs (report.json on disk lets --resume continue). Throws sb::Error for bad
// settings, InputError for a report in `dir` that does not match the dataset or settings when
// resuming, std::runtime_error for disk errors.
DiscoveryReport runDiscovery(const Dataset& dataset, const FoldSettings& settings,
                             const std::filesystem::path& dir, bool resume,
                             const GroundTruth* truth, const DiscoveryCallbacks& callbacks,
                             std::stop_token stop = {});

// The same steps and files as runDiscovery after its fold, for a fold whose runs were trained as
// separate tasks (fold_folder.h) in `dir`. Throws InputError naming the first run that has not
// finished or whose result cannot be merged, or fold.json when `dataset` is not the fold's.
DiscoveryReport mergeFoldTasks(const Dataset& dataset, const std::filesystem::path& dir,
                               const GroundTruth* truth, const DiscoveryCallbacks& callbacks,
                               std::stop_token stop = {});

// Pieces of report.json that a fold run on a cluster writes in its own files (fold_folder.h):
// the settings, and one run. The readers throw InputError naming the file and the field.
nlohmann::json foldSettingsToJson(const FoldSettings& settings);
FoldSettings foldSettingsFromJson(const JsonFields& fields);
nlohmann::json runToJson(const RunResult& run, const std::vector<std::string>& demoIds);
RunResult runFromJson(const JsonFields& fields, const std::vector<std::string>& demoIds);

nlohmann::json reportToJson(const DiscoveryReport& report);
// report.json leaves out the skills' decoded trajectories (selected.model recomputes them), so
// reportFromJson and loadReport return skills with an empty `decoded`: a caller that needs them
// calls discoveredSkills(loadModel(selected.model), dataset, runs[selection.run].assignment).
// Throws InputError naming `file` and the field.
DiscoveryReport reportFromJson(const nlohmann::json& json, const std::filesystem::path& file);
DiscoveryReport loadReport(const std::filesystem::path& file);

// The paper-shaped table: rows perfect clustering, accuracy, ARI; one column per size.
std::string formatMetricsTable(const std::vector<SizeMetrics>& metrics);

}  // namespace sb
