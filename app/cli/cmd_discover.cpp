// `skillbench-cli discover`: a resumable fold over skill-space sizes and seeds, the skill count,
// the selected model, the discovered skills and the self-supervised model.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_options.h"
#include "core/data/ground_truth.h"
#include "core/discovery/discovery.h"
#include "core/discovery/fold_folder.h"
#include "core/discovery/slurm.h"
#include "core/util/atomic_file.h"
#include "core/util/number_text.h"
#include "core/util/program.h"

namespace sb::cli {
namespace {

constexpr int kExitInterrupted = 130;  // the shell's code for a SIGINT stop

// Set by the SIGINT handler; a signal handler may do no more than that.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) { interrupted = true; }

// Installs the handler for SIGINT (Ctrl+C) and SIGTERM (scancel, or Slurm's warning before the
// time limit) for the lifetime of the object. SA_RESETHAND: a second signal kills.
class InterruptGuard {
public:
    InterruptGuard() {
        interrupted = false;
        struct sigaction action {};
        action.sa_handler = onInterrupt;
        action.sa_flags = SA_RESETHAND;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &previousInt_);
        sigaction(SIGTERM, &action, &previousTerm_);
    }
    ~InterruptGuard() {
        sigaction(SIGINT, &previousInt_, nullptr);
        sigaction(SIGTERM, &previousTerm_, nullptr);
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
    struct sigaction previousInt_ {};
    struct sigaction previousTerm_ {};
};

// Turns the handler's flag into a stop request while it lives; polling keeps the handler trivial.
class InterruptWatcher {
public:
    InterruptWatcher()
        : thread_([this](std::stop_token done) {
              while (!done.stop_requested() && !interrupted)
                  std::this_thread::sleep_for(std::chrono::milliseconds(50));
              if (interrupted) stop_.request_stop();
          }) {}
    std::stop_token token() const { return stop_.get_token(); }

private:
    InterruptGuard guard_;
    std::stop_source stop_;
    std::jthread thread_;  // last: joined first
};

CommandSpec discoverSpec() {
    CommandSpec spec{
        "discover", "--data PATH --sizes LIST --seeds S --iterations N --out DIR", "", {}, "", 0,
        0};
    spec.description =
        "Trains S seeds at every skill-space size, estimates the number of skills, selects a\n"
        "model and retrains it self-supervised. Writes DIR/report.json (after every finished\n"
        "run), DIR/runs/, DIR/selected.model and DIR/skills.model. Ctrl+C stops and keeps the\n"
        "finished runs; --resume continues. --truth only feeds the metrics table.";
    spec.options.push_back({"data", "PATH", "a folder or file of demonstrations"});
    for (OptionSpec& o : importOptionSpecs()) spec.options.push_back(std::move(o));
    spec.options.push_back({"sizes", "LIST", "skill-space sizes, e.g. 3,5,10,20 (default 10)"});
    spec.options.push_back({"seeds", "S", "runs per size (default 10)"});
    spec.options.push_back({"first-seed", "N", "seed of the first run (default 1)"});
    spec.options.push_back({"iterations", "N", "iteration budget per run (default 10000)"});
    spec.options.push_back({"jobs", "J", "runs side by side (default: one per core)"});
    spec.options.push_back({"batch", "B", "demonstrations per iteration (default 8)"});
    spec.options.push_back({"lr", "X", "Adam learning rate (default 0.001)"});
    spec.options.push_back({"latent", "N", "size of the latent and code vectors (default 128)"});
    spec.options.push_back(
        {"hidden", "LIST", "hidden layer sizes of encoder and decoder, e.g. 64,64"});
    spec.options.push_back(
        {"time-features", "F", "sin/cos time features the decoder sees (default 0)"});
    spec.options.push_back({"truth", "FILE", "ground-truth labels (JSON demo id -> skill)"});
    spec.options.push_back({"resume", "", "continue the discovery in DIR"});
    spec.options.push_back({"run-index", "I",
                            "train run I of the fold DIR/fold.json describes (one cluster task)"});
    spec.options.push_back({"slurm", "", "run the fold as a Slurm job array (sbatch on PATH)"});
    spec.options.push_back({"partition", "P", "Slurm partition (default: the cluster's)"});
    spec.options.push_back({"array-parallelism", "N", "at most N tasks at once (default: no cap)"});
    spec.options.push_back({"time", "HH:MM:SS", "time limit per task (default: the partition's)"});
    spec.options.push_back({"mem", "M", "memory per task, e.g. 2G (default: the partition's)"});
    spec.options.push_back({"sbatch-arg", "ARG", "one more sbatch option, e.g. --sbatch-arg=--qos=high",
                            true});
    spec.options.push_back({"retries", "R", "resubmissions of a failed task (default 2)"});
    spec.options.push_back({"runs-per-task", "M", "runs one array task trains in turn (default 1)"});
    spec.options.push_back({"no-wait", "", "submit and return; --resume later merges"});
    spec.options.push_back({"poll", "S", "seconds between looks at the Slurm queue (default 5)"});
    spec.options.push_back({"out", "DIR", "the discovery folder (created if missing)"});
    return spec;
}

FoldSettings settingsFrom(const ParsedArgs& args) {
    FoldSettings s;
    if (args.has("sizes")) s.sizes = args.positiveList("sizes");
    s.seeds = args.intValue("seeds", s.seeds, 1, 1000000);
    s.firstSeed = std::uint64_t(args.intValue("first-seed", int(s.firstSeed), 0, 2147483647));
    s.train.iterations = args.intValue("iterations", s.train.iterations, 1, 2000000000);
    s.train.batch = args.intValue("batch", s.train.batch, 1, 100000);
    s.train.learningRate = args.positiveValue("lr", s.train.learningRate);
    s.model.latent = args.intValue("latent", s.model.latent, 1, 100000);
    if (args.has("hidden"))
        s.model.encoderHidden = s.model.decoderHidden = args.positiveList("hidden");
    s.model.timeFeatures = args.intValue("time-features", s.model.timeFeatures, 0, 64);
    s.jobs = args.intValue("jobs", 0, 0, 1024);
    return s;
}

// One line per finished run with an estimate of the time left, from any worker thread.
class RunPrinter {
public:
    // Before the fold trains: `done` runs were finished before this start, `total` in all.
    void starting(size_t done, size_t total) {
        const std::lock_guard lock(mutex_);
        finished_ = done;
        total_ = total;
    }
    void finished(const RunResult& r) {
        const std::lock_guard lock(mutex_);
        ++finished_;
        ++newRuns_;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        const double left = elapsed / double(newRuns_) * double(total_ - finished_);
        std::cout << "run " << finished_ << '/' << total_ << " K=" << r.size << " seed=" << r.seed;
        if (r.failed())
            std::cout << ": FAILED: " << r.failure;
        else
            std::cout << ": loss=" << numberText("%.4g", r.loss.total) << " codes=" << r.codesUsed
                      << " (" << numberText("%.1f", r.seconds) << " s)";
        std::cout << ", about " << numberText("%.0f", left) << " s left" << std::endl;
    }

private:
    using Clock = std::chrono::steady_clock;
    std::mutex mutex_;
    size_t total_ = 0, finished_ = 0, newRuns_ = 0;
    Clock::time_point start_ = Clock::now();
};

void printSummary(const DiscoveryReport& report, const DiscoveryFiles& files) {
    const SkillCountEstimate& c = report.count;
    std::cout << "skill count: " << c.reason << '\n'
              << "     K  runs  agreement  codes used  total loss     NLL       VQ\n";
    for (const SizeEvidence& e : c.evidence) {
        char row[160];
        std::snprintf(row, sizeof row, "%6d  %4d  %9.3f  %10.1f  %10.4g  %6.4g  %7.4g\n", e.size,
                      e.runs, e.agreement, e.meanCodesUsed, e.meanTotal, e.meanNll, e.meanVq);
        std::cout << row;
    }
    std::cout << "selected (" << selectionRuleName(report.selection.rule)
              << "): " << report.selection.reason << '\n'
              << "paper's rule (" << selectionRuleName(report.lowestLoss.rule)
              << "): " << report.lowestLoss.reason << '\n'
              << "skills: " << report.skills.size() << '\n';
    for (const DiscoveredSkill& s : report.skills) {
        std::cout << "  skill " << s.id << ": " << s.members.size()
                  << (s.members.size() == 1 ? " demo" : " demos") << " (code " << s.code << "):";
        for (const std::string& m : s.members) std::cout << ' ' << m;
        std::cout << '\n';
    }
    if (!report.metrics.empty())
        std::cout << "clustering against " << report.truth.string() << ":\n"
                  << formatMetricsTable(report.metrics);
    std::cout << "wrote " << files.report().string() << ", " << files.selected().string() << ", "
              << files.skills().string() << '\n';
}

// `--run-index I`: one run of the fold DIR/fold.json describes, as one task of a cluster array.
int runFoldTaskCommand(const ParsedArgs& args) {
    const std::filesystem::path dir = args.required("out");
    const int index = args.intValue("run-index", 0, 0, 100000000);
    const FoldSpec spec = loadFoldSpec(dir);
    if (loadRunResult(spec, dir, index)) {
        std::cout << "run " << index << " is already done" << std::endl;
        return kExitOk;
    }
    const ImportResult imported =
        importAndReport(spec.dataset.source, spec.dataset.options, std::cerr);
    checkFoldData(spec, imported.dataset, dir);
    const InterruptWatcher interrupt;
    const FoldTaskOutcome outcome =
        runFoldTask(imported.dataset, spec, dir, index, {}, interrupt.token());
    if (outcome == FoldTaskOutcome::Stopped) {
        std::cout << "run " << index << " stopped before it finished" << std::endl;
        return kExitInterrupted;
    }
    if (const std::optional<RunResult> r = loadRunResult(spec, dir, index)) {
        std::cout << "run " << index << " K=" << r->size << " seed=" << r->seed;
        if (r->failed())
            std::cout << ": FAILED: " << r->failure;
        else
            std::cout << ": loss=" << numberText("%.4g", r->loss.total)
                      << " codes=" << r->codesUsed;
        std::cout << ", wrote " << FoldFolder{dir}.result(index).string() << std::endl;
    }
    return kExitOk;
}

SlurmOptions slurmOptionsFrom(const ParsedArgs& args) {
    SlurmOptions o;
    o.partition = args.valueOr("partition", "");
    o.arrayParallelism = args.intValue("array-parallelism", 0, 0, 1000000);
    o.timeLimit = args.valueOr("time", "");
    o.memory = args.valueOr("mem", "");
    o.sbatchArgs = args.values("sbatch-arg");
    o.retries = args.intValue("retries", o.retries, 0, 100);
    o.runsPerTask = args.intValue("runs-per-task", 1, 1, 100000);
    if (const std::string e = validateSlurmOptions(o); !e.empty()) throw UsageError(e);
    return o;
}

// The fold's spec and data, either new (and submitted) or, with --resume, the folder's own.
std::pair<FoldSpec, Dataset> slurmFold(const ParsedArgs& args, const std::filesystem::path& dir,
                                       SlurmFold& fold) {
    if (args.has("resume")) {
        const FoldSpec spec = loadFoldSpec(dir);
        fold = loadSlurmFold(dir);
        Dataset data = importAndReport(spec.dataset.source, spec.dataset.options, std::cerr).dataset;
        checkFoldData(spec, data, dir);
        if (args.has("data")) {  // then the rest of the command line must be the fold's too
            const Dataset given =
                importAndReport(args.required("data"), importOptionsFrom(args), std::cerr).dataset;
            if (const auto d = foldSpecDifference(spec, foldSpecOf(given, settingsFrom(args))))
                throw UsageError("cannot resume: " + FoldFolder{dir}.spec().string() + " has " +
                                 d->path + " = " + d->was + ", this command " + d->now);
        }
        return {spec, std::move(data)};
    }
    if (std::filesystem::exists(slurmFoldFile(dir)))
        throw UsageError(dir.string() + " already holds a fold submitted to Slurm: add --resume, "
                                        "or give a new --out folder");
    const SlurmOptions options = slurmOptionsFrom(args);
    Dataset data =
        importAndReport(args.required("data"), importOptionsFrom(args), std::cerr).dataset;
    const FoldSettings settings = settingsFrom(args);
    if (const std::string e = validateFoldSettings(settings, int(data.demos.size())); !e.empty())
        throw UsageError(e);
    const FoldSpec spec = foldSpecOf(data, settings);
    fold = submitSlurmFold(spec, options, dir,
                           std::filesystem::read_symlink("/proc/self/exe"));
    std::cout << "submitted " << fold.tasks.size() << " runs as Slurm job " << fold.jobs().back()
              << " (logs in " << (dir / "logs").string() << ")" << std::endl;
    return {spec, std::move(data)};
}

std::string jobList(const SlurmFold& fold) {
    std::string out;
    for (const std::string& j : fold.jobs()) out += ' ' + j;
    return out;
}

// `--slurm` and the --resume of a folder it wrote: submit (or pick up), watch, resubmit, merge.
int slurmDiscoverCommand(const ParsedArgs& args) {
    const std::filesystem::path dir = args.required("out");
    std::optional<GroundTruth> truth;
    if (const auto file = args.value("truth")) truth = loadGroundTruth(*file);
    SlurmFold fold;
    const auto [spec, data] = slurmFold(args, dir, fold);
    const std::string resume = "skillbench-cli discover --resume --out " + shellWord(dir.string());
    if (args.has("no-wait")) {
        std::cout << "not waiting: " << resume << " follows the jobs and merges them; scancel"
                  << jobList(fold) << " cancels them" << std::endl;
        return kExitOk;
    }
    const InterruptWatcher interrupt;
    std::string last;
    DiscoveryCallbacks callbacks;
    callbacks.log = [](const std::string& line) { std::cout << line << std::endl; };
    const std::optional<DiscoveryReport> report = finishSlurmFold(
        data, spec, dir, fold, truth ? &*truth : nullptr, callbacks,
        [&last](const SlurmProgress& p) {
            const std::string line = slurmProgressText(p);
            if (line != last) std::cout << line << std::endl;
            last = line;
        },
        interrupt.token(),
        std::chrono::milliseconds(int(1000.0 * std::min(args.positiveValue("poll", 5.0), 3600.0))));
    if (!report) {
        std::cout << "stopped; the jobs keep running (scancel" << jobList(fold)
                  << " cancels them); " << resume << " picks them up" << std::endl;
        return kExitInterrupted;
    }
    printSummary(*report, DiscoveryFiles{dir});
    return kExitOk;
}

int discoverCommand(const ParsedArgs& args, const std::vector<std::string>& words) {
    if (args.has("run-index")) return runFoldTaskCommand(args);
    if (args.has("slurm") ||
        (args.has("resume") && std::filesystem::exists(slurmFoldFile(args.required("out")))))
        return slurmDiscoverCommand(args);
    const DiscoveryFiles files{args.required("out")};
    const FoldSettings settings = settingsFrom(args);
    const ImportResult imported =
        importAndReport(args.required("data"), importOptionsFrom(args), std::cerr);
    const Dataset& data = imported.dataset;
    if (const std::string e = validateFoldSettings(settings, int(data.demos.size())); !e.empty())
        throw UsageError(e);
    std::optional<GroundTruth> truth;
    if (const auto file = args.value("truth")) truth = loadGroundTruth(*file);

    const InterruptWatcher interrupt;

    RunPrinter printer;
    DiscoveryCallbacks callbacks;
    callbacks.log = [](const std::string& line) { std::cout << line << std::endl; };
    callbacks.foldStarting = [&](size_t done, size_t all) { printer.starting(done, all); };
    callbacks.fold.finished = [&](int, const RunResult& r, const VqCnmp*) { printer.finished(r); };
    const DiscoveryReport report =
        runDiscovery(data, settings, files.dir, args.has("resume"), truth ? &*truth : nullptr,
                     callbacks, interrupt.token());
    if (!report.retrained) {  // only a stop request ends the discovery early
        std::string again = "skillbench-cli discover";
        for (const std::string& w : words) again += ' ' + shellWord(w);
        if (!args.has("resume")) again += " --resume";
        std::cout << "stopped: " << report.runs.size() << " of " << foldRuns(settings).size()
                  << " runs finished, kept in " << files.dir.string() << "\n"
                  << "continue with: " << again << std::endl;
        return kExitInterrupted;
    }
    printSummary(report, files);
    return kExitOk;
}

}  // namespace

int runDiscover(const std::vector<std::string>& args) {
    return runCommand(discoverSpec(), args,
                      [&args](const ParsedArgs& parsed) { return discoverCommand(parsed, args); });
}

}  // namespace sb::cli
