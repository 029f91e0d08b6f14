// Skill labels: JSON conversion with field-by-field errors, and the export document.
#include "core/project/labels.h"

#include "core/util/diagnostic.h"
#include "core/util/json_fields.h"

namespace sb {

using nlohmann::json;

json labelToJson(const SkillLabel& label) {
    json out = {
        {"skill", label.skillId},     {"label", label.text},          {"action", label.action},
        {"location", label.location}, {"source", label.source},       {"author", label.author},
        {"time", label.time},         {"discovery", label.discovery}, {"members", label.members}};
    if (label.confidence) out["confidence"] = *label.confidence;
    return out;
}

SkillLabel labelFromJson(const json& j, const std::filesystem::path& file,
                         const std::string& field) {
    const JsonFields f(j, field, file);
    auto optionalText = [&](const char* key) { return f.has(key) ? f.text(key) : std::string(); };
    SkillLabel label;
    label.skillId = int(f.integer("skill", 0, 1000000));
    label.text = f.text("label");
    if (label.text.empty()) f.fail("label", "must not be empty");
    label.action = optionalText("action");
    label.location = optionalText("location");
    label.source = optionalText("source");
    if (label.source.empty()) label.source = "human";
    label.author = optionalText("author");
    label.time = optionalText("time");
    label.discovery = optionalText("discovery");
    if (f.has("confidence")) {
        label.confidence = f.number("confidence");
        if (*label.confidence < 0 || *label.confidence > 1)
            f.fail("confidence", "must lie in [0, 1]");
    }
    if (f.has("members")) {
        const json& members = f.array("members");
        for (size_t i = 0; i < members.size(); ++i) {
            if (!members[i].is_string())
                f.fail("members[" + std::to_string(i) + "]",
                       std::string("should be a string, not ") + members[i].type_name());
            label.members.push_back(members[i].get<std::string>());
        }
    }
    return label;
}

json labelsToJson(const std::vector<SkillLabel>& labels) {
    json out = json::array();
    for (const SkillLabel& label : labels) out.push_back(labelToJson(label));
    return out;
}

std::vector<SkillLabel> labelsFromJson(const json& array, const std::filesystem::path& file) {
    if (!array.is_array()) {
        failAt(file, 0, 0, std::string("should be an array, not ") + array.type_name(), "labels");
    }
    std::vector<SkillLabel> out;
    for (size_t i = 0; i < array.size(); ++i)
        out.push_back(labelFromJson(array[i], file, "labels[" + std::to_string(i) + "]"));
    return out;
}

json proposalToJson(const LabelProposal& p) {
    return {{"skill", p.skillId},         {"label", p.text},
            {"action", p.action},         {"location", p.location},
            {"confidence", p.confidence}, {"provider", p.provider},
            {"model", p.model},           {"time", p.time},
            {"analysis", p.analysis},     {"reason", p.reason}};
}

LabelProposal proposalFromJson(const json& j, const std::filesystem::path& file,
                               const std::string& field) {
    const JsonFields f(j, field, file);
    auto optionalText = [&](const char* key) { return f.has(key) ? f.text(key) : std::string(); };
    LabelProposal p;
    p.skillId = int(f.integer("skill", 0, 1000000));
    p.text = optionalText("label");
    p.action = optionalText("action");
    p.location = optionalText("location");
    p.confidence = f.number("confidence");
    if (p.confidence < 0 || p.confidence > 1) f.fail("confidence", "must lie in [0, 1]");
    p.provider = f.text("provider");
    if (p.provider.empty()) f.fail("provider", "must not be empty");
    p.model = optionalText("model");
    p.time = optionalText("time");
    p.analysis = optionalText("analysis");
    p.reason = optionalText("reason");
    return p;
}

json proposalsToJson(const std::vector<LabelProposal>& proposals) {
    json out = json::array();
    for (const LabelProposal& p : proposals) out.push_back(proposalToJson(p));
    return out;
}

std::vector<LabelProposal> proposalsFromJson(const json& array, const std::filesystem::path& file) {
    if (!array.is_array()) {
        failAt(file, 0, 0, std::string("should be an array, not ") + array.type_name(),
               "proposals");
    }
    std::vector<LabelProposal> out;
    for (size_t i = 0; i < array.size(); ++i)
        out.push_back(proposalFromJson(array[i], file, "proposals[" + std::to_string(i) + "]"));
    return out;
}

json labelsExportJson(const std::vector<SkillLabel>& labels,
                      const std::vector<LabelProposal>& proposals) {
    json human = json::array();
    for (const SkillLabel& label : labels) {
        if (label.source != "human") continue;
        human.push_back({{"skill", label.skillId},
                         {"label", label.text},
                         {"author", label.author},
                         {"time", label.time},
                         {"members", label.members}});
    }
    return {{"human", std::move(human)}, {"proposals", proposalsToJson(proposals)}};
}

}  // namespace sb
