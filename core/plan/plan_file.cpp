// Plans to and from the JSON of Project::plans.
#include "core/plan/plan_file.h"

#include <optional>

#include "core/util/json_fields.h"

namespace sb {
namespace {

nlohmann::json summaryJson(const StepSummary& s) {
    nlohmann::json out = {{"success", s.success}, {"skill", s.skillId}};
    if (!s.reason.empty()) out["reason"] = s.reason;
    if (s.iterations > 0) {
        out["residual"] = s.residual;
        out["iterations"] = s.iterations;
    }
    if (s.candidate > 0) out["candidate"] = s.candidate;
    return out;
}

StepSummary readSummary(const JsonFields& f) {
    StepSummary s;
    s.success = f.flag("success");
    s.skillId = static_cast<int>(f.integer("skill", -1, 1 << 30));
    if (f.has("reason")) s.reason = f.text("reason");
    if (f.has("iterations")) {
        s.iterations = f.count("iterations");
        s.residual = f.number("residual");
    }
    if (f.has("candidate")) s.candidate = f.count("candidate");
    return s;
}

PlanStep readStep(const KitchenScene& scene, const JsonFields& f) {
    const std::string action = f.text("action");
    const std::string location = f.text("location");
    const std::optional<SkillSpec> skill = parseSkillLabel(scene, action + "(" + location + ")");
    if (!skill) {
        f.fail("location", "no skill " + action + "(" + location + ") in " + scene.name +
                               " (actions: pick, place, pour; pick and place not at the pot, pour "
                               "only into it)");
    }
    const std::string name = f.text("object");
    const int object = scene.findObject(name);
    if (object < 0) f.fail("object", "unknown object '" + name + "' in " + scene.name);
    return {*skill, object};
}

}  // namespace

nlohmann::json planToJson(const KitchenScene& scene, const PlanRecord& plan) {
    nlohmann::json steps = nlohmann::json::array();
    for (const PlanStep& s : plan.steps) {
        steps.push_back(
            {{"action", actionName(s.skill.action)},
             {"object", scene.objects.at(static_cast<std::size_t>(s.object)).name},
             {"location", scene.regions.at(static_cast<std::size_t>(s.skill.region)).name}});
    }
    nlohmann::json out = {{"goal", plan.goal}, {"planner", plan.planner}, {"steps", steps}};
    if (!plan.name.empty()) out["name"] = plan.name;
    if (!plan.source.task.empty()) {
        out["task"] = plan.source.task;
        out["variation"] = plan.source.variation;
    }
    if (plan.ran) {
        nlohmann::json results = nlohmann::json::array();
        for (const StepSummary& s : plan.results) results.push_back(summaryJson(s));
        out["lastRun"] = {{"success", plan.success}, {"failure", plan.failure}, {"steps", results}};
    }
    return out;
}

PlanSource planSourceFromJson(const nlohmann::json& json, const std::filesystem::path& file,
                              const std::string& field) {
    const JsonFields f(json, field, file);
    PlanSource source;
    if (f.has("task")) {
        source.task = f.text("task");
        source.variation = f.count("variation");
    }
    return source;
}

PlanRecord planFromJson(const KitchenScene& scene, const nlohmann::json& json,
                        const std::filesystem::path& file, const std::string& field) {
    const JsonFields f(json, field, file);
    PlanRecord plan;
    plan.source = planSourceFromJson(json, file, field);
    if (f.has("name")) plan.name = f.text("name");
    plan.goal = f.text("goal");
    plan.planner = f.text("planner");
    f.forEach("steps", [&](const JsonFields& s) { plan.steps.push_back(readStep(scene, s)); });
    if (f.has("lastRun")) {
        const JsonFields run = f.child("lastRun");
        plan.ran = true;
        plan.success = run.flag("success");
        plan.failure = run.text("failure");
        run.forEach("steps", [&](const JsonFields& s) { plan.results.push_back(readSummary(s)); });
        if (plan.results.size() > plan.steps.size())
            run.fail("steps", "more results than the plan has steps");
    }
    return plan;
}

}  // namespace sb
