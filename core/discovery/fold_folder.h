// A fold laid out for a cluster, one task per run (a Slurm job array, say). DIR/fold.json holds
// everything a task needs to train its run: the data and how to read it, the demonstrations and
// channels it must find there, and every setting that changes a result. Task I writes its run's
// model where the local fold does (DIR/runs/kK_sS.model), then its result as DIR/runs/I.json,
// both atomically: a result file that is there is a run that is done.
#pragma once

#include <filesystem>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/discovery/fold.h"
#include "core/project/project.h"
#include "core/util/json_fields.h"

namespace sb {

struct FoldSpec {
    DatasetBlock dataset;
    std::vector<std::string> demoIds;  // dataset order
    std::vector<std::string> channels;
    FoldSettings settings;  // `jobs` is not stored: it changes no result
};

struct FoldFolder {
    std::filesystem::path dir;
    std::filesystem::path spec() const { return dir / "fold.json"; }
    std::filesystem::path result(int index) const;  // runs/I.json
    int resultsOnDisk(int runs) const;               // how many of runs/0..runs-1.json exist
};

FoldSpec foldSpecOf(const Dataset& dataset, const FoldSettings& settings);

// Atomic; creates DIR/runs. Throws std::runtime_error when the disk refuses.
void writeFoldSpec(const FoldSpec& spec, const std::filesystem::path& dir);
// Throws InputError naming fold.json and the field.
FoldSpec loadFoldSpec(const std::filesystem::path& dir);

// The first field in which `now` differs from `old` ("settings.training.train.batch",
// "dataset.options.resample", "demoIds"); nothing when a resume may go on with `old`'s runs.
std::optional<JsonDifference> foldSpecDifference(const FoldSpec& old, const FoldSpec& now);

// Throws InputError naming DIR/fold.json when `dataset` is not the data the fold was made for.
void checkFoldData(const FoldSpec& spec, const Dataset& dataset, const std::filesystem::path& dir);

// Run `index`'s result, when its file is there and reads as that run of the fold. A file that
// does not (torn by hand, another fold's, an unknown version) counts as missing, so the run is
// redone, not merged; `problem` then says why.
std::optional<RunResult> loadRunResult(const FoldSpec& spec, const std::filesystem::path& dir,
                                       int index, std::string* problem = nullptr);

enum class FoldTaskOutcome { AlreadyDone, Trained, Stopped };

// Trains run `index` of the fold in `dir` unless its result is already there (idempotent: a
// task Slurm runs twice does the work once). `dataset` must pass checkFoldData. Throws sb::Error
// for an index outside the fold, std::runtime_error when the disk refuses.
FoldTaskOutcome runFoldTask(const Dataset& dataset, const FoldSpec& spec,
                            const std::filesystem::path& dir, int index,
                            const TrainProgressFn& progress = {}, std::stop_token stop = {});

}  // namespace sb
