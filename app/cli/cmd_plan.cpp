// `skillbench-cli plan`: the high-level plan for a goal in the kitchen, or why there is none.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/plan_options.h"
#include "core/plan/skill_library.h"

namespace sb::cli {
namespace {

CommandSpec planSpec() {
    CommandSpec spec{"plan",
                     "--goal GOAL [--planner symbolic|llm] [--scene FILE] [--project P | "
                     "--model MODEL --labels FILE]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Plans the goal (the goal language of docs/goals.md, e.g. \"in(tomato, pot) and\n"
        "poured(salt, pot)\") from the scene's initial state and prints the numbered steps,\n"
        "ending with `n. Done`, then its side effects, if any: what it changes that the goal did\n"
        "not ask for (a blocker left elsewhere, an object put into the pot; the symbolic planner\n"
        "leaves only those it cannot avoid). Exits with 1 and the reason when there is no plan.\n"
        "With skills (--project, or --model and --labels) it also warns about steps no labeled\n"
        "skill can do.";
    spec.options.push_back({"goal", "GOAL", "the goal, in the goal language"});
    for (const OptionSpec& o : plannerOptions()) spec.options.push_back(o);
    for (const OptionSpec& o : skillOptions()) spec.options.push_back(o);
    return spec;
}

int planCommand(const ParsedArgs& args) {
    const std::string goalText = args.required("goal");
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    const Goal goal = parseGoal(scene, goalText, "--goal");
    const WorldState start = initialState(scene);
    const HighLevelPlan plan = planGoal(args, scene, start, goal);
    if (!plan.found) {
        std::cerr << "no plan (" << plan.planner << "): " << plan.failure << '\n';
        return kExitFailure;
    }
    std::cout << planText(scene, plan.plan);
    if (!plan.sideEffects.empty()) std::cout << "side effects:\n";
    if (!plan.sideEffects.empty() && !plan.sideEffectsUnavoidable)
        std::cout << "  (the fewest among the shortest plans; a longer plan might change less)\n";
    for (const std::string& effect : plan.sideEffects) std::cout << "  - " << effect << '\n';
    if (hasSkillSource(args)) {
        const LabeledSkills skills = labeledSkills(args);
        const SkillLibrary library(scene, *skills.model, skills.labels, skills.codeOfSkill);
        for (std::size_t i = 0; i < plan.plan.size(); ++i) {
            const std::string missing = library.missingSkill(scene, {plan.plan[i]});
            if (!missing.empty()) std::cerr << "warning: step " << i + 1 << ": " << missing << '\n';
        }
    }
    return kExitOk;
}

}  // namespace

int runPlan(const std::vector<std::string>& args) {
    return runCommand(planSpec(), args, planCommand);
}

}  // namespace sb::cli
