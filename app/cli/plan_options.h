// The options `plan`, `run` and `eval tasks` share: the scene, the planner (symbolic or LLM with
// its provider), and where the labeled skills come from (a project, or a model and labels file).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "core/model/vq_cnmp.h"
#include "core/plan/executor.h"
#include "core/plan/goal.h"
#include "core/plan/plan_step.h"
#include "core/project/labels.h"
#include "core/robot/kinematics.h"
#include "core/sim/scene.h"

namespace sb::cli {

// --scene, --planner, --instruction, --provider, --base-url, --vlm-model, --timeout.
std::vector<OptionSpec> plannerOptions();
// --project, --model, --labels, --accept-proposals.
std::vector<OptionSpec> skillOptions();
// --candidates N of `run` and the evals: latent plans a step may try (ExecutorOptions).
OptionSpec candidatesOption();
ExecutorOptions executorOptions(const ParsedArgs& args);

// The high-level plan for a goal, or why there is none.
struct HighLevelPlan {
    bool found = false;
    Plan plan;
    std::string failure;
    std::string planner;                   // "symbolic", or "llm (openai:gpt-...)"
    std::vector<std::string> sideEffects;  // what the plan changes beyond the goal
    bool sideEffectsUnavoidable = false;   // the symbolic planner showed no plan changes less
};

// Plans with the planner --planner names (symbolic by default). The LLM gets --instruction
// (default: the goal's text). Throws UsageError for a bad --planner or --provider.
HighLevelPlan planGoal(const ParsedArgs& args, const KitchenScene& scene, const WorldState& start,
                       const Goal& goal);

// The model the labels refer to, its id -> code map and the labels themselves.
struct LabeledSkills {
    std::shared_ptr<const VqCnmp> model;
    std::vector<int> codeOfSkill;  // empty: code = id
    std::vector<SkillLabel> labels;
    std::string source;  // "project P (discovery D)" or "model M, labels L"
};
// From --project (its discovery folder and labels) or --model with --labels. Throws UsageError
// when neither or both are given, InputError naming the file otherwise.
LabeledSkills labeledSkills(const ParsedArgs& args);
bool hasSkillSource(const ParsedArgs& args);

// The bundled UR10's chain from its root to its tool point.
std::shared_ptr<const KinematicChain> kitchenArm();

}  // namespace sb::cli
