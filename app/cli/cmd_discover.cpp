// `skillbench-cli discover`: a resumable fold over skill-space sizes and seeds, the skill count,
// the selected model, the discovered skills and the self-supervised model.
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
#include "core/util/number_text.h"

namespace sb::cli {
namespace {

constexpr int kExitInterrupted = 130;  // the shell's code for a SIGINT stop

// Set by the SIGINT handler; a signal handler may do no more than that.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) { interrupted = true; }

// Installs the handler for the lifetime of the object. SA_RESETHAND: a second Ctrl+C kills.
class InterruptGuard {
public:
    InterruptGuard() {
        interrupted = false;
        struct sigaction action {};
        action.sa_handler = onInterrupt;
        action.sa_flags = SA_RESETHAND;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &previous_);
    }
    ~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
    struct sigaction previous_ {};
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

std::string shellWord(const std::string& word) {
    if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTU"
                                                "VWXYZ0123456789-_=.,/:+@") == std::string::npos)
        return word;
    std::string q = "'";
    for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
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

int discoverCommand(const ParsedArgs& args, const std::vector<std::string>& words) {
    const DiscoveryFiles files{args.required("out")};
    const FoldSettings settings = settingsFrom(args);
    const ImportResult imported =
        importAndReport(args.required("data"), importOptionsFrom(args), std::cerr);
    const Dataset& data = imported.dataset;
    if (const std::string e = validateFoldSettings(settings, int(data.demos.size())); !e.empty())
        throw UsageError(e);
    std::optional<GroundTruth> truth;
    if (const auto file = args.value("truth")) truth = loadGroundTruth(*file);

    const InterruptGuard guard;
    std::stop_source stop;
    // Turns the handler's flag into a stop request; polling keeps the handler trivial.
    const std::jthread watcher([&stop](std::stop_token done) {
        while (!done.stop_requested() && !interrupted)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (interrupted) stop.request_stop();
    });

    RunPrinter printer;
    DiscoveryCallbacks callbacks;
    callbacks.log = [](const std::string& line) { std::cout << line << std::endl; };
    callbacks.foldStarting = [&](size_t done, size_t all) { printer.starting(done, all); };
    callbacks.fold.finished = [&](int, const RunResult& r, const VqCnmp*) { printer.finished(r); };
    const DiscoveryReport report =
        runDiscovery(data, settings, files.dir, args.has("resume"), truth ? &*truth : nullptr,
                     callbacks, stop.get_token());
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
