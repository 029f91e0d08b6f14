// `skillbench-cli run`: plans a goal, executes the plan with the labeled skills in the kitchen and
// reports each step and the goal; optionally writes the whole trace as JSON.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/plan_options.h"
#include "core/plan/executor.h"
#include "core/plan/skill_library.h"
#include "core/plan/symbolic_planner.h"
#include "core/util/atomic_file.h"

namespace sb::cli {
namespace {

CommandSpec runSpec() {
    CommandSpec spec{"run",
                     "--goal GOAL (--project P | --model MODEL --labels FILE) "
                     "[--planner symbolic|llm] [--scene FILE] [--out trace.json]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Plans the goal as `plan` does, then runs every step with the skill labeled with its\n"
        "action and location: a latent plan onto the step's target, IK on the bundled UR10,\n"
        "execution in the kitchen, a check of the step's effect; then the goal. Prints one line\n"
        "per step (✓ or ✗ with the reason, the latent plan's residual) and the result; exits\n"
        "with 1 when a step or the goal fails. --out writes the trace (every step's target,\n"
        "trajectory, joint path and events) as JSON.";
    spec.options.push_back({"goal", "GOAL", "the goal, in the goal language"});
    for (const OptionSpec& o : plannerOptions()) spec.options.push_back(o);
    spec.options.push_back(candidatesOption());
    for (const OptionSpec& o : skillOptions()) spec.options.push_back(o);
    spec.options.push_back({"out", "FILE", "where the trace JSON is written"});
    return spec;
}

int runCommandBody(const ParsedArgs& args) {
    const std::string goalText = args.required("goal");
    const LabeledSkills skills = labeledSkills(args);
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    const Goal goal = parseGoal(scene, goalText, "--goal");
    const WorldState start = initialState(scene);
    const HighLevelPlan plan = planGoal(args, scene, start, goal);
    if (!plan.found) {
        std::cerr << "no plan (" << plan.planner << "): " << plan.failure << '\n';
        return kExitFailure;
    }
    std::cout << "plan (" << plan.planner << "):\n" << planText(scene, plan.plan);
    const SkillLibrary library(scene, *skills.model, skills.labels, skills.codeOfSkill);
    for (const std::string& note : library.ignored()) std::cerr << "note: " << note << '\n';
    const auto arm = kitchenArm();
    PlanExecutor executor(scene, *skills.model, library, *arm, executorOptions(args));
    const PlanRun run = executor.run(
        start, plan.plan,
        [&](const std::vector<WorldState>& worlds) { return runFailure(scene, worlds, goal); },
        [](const StepResult& step, int, int) { std::cout << stepLine(step) << std::endl; });
    if (run.goalChecked) {
        std::cout << (run.goalFailure.empty() ? "goal reached\n"
                                              : "goal not reached: " + run.goalFailure + "\n");
    }
    std::cout << (run.success ? "result: success\n" : "result: FAILED: " + run.failure + "\n");
    if (args.has("out")) {
        nlohmann::json trace = planRunToJson(scene, run);
        trace["goal"] = goalText;
        trace["planner"] = plan.planner;
        trace["plan"] = planText(scene, plan.plan);
        const std::string out = args.required("out");
        writeFileAtomically(out, trace.dump(2) + "\n");
        std::cout << "wrote " << out << '\n';
    }
    return run.success ? kExitOk : kExitFailure;
}

}  // namespace

int runRun(const std::vector<std::string>& args) {
    return runCommand(runSpec(), args, runCommandBody);
}

}  // namespace sb::cli
