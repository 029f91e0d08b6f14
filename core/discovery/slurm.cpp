// Slurm job arrays for a fold: sbatch to submit, squeue to watch, result files to tell what is
// done, and a comma list of the lost tasks to resubmit them.
#include "core/discovery/slurm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>
#include <set>
#include <system_error>
#include <thread>

#include "core/util/atomic_file.h"
#include "core/util/json_fields.h"
#include "core/util/program.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// "0-39%4", "3,7,9%4": the indices as Slurm's --array wants them.
std::string arraySpec(const std::vector<int>& indices, int parallelism) {
    std::string spec;
    for (size_t i = 0; i < indices.size();) {
        size_t j = i;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
        spec += (spec.empty() ? "" : ",") + std::to_string(indices[i]);
        if (j > i) spec += "-" + std::to_string(indices[j]);
        i = j + 1;
    }
    if (parallelism > 0) spec += "%" + std::to_string(parallelism);
    return spec;
}

ProgramRun runSlurm(const std::vector<std::string>& argv) {
    try {
        return runProgram(argv);
    } catch (const Error& e) {
        throw SlurmError(std::string(e.what()) + ": is Slurm installed here?");
    }
}

json optionsJson(const SlurmOptions& o) {
    return {{"partition", o.partition}, {"arrayParallelism", o.arrayParallelism},
            {"timeLimit", o.timeLimit}, {"memory", o.memory},
            {"sbatchArgs", o.sbatchArgs}, {"retries", o.retries}, {"runsPerTask", o.runsPerTask}};
}

}  // namespace

std::string validateSlurmOptions(const SlurmOptions& o) {
    if (o.arrayParallelism < 0) return "array parallelism must not be negative";
    if (o.retries < 0) return "retries must not be negative";
    if (o.runsPerTask < 1) return "runs per task must be at least 1";
    static const std::regex time(R"((\d+-)?\d+(:\d\d){0,2})");
    if (!o.timeLimit.empty() && !std::regex_match(o.timeLimit, time))
        return "time limit '" + o.timeLimit + "' is not a Slurm time (MM, HH:MM:SS, D-HH:MM:SS)";
    for (const std::string& a : o.sbatchArgs)
        if (a.empty() || a.front() != '-' || a.find('\n') != std::string::npos)
            return "sbatch argument '" + a + "' is not one option (like --qos=high)";
    return {};
}

fs::path sbatchScriptFile(const fs::path& dir) { return dir / "discover.sbatch"; }
fs::path slurmFoldFile(const fs::path& dir) { return dir / "slurm.json"; }
fs::path taskLog(const fs::path& dir, const std::string& job, int index) {
    return dir / "logs" / (job + "_" + std::to_string(index) + ".out");
}

std::string sbatchScript(const SlurmOptions& o, const fs::path& dir, const fs::path& cli,
                         int runs) {
    const fs::path abs = fs::absolute(dir);
    const int tasks = taskCount(runs, o);
    std::string s = "#!/bin/bash\n"
                    "# One skill-discovery run per task: written by skillbench-cli discover --slurm.\n"
                    "#SBATCH --job-name=skillbench-discover\n"
                    "#SBATCH --array=" +
                    (tasks == 1 ? std::string("0") : "0-" + std::to_string(tasks - 1)) +
                    (o.arrayParallelism > 0 ? "%" + std::to_string(o.arrayParallelism) : "") +
                    "\n"
                    "#SBATCH --ntasks=1\n"
                    "#SBATCH --cpus-per-task=1\n"
                    "#SBATCH --output=" +
                    (abs / "logs" / "%A_%a.out").string() +
                    "\n"
                    "#SBATCH --signal=B:TERM@60\n";
    if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
    if (!o.timeLimit.empty()) s += "#SBATCH --time=" + o.timeLimit + "\n";
    if (!o.memory.empty()) s += "#SBATCH --mem=" + o.memory + "\n";
    for (const std::string& a : o.sbatchArgs) s += "#SBATCH " + a + "\n";
    const std::string run = shellWord(fs::absolute(cli).string()) + " discover --run-index ";
    const std::string out = " --out " + shellWord(abs.string());
    if (o.runsPerTask == 1) return s + "exec " + run + "\"$SLURM_ARRAY_TASK_ID\"" + out + "\n";
    const std::string m = std::to_string(o.runsPerTask);
    return s + "first=$((SLURM_ARRAY_TASK_ID * " + m + "))\n" +
           "for ((i = first; i < first + " + m + " && i < " + std::to_string(runs) +
           "; i++)); do\n    " + run + "\"$i\"" + out + " || exit $?\ndone\n";
}

int taskCount(int runs, const SlurmOptions& o) {
    return (runs + o.runsPerTask - 1) / o.runsPerTask;
}

std::pair<int, int> taskRuns(int task, int runs, const SlurmOptions& o) {
    return {task * o.runsPerTask, std::min(runs, (task + 1) * o.runsPerTask) - 1};
}

std::vector<std::string> SlurmFold::jobs() const {
    std::vector<std::string> out;
    for (const SlurmTask& t : tasks)
        if (!t.job.empty() && std::find(out.begin(), out.end(), t.job) == out.end())
            out.push_back(t.job);
    return out;
}

void saveSlurmFold(const SlurmFold& fold, const fs::path& dir) {
    json tasks = json::array();
    for (const SlurmTask& t : fold.tasks) tasks.push_back({t.job, t.attempts});
    const json doc = {{"version", 1}, {"options", optionsJson(fold.options)}, {"tasks", tasks}};
    writeFileAtomically(slurmFoldFile(dir), doc.dump(1) + "\n");
}

SlurmFold loadSlurmFold(const fs::path& dir) {
    const fs::path file = slurmFoldFile(dir);
    const json doc = parseJson(readWholeFile(file), file);
    const JsonFields f(doc, "", file);
    if (f.integer("version", 1, 1) != 1) f.fail("version", "is not 1");
    SlurmFold fold;
    const JsonFields o = f.child("options");
    fold.options.partition = o.text("partition");
    fold.options.arrayParallelism = o.count("arrayParallelism");
    fold.options.timeLimit = o.text("timeLimit");
    fold.options.memory = o.text("memory");
    fold.options.sbatchArgs = o.texts("sbatchArgs");
    fold.options.retries = o.count("retries");
    if (o.has("runsPerTask")) fold.options.runsPerTask = std::max(1, o.count("runsPerTask"));
    const json& tasks = f.array("tasks");
    for (size_t i = 0; i < tasks.size(); ++i) {
        const json& t = tasks[i];
        if (!t.is_array() || t.size() != 2 || !t[0].is_string() || !t[1].is_number_unsigned())
            f.fail("tasks", "entry " + std::to_string(i) + " is not [job, attempts]");
        fold.tasks.push_back({t[0].get<std::string>(), t[1].get<int>()});
    }
    return fold;
}

void submitTasks(SlurmFold& fold, const fs::path& dir, const std::vector<int>& indices) {
    std::error_code ec;
    fs::create_directories(dir / "logs", ec);
    if (ec) throw std::runtime_error("cannot create " + (dir / "logs").string() + ": " + ec.message());
    const ProgramRun run =
        runSlurm({"sbatch", "--parsable",
                  "--array=" + arraySpec(indices, fold.options.arrayParallelism),
                  sbatchScriptFile(dir).string()});
    const std::string job = run.out.substr(0, run.out.find_first_of(";\n"));
    if (!run.ok() || job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
        throw SlurmError("sbatch refused the submission: " +
                         (run.message().empty() ? "exit code " + std::to_string(run.exitCode)
                                                : run.message()));
    for (int i : indices) {
        SlurmTask& t = fold.tasks.at(size_t(i));
        t.job = job;
        ++t.attempts;
    }
    saveSlurmFold(fold, dir);
}

SlurmFold submitSlurmFold(const FoldSpec& spec, const SlurmOptions& options, const fs::path& dir,
                          const fs::path& cli) {
    const int runs = int(foldRuns(spec.settings).size());
    writeFoldSpec(spec, dir);
    writeFileAtomically(sbatchScriptFile(dir), sbatchScript(options, dir, cli, runs));
    const int tasks = taskCount(runs, options);
    SlurmFold fold{options, std::vector<SlurmTask>(size_t(tasks))};
    std::vector<int> all(static_cast<size_t>(tasks));
    for (int i = 0; i < tasks; ++i) all[size_t(i)] = i;
    try {
        submitTasks(fold, dir, all);
    } catch (const SlurmError&) {
        std::error_code ec;
        fs::remove(FoldFolder{dir}.spec(), ec);
        fs::remove(sbatchScriptFile(dir), ec);
        fs::remove(dir / "runs", ec);  // only when empty, as they were made
        fs::remove(dir / "logs", ec);
        throw;
    }
    return fold;
}

std::vector<std::pair<int, std::string>> queuedTasks(const std::vector<std::string>& jobs) {
    std::vector<std::pair<int, std::string>> out;
    if (jobs.empty()) return out;
    std::string list;
    for (const std::string& j : jobs) list += (list.empty() ? "" : ",") + j;
    const ProgramRun run =
        runSlurm({"squeue", "--noheader", "--array", "--jobs=" + list, "--format=%i|%T"});
    // Jobs that all left the queue are "invalid" to squeue: nothing is queued.
    if (!run.ok()) {
        if (run.message().find("Invalid job id") != std::string::npos) return out;
        throw SlurmError("squeue failed: " + run.message());
    }
    static const std::regex line(R"((\d+)_(\d+)\|(\w+))");
    std::smatch m;
    std::string::const_iterator at = run.out.begin();
    while (std::regex_search(at, run.out.cend(), m, line)) {
        out.emplace_back(std::stoi(m[2]), m[3]);
        at = m.suffix().first;
    }
    return out;
}

SlurmWatch watchSlurmFold(const FoldSpec& spec, const fs::path& dir, SlurmFold& fold,
                          const std::function<void(const SlurmProgress&)>& progress,
                          std::stop_token stop, std::chrono::milliseconds poll) {
    const int runs = int(foldRuns(spec.settings).size());
    const int tasks = int(fold.tasks.size());
    std::vector<bool> done(size_t(runs), false), seen(done);
    std::vector<int> resubmitted(size_t(tasks), 0);
    const Clock::time_point start = Clock::now();
    int doneAtStart = -1;
    for (;;) {
        SlurmProgress p;
        p.total = runs;
        // The queue first, then the result files: a task that ends in between is then seen
        // queued or done, never lost.
        const std::vector<std::pair<int, std::string>> inQueue = queuedTasks(fold.jobs());
        for (int i = 0; i < runs; ++i) {
            if (!done[size_t(i)]) done[size_t(i)] = loadRunResult(spec, dir, i).has_value();
            if (done[size_t(i)] && !seen[size_t(i)]) p.finished.push_back(i);
            p.done += done[size_t(i)] ? 1 : 0;
        }
        seen = done;
        const auto runsLeft = [&](int task) {
            const auto [first, last] = taskRuns(task, runs, fold.options);
            int left = 0;
            for (int i = first; i <= last; ++i) left += done[size_t(i)] ? 0 : 1;
            return left;
        };
        std::set<int> queued;
        for (const auto& [task, state] : inQueue) {
            if (task < 0 || task >= tasks || runsLeft(task) == 0) continue;
            queued.insert(task);
            (state == "RUNNING" || state == "COMPLETING" ? p.running : p.pending) += runsLeft(task);
        }
        SlurmWatch watch;
        std::vector<int> lost;
        int failedRuns = 0;
        for (int t = 0; t < tasks; ++t) {
            const int left = runsLeft(t);
            if (left == 0 || queued.count(t)) continue;
            if (resubmitted[size_t(t)] < fold.options.retries) {
                lost.push_back(t);
                p.retrying += left;
                continue;
            }
            const SlurmTask& task = fold.tasks[size_t(t)];
            const auto [first, last] = taskRuns(t, runs, fold.options);
            watch.failed.push_back({t, first, last, task.attempts, taskLog(dir, task.job, t)});
            failedRuns += left;
        }
        p.failed = failedRuns;
        if (doneAtStart < 0) doneAtStart = p.done;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        if (p.done > doneAtStart)
            p.secondsLeft = elapsed / (p.done - doneAtStart) * (runs - p.done);
        if (progress) progress(p);
        watch.complete = p.done == runs;
        if (watch.complete || (lost.empty() && p.done + p.failed == runs)) return watch;
        if (!lost.empty()) submitTasks(fold, dir, lost);
        for (int t : lost) ++resubmitted[size_t(t)];
        const Clock::time_point next = Clock::now() + poll;
        while (Clock::now() < next) {
            if (stop.stop_requested()) return {};
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }
}

std::string slurmProgressText(const SlurmProgress& p) {
    std::string line = "slurm: " + std::to_string(p.done) + "/" + std::to_string(p.total) +
                       " done, " + std::to_string(p.running) + " running, " +
                       std::to_string(p.pending) + " pending";
    if (p.retrying) line += ", " + std::to_string(p.retrying) + " resubmitted";
    if (p.failed) line += ", " + std::to_string(p.failed) + " failed";
    if (p.secondsLeft >= 0) line += ", about " + std::to_string(std::lround(p.secondsLeft)) + " s left";
    return line;
}

std::optional<DiscoveryReport> finishSlurmFold(
    const Dataset& dataset, const FoldSpec& spec, const fs::path& dir, SlurmFold& fold,
    const GroundTruth* truth, const DiscoveryCallbacks& callbacks,
    const std::function<void(const SlurmProgress&)>& progress, std::stop_token stop,
    std::chrono::milliseconds poll) {
    const SlurmWatch watch = watchSlurmFold(spec, dir, fold, progress, stop, poll);
    if (stop.stop_requested()) return std::nullopt;
    if (!watch.complete) {
        const bool packed = fold.options.runsPerTask > 1;
        std::string what = std::to_string(watch.failed.size()) + " of " +
                           std::to_string(fold.tasks.size()) +
                           (packed ? " tasks" : " runs") + " failed on every try:";
        for (const FailedTask& f : watch.failed)
            what += (packed ? "\n  task " + std::to_string(f.index) + " (runs " +
                                  std::to_string(f.firstRun) + "-" + std::to_string(f.lastRun) + ", "
                            : "\n  run " + std::to_string(f.index) + " (") +
                    std::to_string(f.attempts) + " tries), see " + f.log.string();
        throw SlurmError(what);
    }
    DiscoveryReport report = mergeFoldTasks(dataset, dir, truth, callbacks, stop);
    if (!report.retrained) return std::nullopt;
    return report;
}

}  // namespace sb
