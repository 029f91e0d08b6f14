// Skill labels as the project stores them, and the labels export that keeps human labels apart
// from machine proposals.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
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
    // How sure the labeler that proposed it was, in [0, 1], when a machine did ("confidence",
    // kept when the proposal is accepted); none for a label a person typed.
    std::optional<double> confidence;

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

// A machine's suggestion for a skill (offline labeler or VLM), kept apart from the labels a
// human gave until someone accepts it.
struct LabelProposal {
    int skillId = 0;
    std::string action;       // empty when the answer maps to no schema entry
    std::string location;     // empty with the action
    std::string text;         // the schema entry, else the raw answer; empty: nothing to say
    double confidence = 0.0;  // in [0, 1]
    std::string provider;     // "offline", "openai" or "gemini"
    std::string model;        // the VLM's name; empty for offline
    std::string time;         // ISO 8601, UTC
    std::string analysis;     // the VLM's <analysis>, if any
    std::string reason;       // the offline labeler's reason, or the VLM's whole answer

    bool operator==(const LabelProposal&) const = default;
};

nlohmann::json proposalToJson(const LabelProposal& proposal);
// Throws InputError naming the file and the field ("proposals[1].confidence").
LabelProposal proposalFromJson(const nlohmann::json& json, const std::filesystem::path& file,
                               const std::string& field);
nlohmann::json proposalsToJson(const std::vector<LabelProposal>& proposals);
std::vector<LabelProposal> proposalsFromJson(const nlohmann::json& array,
                                             const std::filesystem::path& file);

// {"human": [{skill, label, author, time, members}], "proposals": [{skill, label, provider,
// model, confidence, time, ...}]}: what people decided and what machines suggested, apart.
nlohmann::json labelsExportJson(const std::vector<SkillLabel>& labels,
                                const std::vector<LabelProposal>& proposals = {});

}  // namespace sb
