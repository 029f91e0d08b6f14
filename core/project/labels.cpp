// Skill labels: JSON conversion with field-by-field errors, and the export document.
#include "core/project/labels.h"

#include "core/data/diagnostic.h"

namespace sb {
namespace {

using nlohmann::json;

std::string stringField(const json& j, const char* key, bool required,
                        const std::filesystem::path& file, const std::string& field) {
    const auto it = j.find(key);
    if (it == j.end()) {
        if (required) failAt(file, 0, 0, "required field is missing", field + "." + key);
        return {};
    }
    if (!it->is_string()) {
        failAt(file, 0, 0, std::string("should be a string, not ") + it->type_name(),
               field + "." + key);
    }
    return it->get<std::string>();
}

}  // namespace

json labelToJson(const SkillLabel& label) {
    return {
        {"skill", label.skillId},     {"label", label.text},          {"action", label.action},
        {"location", label.location}, {"source", label.source},       {"author", label.author},
        {"time", label.time},         {"discovery", label.discovery}, {"members", label.members}};
}

SkillLabel labelFromJson(const json& j, const std::filesystem::path& file,
                         const std::string& field) {
    if (!j.is_object()) {
        failAt(file, 0, 0, std::string("a label is a JSON object, not ") + j.type_name(), field);
    }
    SkillLabel label;
    const auto skill = j.find("skill");
    if (skill == j.end()) failAt(file, 0, 0, "required field is missing", field + ".skill");
    if (!skill->is_number_integer() || skill->get<long long>() < 0 ||
        skill->get<long long>() > 1000000) {
        failAt(file, 0, 0, "should be a skill id (an integer >= 0), not " + skill->dump(),
               field + ".skill");
    }
    label.skillId = skill->get<int>();
    label.text = stringField(j, "label", true, file, field);
    if (label.text.empty()) failAt(file, 0, 0, "must not be empty", field + ".label");
    label.action = stringField(j, "action", false, file, field);
    label.location = stringField(j, "location", false, file, field);
    label.source = stringField(j, "source", false, file, field);
    if (label.source.empty()) label.source = "human";
    label.author = stringField(j, "author", false, file, field);
    label.time = stringField(j, "time", false, file, field);
    label.discovery = stringField(j, "discovery", false, file, field);
    if (const auto members = j.find("members"); members != j.end()) {
        if (!members->is_array()) {
            failAt(file, 0, 0, std::string("should be an array, not ") + members->type_name(),
                   field + ".members");
        }
        for (size_t i = 0; i < members->size(); ++i) {
            const json& id = (*members)[i];
            if (!id.is_string()) {
                failAt(file, 0, 0, std::string("should be a string, not ") + id.type_name(),
                       field + ".members[" + std::to_string(i) + "]");
            }
            label.members.push_back(id.get<std::string>());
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

json labelsExportJson(const std::vector<SkillLabel>& labels) {
    json human = json::array();
    for (const SkillLabel& label : labels) {
        if (label.source != "human") continue;
        human.push_back({{"skill", label.skillId},
                         {"label", label.text},
                         {"author", label.author},
                         {"time", label.time},
                         {"members", label.members}});
    }
    return {{"human", std::move(human)}, {"proposals", json::array()}};
}

}  // namespace sb
