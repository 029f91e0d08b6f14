// `skillbench-cli eval`: the planning evaluations (task suite, low-level), one subcommand each.
#include <iostream>

#include "app/cli/commands.h"

namespace sb::cli {

int runEvalTasks(const std::vector<std::string>& args);
int runEvalLowLevel(const std::vector<std::string>& args);
int runEvalPlanner(const std::vector<std::string>& args);

namespace {

constexpr char kEvalUsage[] =
    "usage: skillbench-cli eval tasks [options]\n"
    "       skillbench-cli eval low-level [options]\n"
    "       skillbench-cli eval planner [options]\n"
    "\n"
    "  tasks      plan and run every task of the task suite; validity and success per task\n"
    "             and per length class\n"
    "  low-level  latent planning success per task type and demos per skill (paper's table)\n"
    "  planner    the symbolic planner alone over the task suite: plan lengths, side effects,\n"
    "             planning time\n"
    "\n"
    "`skillbench-cli eval SUBCOMMAND --help` shows a subcommand's options.\n";

}  // namespace

int runEval(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        (args.empty() ? std::cerr : std::cout) << kEvalUsage;
        return args.empty() ? kExitUsage : kExitOk;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "tasks") return runEvalTasks(rest);
    if (args[0] == "low-level") return runEvalLowLevel(rest);
    if (args[0] == "planner") return runEvalPlanner(rest);
    std::cerr << "skillbench-cli eval: unknown evaluation '" << args[0]
              << "' (expected tasks, low-level or planner)\n";
    return kExitUsage;
}

}  // namespace sb::cli
