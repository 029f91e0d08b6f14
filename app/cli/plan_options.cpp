// The planner and skill options of `plan`, `run` and `eval tasks`, parsed once for all three.
#include "app/cli/plan_options.h"

#include <filesystem>

#include "core/model/checkpoint.h"
#include "core/plan/llm_planner.h"
#include "core/plan/side_effects.h"
#include "core/plan/skill_library.h"
#include "core/plan/symbolic_planner.h"
#include "core/project/project.h"
#include "core/robot/robot_model.h"
#include "core/util/diagnostic.h"

namespace sb::cli {
namespace {

ProviderConfig providerConfig(const ParsedArgs& args) {
    const std::string name = args.valueOr("provider", "openai");
    ProviderConfig config;
    try {
        config.kind = providerFromName(name);
    } catch (const Error&) {
        throw UsageError("--provider " + name + ": expected openai or gemini");
    }
    config.baseUrl = args.valueOr("base-url", "");
    config.model = args.valueOr("vlm-model", "");
    config.timeoutSeconds = args.positiveValue("timeout", 120.0);
    config.apiKey = resolveApiKey(config.kind, "");
    return config;
}

}  // namespace

std::vector<OptionSpec> plannerOptions() {
    return {{"scene", "FILE", "scene file (default: the built-in kitchen)"},
            {"planner", "P", "symbolic (default) or llm"},
            {"instruction", "TEXT", "llm: the goal in words (default: the goal's text)"},
            {"provider", "P", "llm: openai (default) or gemini"},
            {"base-url", "URL", "llm: the model server (default: the provider's)"},
            {"vlm-model", "NAME", "llm: the model's name"},
            {"timeout", "S", "llm: seconds per request (default 120)"}};
}

std::vector<OptionSpec> skillOptions() {
    return {{"project", "P", "a project with a discovery and skill labels"},
            {"model", "MODEL", "instead of --project: a model whose codes the labels name"},
            {"labels", "FILE", "with --model: a labels array or a labels export"},
            {"accept-proposals", "", "take the labels file's machine proposals as labels too"}};
}

OptionSpec candidatesOption() {
    return {"candidates", "N",
            "latent plans a step may try, each checked by IK and collisions before it runs "
            "(default 20; 1: the skill's code only)"};
}

ExecutorOptions executorOptions(const ParsedArgs& args) {
    ExecutorOptions options;
    options.candidates = args.intValue("candidates", options.candidates, 1, 10000);
    return options;
}

HighLevelPlan planGoal(const ParsedArgs& args, const KitchenScene& scene, const WorldState& start,
                       const Goal& goal) {
    const std::string planner = args.valueOr("planner", "symbolic");
    HighLevelPlan out;
    if (planner == "symbolic") {
        const PlanResult r = planSymbolic(scene, start, goal);
        out.found = r.found;
        out.plan = r.plan;
        out.failure = r.failure;
        out.planner = "symbolic";
        out.sideEffects = r.sideEffects;
        out.sideEffectsUnavoidable = r.sideEffectsUnavoidable;
        return out;
    }
    if (planner != "llm") throw UsageError("--planner " + planner + ": expected symbolic or llm");
    LlmPlanOptions options;
    options.provider = providerConfig(args);
    const LlmPlanResult r = planWithLlm(
        scene, start, args.valueOr("instruction", goalText(scene, goal)), goal, options);
    out.found = r.valid;
    out.plan = r.plan;
    out.failure = r.reason;
    out.planner = "llm (" + r.provider + (r.model.empty() ? "" : ":" + r.model) + ")";
    if (out.found) out.sideEffects = planSideEffects(scene, start, out.plan, goal);
    return out;
}

bool hasSkillSource(const ParsedArgs& args) { return args.has("project") || args.has("model"); }

LabeledSkills labeledSkills(const ParsedArgs& args) {
    if (args.has("project") == args.has("model"))
        throw UsageError("give either --project or --model with --labels");
    LabeledSkills out;
    if (args.has("project")) {
        const std::filesystem::path file = args.required("project");
        const Project project = loadProject(file);
        if (project.discoveryDir.empty()) {
            failAt(file, 0, 0, "the project has no skill discovery yet; run discover first",
                   "discoveryDir");
        }
        DiscoverySkillModel d = loadDiscoverySkillModel(project.discoveryDir);
        out.model = std::make_shared<const VqCnmp>(std::move(d.model));
        out.codeOfSkill = d.codeOfSkill;
        out.labels = labelsFromJson(project.labels, file);
        out.source = "project " + file.string() + " (" + d.file.string() + ")";
        return out;
    }
    const std::string model = args.required("model");
    const std::string labels = args.required("labels");
    out.model = std::make_shared<const VqCnmp>(loadModel(model));
    out.labels = readLabelsFile(labels, args.has("accept-proposals"));
    out.source = "model " + model + ", labels " + labels;
    return out;
}

std::shared_ptr<const KinematicChain> kitchenArm() {
    const RobotModel robot = loadUrdf(defaultRobotPath());
    return std::make_shared<const KinematicChain>(robot, robot.root, defaultTipLink(robot));
}

}  // namespace sb::cli
