// `skillbench-cli eval low-level`: the paper's low-level planning table from fresh kitchen
// demos, per number of demos per skill and per model mode.
#include <unistd.h>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <stop_token>
#include <thread>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/plan_options.h"
#include "core/eval/low_level_eval.h"

namespace sb::cli {
namespace {

constexpr int kExitInterrupted = 130;

std::atomic<bool> interrupted{false};
extern "C" void onEvalInterrupt(int) { interrupted = true; }

CommandSpec evalLowLevelSpec() {
    CommandSpec spec{"eval low-level",
                     "[--demos-per-skill LIST] [--trials N] [--mode LIST] [--seed S]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "For each number of demos per skill: writes kitchen demos, discovers the skills, labels\n"
        "them with the offline labeler, then runs random pick-up, place, retrieve and cook\n"
        "trials: each step latent-planned from its skill, solved by IK on the UR10 and executed\n"
        "in the kitchen. Prints success % per task type and n, per mode, and the mean residual.";
    spec.options = {
        {"demos-per-skill", "LIST", "e.g. 1,2,4,10 (default)"},
        {"trials", "N", "trials per task type, n and mode (default 20)"},
        {"mode", "LIST", "unsupervised,self-supervised (default both)"},
        {"seed", "S", "seed of the demos, the discovery and the trials (default 1)"},
        {"discovery-seeds", "N", "discovery runs per n (default 2)"},
        {"iterations", "N", "training iterations per run (default 6000)"},
        {"jobs", "J", "discovery runs side by side (default: one per core)"},
        {"time-features", "F",
         "time features of the unsupervised model (default 8; 0 = the discovery's model)"},
        {"tolerance", "M", "latent planning stops this close to the target, m (default 0.01)"},
        {"path-weight", "W", "weight of the planner's path term (default 0.03; 0 = contact only)"},
        candidatesOption(),
        {"work", "DIR", "keep datasets and models here (default: a temporary folder)"},
    };
    return spec;
}

LowLevelEvalSettings settingsFrom(const ParsedArgs& args) {
    LowLevelEvalSettings s;
    if (args.has("demos-per-skill")) s.demosPerSkill = args.positiveList("demos-per-skill");
    s.trials = args.intValue("trials", s.trials, 1, 100000);
    if (args.has("mode")) {
        s.modes.clear();
        for (const std::string& m : args.list("mode")) {
            if (m == "unsupervised") {
                s.modes.push_back(SkillModelMode::Unsupervised);
            } else if (m == "self-supervised") {
                s.modes.push_back(SkillModelMode::SelfSupervised);
            } else {
                throw UsageError("option --mode: '" + m +
                                 "' is neither unsupervised nor self-supervised");
            }
        }
        if (s.modes.empty()) throw UsageError("option --mode is empty");
    }
    s.seed = std::uint64_t(args.intValue("seed", int(s.seed), 0, 2147483647));
    s.discoverySeeds = args.intValue("discovery-seeds", s.discoverySeeds, 1, 1000);
    s.iterations = args.intValue("iterations", s.iterations, 1, 2000000000);
    s.jobs = args.intValue("jobs", 0, 0, 1024);
    s.unsupervisedTimeFeatures = args.intValue("time-features", s.unsupervisedTimeFeatures, 0, 64);
    s.step.candidates = args.intValue("candidates", s.step.candidates, 1, 10000);
    s.step.latent.tolerance = args.positiveValue("tolerance", s.step.latent.tolerance);
    if (args.has("path-weight")) {
        try {
            s.step.latent.pathWeight = std::stod(args.required("path-weight"));
        } catch (const std::exception&) {
            throw UsageError("option --path-weight: '" + args.required("path-weight") +
                             "' is not a number");
        }
        if (!(s.step.latent.pathWeight >= 0)) throw UsageError("option --path-weight must be >= 0");
    }
    return s;
}

int evalLowLevelCommand(const ParsedArgs& args) {
    LowLevelEvalSettings settings = settingsFrom(args);
    const bool keep = args.has("work");
    settings.workDir = keep ? std::filesystem::path(args.required("work"))
                            : std::filesystem::temp_directory_path() /
                                  ("skillbench-eval-" + std::to_string(::getpid()));

    interrupted = false;
    struct sigaction action {};
    struct sigaction previous {};
    action.sa_handler = onEvalInterrupt;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous);
    std::stop_source stop;
    std::jthread watcher([&stop](std::stop_token done) {
        while (!done.stop_requested() && !interrupted)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (interrupted) stop.request_stop();
    });

    LowLevelEvalReport report;
    try {
        report = runLowLevelEval(
            settings, [](const std::string& line) { std::cout << line << std::endl; },
            stop.get_token());
    } catch (...) {
        sigaction(SIGINT, &previous, nullptr);
        if (!keep) std::filesystem::remove_all(settings.workDir);
        throw;
    }
    watcher.request_stop();
    sigaction(SIGINT, &previous, nullptr);
    if (!keep) std::filesystem::remove_all(settings.workDir);
    std::cout << '\n' << formatLowLevelTable(report);
    if (report.stopped) {
        std::cout << "stopped: the table holds the trials that ran" << std::endl;
        return kExitInterrupted;
    }
    return kExitOk;
}

}  // namespace

int runEvalLowLevel(const std::vector<std::string>& args) {
    return runCommand(evalLowLevelSpec(), args, evalLowLevelCommand);
}

}  // namespace sb::cli
