// High-level planning with a language model: the scene image, the object list, the allowed
// actions and locations and a goal in words go out; a numbered plan comes back, is parsed into
// plan steps and checked against the symbolic model before anything moves.
#pragma once

#include <filesystem>
#include <map>
#include <stop_token>
#include <string>
#include <vector>

#include "core/plan/goal.h"
#include "core/plan/plan_step.h"
#include "core/render/scene_description.h"
#include "core/vlm/prompts.h"
#include "core/vlm/vlm_client.h"

namespace sb {

// The steps read from an answer. A plan with an error holds the steps before the bad line.
struct ParsedPlan {
    Plan plan;
    std::vector<int> lines;  // the answer line (1-based) of each step
    bool done = false;       // the plan ended with a "Done" line
    int errorLine = 0;       // 0 when every line was understood
    std::string error;       // "line 4: unknown object "banana"; the scene has tomato, ..."

    bool ok() const { return error.empty(); }
};

// Reads the <plan> section of an answer (the whole answer when it has none), one step per
// line: "1. pick(tomato, right cupboard)". Tolerant of case, spacing, underscores, markdown
// bullets and emphasis, numbering "1." / "1)" / "Step 1:", articles ("the salt"), "pick up" for
// pick, and of a missing final "Done". Strict about names: an unknown action, object or
// location, a pick from the pot or a pour elsewhere, or a numbered line that is not a step is
// an error naming the answer's line and listing what exists. Lines after "Done" are ignored.
ParsedPlan parsePlanAnswer(const KitchenScene& scene, const std::string& answer);

// The plan run through the symbolic model from `start`.
struct PlanCheck {
    bool valid = false;
    int failedStep = -1;  // index of the first step that cannot run; -1 when all can
    std::string reason;   // why the plan is not valid; empty when it is
    WorldState end;       // after the steps that could run
};

// Each step's preconditionFailure in the state applyStep gives, then the goal at the end.
PlanCheck checkPlan(const KitchenScene& scene, const WorldState& start, const Plan& plan,
                    const Goal& goal);

struct LlmPlanOptions {
    ProviderConfig provider;
    // The scene image sent with the prompt.
    int imageWidth = 640;
    int imageHeight = 480;
    int supersample = 2;
    CameraPreset view = CameraPreset::Front;  // the robot's side: every cupboard's inside shows
    // Where plan.txt is read from; empty: resources/prompts.
    std::filesystem::path promptDir;
};

struct LlmPlanResult {
    Plan plan;              // the parsed steps (those before a parse error)
    std::string planText;   // planText of plan
    std::string rawAnswer;  // the model's whole answer
    std::string reasoning;  // its <analysis>, empty when it gave none
    std::string provider;
    std::string model;
    ParsedPlan parsed;
    PlanCheck check;       // run only when the answer parsed
    bool valid = false;    // parsed and checked
    int invalidStep = -1;  // index of the first bad step; -1 when valid or the goal failed
    std::string reason;    // the parse error or the check's reason; empty when valid
};

// plan.txt with its fields {objects}, {hand}, {locations}, {actions}, {goal}. Throws InputError
// naming the file and line of a bad field or a missing "### user" marker.
PromptTemplate loadPlanPrompt(const std::filesystem::path& dir = {});

// The prompt's field values for this scene and state: the objects present with their kinds and
// where they are (blocked ones say by what), the gripper, the locations, the allowed
// action/location pairs, the goal.
std::map<std::string, std::string> planPromptValues(const KitchenScene& scene,
                                                    const WorldState& state,
                                                    const std::string& naturalGoal);

// The kitchen in `state` with the robot at home, as PNG bytes. Throws RenderError.
std::string renderPlanningImage(const KitchenScene& scene, const WorldState& state,
                                const LlmPlanOptions& options);

// Renders the scene, asks the model once, parses and checks. A bad answer is a result with
// valid false, not an exception. Throws VlmError (talking to the model, Cancelled on stop),
// RenderError and InputError (the prompt file).
LlmPlanResult planWithLlm(const KitchenScene& scene, const WorldState& state,
                          const std::string& naturalGoal, const Goal& goal,
                          const LlmPlanOptions& options, std::stop_token stop = {});

}  // namespace sb
