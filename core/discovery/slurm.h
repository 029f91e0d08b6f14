// A fold (fold_folder.h) as one Slurm job array: the batch script, submission, watching the
// tasks, and resubmitting those that failed or vanished. Slurm's own commands (sbatch, squeue)
// do the work, run as programs; this is no scheduler of its own.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/discovery/discovery.h"
#include "core/discovery/fold_folder.h"
#include "core/util/diagnostic.h"

namespace sb {

// sbatch missing, a submission the cluster refused, squeue failing: the message quotes Slurm.
class SlurmError : public Error {
public:
    using Error::Error;
};

struct SlurmOptions {
    std::string partition;                // --partition; empty = the cluster's default
    int arrayParallelism = 0;             // at most N tasks at once (--array=...%N); 0 = no cap
    std::string timeLimit;                // --time per task, e.g. 01:00:00; empty = partition's
    std::string memory;                   // --mem per task, e.g. 2G; empty = partition's
    std::vector<std::string> sbatchArgs;  // more #SBATCH options, as given
    int retries = 2;                      // resubmissions of a task that failed or vanished
    // Runs one array task trains one after the other: Slurm starts a task about once a second
    // after one ends, which packing hides for short runs.
    int runsPerTask = 1;
};

// The array tasks of a fold of `runs` runs, and the runs task `task` trains (first, last).
int taskCount(int runs, const SlurmOptions& options);
std::pair<int, int> taskRuns(int task, int runs, const SlurmOptions& options);

// Empty when usable, else a sentence naming the option.
std::string validateSlurmOptions(const SlurmOptions& options);

// DIR/discover.sbatch: an array of one task per run, each `cli discover --run-index
// $SLURM_ARRAY_TASK_ID --out DIR`, logs in DIR/logs/JOB_TASK.out, SIGTERM to the task a minute
// before its time limit.
std::string sbatchScript(const SlurmOptions& options, const std::filesystem::path& dir,
                         const std::filesystem::path& cli, int runs);
std::filesystem::path sbatchScriptFile(const std::filesystem::path& dir);
std::filesystem::path taskLog(const std::filesystem::path& dir, const std::string& job, int index);

// What DIR/slurm.json remembers of a submitted fold, so that --resume (or the GUI, reopened)
// picks it up: per task, the job that last ran it and how often it was submitted.
struct SlurmTask {
    std::string job;
    int attempts = 0;
};
struct SlurmFold {
    SlurmOptions options;
    std::vector<SlurmTask> tasks;  // one per array task (taskCount)
    std::vector<std::string> jobs() const;  // every job id, in submission order
};
void saveSlurmFold(const SlurmFold& fold, const std::filesystem::path& dir);  // atomic
SlurmFold loadSlurmFold(const std::filesystem::path& dir);  // InputError naming the field
std::filesystem::path slurmFoldFile(const std::filesystem::path& dir);

// Submits the tasks `indices` of DIR/discover.sbatch (sbatch --parsable --array=...) and records
// them in `fold` and DIR/slurm.json. Throws SlurmError quoting sbatch.
void submitTasks(SlurmFold& fold, const std::filesystem::path& dir, const std::vector<int>& indices);

// Writes DIR/fold.json and DIR/discover.sbatch (its tasks run `cli`) and submits every run as
// one array. When sbatch refuses (SlurmError), what this wrote is removed again.
SlurmFold submitSlurmFold(const FoldSpec& spec, const SlurmOptions& options,
                          const std::filesystem::path& dir, const std::filesystem::path& cli);

// Task index -> Slurm state ("PENDING", "RUNNING", ...) of the given jobs' tasks still in the
// queue (squeue). Throws SlurmError quoting squeue.
std::vector<std::pair<int, std::string>> queuedTasks(const std::vector<std::string>& jobs);

struct SlurmProgress {
    int total = 0, done = 0, running = 0, pending = 0, retrying = 0, failed = 0;
    double secondsLeft = -1.0;  // from the pace of the runs finished while watching; -1 unknown
    std::vector<int> finished;  // runs whose result appeared since the last look (the first: all)
};
// "slurm: 3/40 done, 2 running, 35 pending, about 80 s left"
std::string slurmProgressText(const SlurmProgress& progress);
struct FailedTask {
    int index = 0;  // the array task
    int firstRun = 0, lastRun = 0;
    int attempts = 0;
    std::filesystem::path log;  // its last attempt's log
};
struct SlurmWatch {
    bool complete = false;            // every run has its result
    std::vector<FailedTask> failed;   // tasks that failed 1 + retries times
};

// Watches until every run has its result, or every run without one is out of tries, or `stop`
// (the jobs keep running). A task that is neither done nor in the queue failed or vanished: it is
// resubmitted (with the others found so, as one comma list) up to `retries` times per watch, so
// a fold picked up again gives its failed tasks that many tries more. `progress` is called after every look, every `poll`.
SlurmWatch watchSlurmFold(const FoldSpec& spec, const std::filesystem::path& dir, SlurmFold& fold,
                          const std::function<void(const SlurmProgress&)>& progress,
                          std::stop_token stop,
                          std::chrono::milliseconds poll = std::chrono::seconds(5));

// Watches the fold to its end, then merges it as a local fold ends (mergeFoldTasks): the report,
// or nothing when `stop` came first (the jobs keep running). Throws SlurmError listing each task
// that failed on every try with its log.
std::optional<DiscoveryReport> finishSlurmFold(
    const Dataset& dataset, const FoldSpec& spec, const std::filesystem::path& dir,
    SlurmFold& fold, const GroundTruth* truth, const DiscoveryCallbacks& callbacks,
    const std::function<void(const SlurmProgress&)>& progress, std::stop_token stop,
    std::chrono::milliseconds poll = std::chrono::seconds(5));

}  // namespace sb
