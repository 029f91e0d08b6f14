// Plans as the project keeps them (Project::plans): the goal, the steps by name, and a summary
// of the last run, in JSON and back.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/plan/plan_step.h"
#include "core/sim/scene.h"

namespace sb {

// What one step did the last time the plan ran.
struct StepSummary {
    bool success = false;
    std::string reason;     // why not, when !success
    double residual = 0.0;  // m, of the latent plan; meaningful with iterations > 0
    int iterations = 0;     // of the latent plan; 0 when none ran
    int skillId = -1;       // the labeled skill used; -1 when none
    int candidate = 0;      // which of the step's candidate latent plans ran (0: the skill's code)
};

// Which kitchen the steps refer to: a variation of a suite task, or the project's own kitchen
// when `task` is empty. Steps name objects, so they only make sense in that kitchen.
struct PlanSource {
    std::string task;  // task id, e.g. "17_stew_tomato_lemon"
    int variation = 0;
};

struct PlanRecord {
    PlanSource source;
    std::string name;     // what the user named it; empty: named after its task or goal
    std::string goal;     // the goal in the goal language (docs/goals.md)
    std::string planner;  // "symbolic", "llm" or "edited"
    Plan steps;
    bool ran = false;                  // results describe the last run of exactly these steps
    std::vector<StepSummary> results;  // the steps tried, up to the first failure
    bool success = false;
    std::string failure;  // the run's failure, when ran and !success
};

// {"name" (optional), "task", "variation", "goal", "planner", "steps": [{"action", "object",
// "location"}],
//  "lastRun": {"success", "failure", "steps": [{"success", "reason", "residual", ...}]}}.
nlohmann::json planToJson(const KitchenScene& scene, const PlanRecord& plan);

// Only the source, so the caller can build the kitchen planFromJson needs. Throws InputError
// naming `file` and the field ("plans[0].variation").
PlanSource planSourceFromJson(const nlohmann::json& json, const std::filesystem::path& file,
                              const std::string& field);
// Reads a plan whose steps name objects and locations of `scene`. Throws InputError naming
// `file` and the field ("plans[0].steps[1].object") for missing or mistyped fields and names the
// scene does not have.
PlanRecord planFromJson(const KitchenScene& scene, const nlohmann::json& json,
                        const std::filesystem::path& file, const std::string& field);

}  // namespace sb
