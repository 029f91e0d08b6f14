// `skillbench-cli eval tasks`: every task of the suite planned and run end to end in each of its
// initial kitchens; plan validity and execution success per task and per length class.
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/plan_options.h"
#include "core/eval/task_eval.h"

namespace sb::cli {
namespace {

CommandSpec evalTasksSpec() {
    CommandSpec spec{"eval tasks",
                     "(--project P | --model MODEL --labels FILE) [--planner symbolic|llm] "
                     "[--trials N] [--tasks DIR] [--task ID ...]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "For every task of the suite (resources/tasks) and each of its first N initial kitchens:\n"
        "plans the goal, checks the plan against the symbolic model (valid: it reaches the\n"
        "goal), then runs it as `run` does. Prints one row per task, one per length class (of\n"
        "each trial's shortest plan: short <= 2 actions, medium 3-7, long > 7) and the total,\n"
        "then each failed trial with its reason.";
    for (const OptionSpec& o : skillOptions()) spec.options.push_back(o);
    for (const OptionSpec& o : plannerOptions()) spec.options.push_back(o);
    spec.options.push_back(candidatesOption());
    spec.options.push_back({"trials", "N", "initial kitchens per task (default 10)"});
    spec.options.push_back({"tasks", "DIR", "the task folder (default: the built-in suite)"});
    spec.options.push_back({"task", "ID", "only this task (file stem; repeatable)", true});
    return spec;
}

struct Tally {
    int trials = 0;
    int valid = 0;
    int executed = 0;
};

std::string percent(int part, int whole) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%3d/%-3d %5.1f%%", part, whole,
                  whole > 0 ? 100.0 * part / whole : 0.0);
    return buf;
}

void printRow(const std::string& name, const std::string& cls, const Tally& t) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-32s %-17s %s   %s", name.c_str(), cls.c_str(),
                  percent(t.valid, t.trials).c_str(), percent(t.executed, t.trials).c_str());
    std::cout << buf << std::endl;
}

int evalTasksCommand(const ParsedArgs& args) {
    const int trials = args.intValue("trials", 10, 1, 1000);
    const LabeledSkills skills = labeledSkills(args);
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    const std::vector<Task> suite = loadTaskSuite(
        args.has("tasks") ? std::filesystem::path(args.required("tasks")) : defaultTaskDir(),
        scene);
    const std::vector<std::string> only = args.values("task");
    const auto arm = kitchenArm();
    GoalPlanner planner;  // empty: symbolic, whose plan runTaskTrials makes anyway
    if (args.valueOr("planner", "symbolic") != "symbolic")
        planner = [&](const KitchenScene& kitchen, const WorldState& start, const Goal& goal) {
            const HighLevelPlan p = planGoal(args, kitchen, start, goal);
            PlanResult r;
            r.found = p.found;
            r.plan = p.plan;
            r.failure = p.failure;
            r.sideEffects = p.sideEffects;
            return r;
        };
    const TaskSkills taskSkills{*skills.model, skills.labels, skills.codeOfSkill};
    std::array<Tally, 3> byClass{};
    Tally all;
    std::vector<std::string> failures;
    std::cout << "skills: " << skills.source << '\n';
    std::cout << "task                             class             plans valid        executed\n";
    for (const Task& task : suite) {
        if (!only.empty() && std::find(only.begin(), only.end(), task.id) == only.end()) continue;
        Tally t;
        std::string classes;  // of its trials: "short", or "short+medium" when they differ
        for (const TaskTrial& trial :
             runTaskTrials(scene, task, trials, planner, taskSkills, *arm, executorOptions(args))) {
            const std::string name = lengthClassName(trial.length);
            if (classes.find(name) == std::string::npos)
                classes += (classes.empty() ? "" : "+") + name;
            for (Tally* tally : {&t, &byClass[std::size_t(trial.length)], &all}) {
                ++tally->trials;
                tally->valid += trial.valid;
                tally->executed += trial.executed;
            }
            if (!trial.executed)
                failures.push_back(task.id + " #" + std::to_string(trial.variation + 1) + ": " +
                                   trial.failure);
        }
        printRow(task.id, classes, t);
    }
    std::cout << '\n';
    for (LengthClass c : {LengthClass::Short, LengthClass::Medium, LengthClass::Long})
        printRow(lengthClassName(c), "", byClass[static_cast<std::size_t>(c)]);
    printRow("all", "", all);
    if (!failures.empty()) std::cout << "\nfailed trials:\n";
    for (const std::string& f : failures) std::cout << "  " << f << '\n';
    return kExitOk;
}

}  // namespace

int runEvalTasks(const std::vector<std::string>& args) {
    return runCommand(evalTasksSpec(), args, evalTasksCommand);
}

}  // namespace sb::cli
