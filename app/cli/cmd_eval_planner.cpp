// `skillbench-cli eval planner`: the symbolic planner alone over the task suite; plan lengths,
// side effects and planning time, with no skills and no execution.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/eval/planner_eval.h"

namespace sb::cli {
namespace {

CommandSpec evalPlannerSpec() {
    CommandSpec spec{"eval planner",
                     "[--shortest] [--tasks DIR] [--task ID ...] [--scene FILE] [--each]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Plans every initial kitchen of every task of the suite (resources/tasks) with the\n"
        "symbolic planner and checks each plan against the symbolic model. Prints the plans\n"
        "found and valid, plan lengths (total, median, max), side effects (changes the goal did\n"
        "not ask for; irreversible ones put an object into the pot or pour it), planning time\n"
        "per initial kitchen, then every plan with side effects. --shortest plans for the fewest\n"
        "steps only, as the planner did before it avoided side effects.";
    spec.options.push_back({"shortest", "", "fewest steps, side effects ignored"});
    spec.options.push_back({"tasks", "DIR", "the task folder (default: the built-in suite)"});
    spec.options.push_back({"task", "ID", "only this task (file stem; repeatable)", true});
    spec.options.push_back({"scene", "FILE", "the kitchen scene (default: the built-in one)"});
    spec.options.push_back({"each", "", "also print one line per initial kitchen"});
    return spec;
}

void printFigures(const PlannerFigures& f) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "plans found %d/%d, valid %d/%d\n", f.found, f.trials, f.valid,
                  f.trials);
    std::cout << buf;
    std::snprintf(buf, sizeof buf, "plan length: total %d, median %.1f, max %d\n", f.lengthTotal,
                  f.lengthMedian, f.lengthMax);
    std::cout << buf;
    std::snprintf(buf, sizeof buf,
                  "side effects: %d in %d plans; irreversible (into the pot, poured): %d in %d "
                  "plans\n",
                  f.sideEffects, f.plansWithSideEffects, f.irreversible, f.plansWithIrreversible);
    std::cout << buf;
    std::snprintf(buf, sizeof buf,
                  "settled for the shortest plans (fewer side effects not ruled out): %d\n",
                  f.settled);
    std::cout << buf;
    std::snprintf(buf, sizeof buf,
                  "planning time per kitchen: mean %.1f ms, median %.1f ms, max %.1f ms (%s); "
                  "states expanded: max %d\n",
                  1000.0 * f.secondsMean, 1000.0 * f.secondsMedian, 1000.0 * f.secondsMax,
                  f.slowest.c_str(), f.expandedMax);
    std::cout << buf;
}

std::string trialText(const PlannerTrial& t) {
    std::string line = t.task + " #" + std::to_string(t.variation + 1) + ": ";
    if (!t.found) return line + "no plan: " + t.failure;
    line += std::to_string(t.length) + " steps" + (t.valid ? "" : " (INVALID)") +
            (t.settled ? " (settled)" : "");
    for (std::size_t i = 0; i < t.sideEffectTexts.size(); ++i)
        line += (i == 0 ? "; " : ", ") + t.sideEffectTexts[i];
    return line;
}

int evalPlannerCommand(const ParsedArgs& args) {
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    const std::vector<Task> suite = loadTaskSuite(
        args.has("tasks") ? std::filesystem::path(args.required("tasks")) : defaultTaskDir(),
        scene);
    PlannerOptions options;
    options.avoidSideEffects = !args.has("shortest");
    const std::vector<PlannerTrial> trials =
        planTaskSuite(scene, suite, options, args.values("task"));
    std::cout << "planner: symbolic, "
              << (options.avoidSideEffects ? "fewest side effects, then fewest steps\n"
                                           : "fewest steps\n");
    printFigures(plannerFigures(trials));
    const bool each = args.has("each");
    if (!each) std::cout << "\nplans with side effects:\n";
    for (const PlannerTrial& t : trials) {
        if (each || t.sideEffects > 0 || !t.found || !t.valid)
            std::cout << "  " << trialText(t) << '\n';
    }
    return kExitOk;
}

}  // namespace

int runEvalPlanner(const std::vector<std::string>& args) {
    return runCommand(evalPlannerSpec(), args, evalPlannerCommand);
}

}  // namespace sb::cli
