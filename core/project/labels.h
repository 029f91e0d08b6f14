// Skill labels as the project stores them, and the labels export that keeps human labels apart
// from machine proposals.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb {

// One label given to one discovered skill. A schema label ("pick(left cupboard)") also has its
// action and location; free text has only `text`.
struct SkillLabel {
    int skillId = 0;
    std::string action;
    std::string location;
    std::string text;
    std::string source = "human";
    std::string author;
    std::string time;                  // ISO 8601, UTC
    std::string discovery;             // name of the discovery folder whose skill this labels
    std::vector<std::string> members;  // the skill's demo ids when it was labeled

    bool operator==(const SkillLabel&) const = default;
};

nlohmann::json labelToJson(const SkillLabel& label);
// Throws InputError naming the file and the field ("labels[2].skill") when a field is missing
// or of the wrong type.
SkillLabel labelFromJson(const nlohmann::json& json, const std::filesystem::path& file,
                         const std::string& field);

nlohmann::json labelsToJson(const std::vector<SkillLabel>& labels);
std::vector<SkillLabel> labelsFromJson(const nlohmann::json& array,
                                       const std::filesystem::path& file);

// {"human": [{skill, label, author, time, members}], "proposals": []}: human labels only here;
// machine proposals (each with its model's name) join the second array later.
nlohmann::json labelsExportJson(const std::vector<SkillLabel>& labels);

}  // namespace sb
