// The skill library: labels to skills of the scene, skill ids to codes, and labels files.
#include "core/plan/skill_library.h"

#include <fstream>
#include <sstream>

#include "core/discovery/discovery.h"
#include "core/model/checkpoint.h"
#include "core/util/diagnostic.h"
#include "core/util/text_file.h"

namespace sb {

SkillLibrary::SkillLibrary(const KitchenScene& scene, const VqCnmp& model,
                           const std::vector<SkillLabel>& labels,
                           const std::vector<int>& codeOfSkill) {
    for (const SkillLabel& label : labels) {
        const std::string name = label.action.empty() || label.location.empty()
                                     ? label.text
                                     : label.action + "(" + label.location + ")";
        const std::string who = "label of skill " + std::to_string(label.skillId) + " '" + name;
        const std::optional<SkillSpec> spec = parseSkillLabel(scene, name);
        if (!spec) {
            ignored_.push_back(who + "': not a skill of " + scene.name);
            continue;
        }
        int code = label.skillId;
        if (!codeOfSkill.empty()) {
            code = label.skillId < static_cast<int>(codeOfSkill.size())
                       ? codeOfSkill[static_cast<std::size_t>(label.skillId)]
                       : -1;
        }
        if (code < 0 || code >= model.codes()) {
            ignored_.push_back(who + "': the model has no such skill");
            continue;
        }
        if (find(*spec)) {
            ignored_.push_back(who + "': that skill is already labeled");
            continue;
        }
        skills_.push_back({*spec, label.skillId, code, model.code(code)});
    }
}

const LibrarySkill* SkillLibrary::find(const SkillSpec& skill) const {
    for (const LibrarySkill& s : skills_) {
        if (s.skill == skill) return &s;
    }
    return nullptr;
}

std::string SkillLibrary::missingSkill(const KitchenScene& scene, const Plan& plan) const {
    for (const PlanStep& step : plan) {
        if (!find(step.skill)) {
            return "no skill labeled " + skillLabel(scene, step.skill) + "; label one";
        }
    }
    return {};
}

std::vector<SkillLabel> readLabelsFile(const std::filesystem::path& file, bool acceptProposals) {
    std::ifstream in(file, std::ios::binary);
    if (!in) failAt(file, 0, 0, "cannot read the labels file");
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json doc = parseJson(text.str(), file);
    if (doc.is_array()) return labelsFromJson(doc, file);
    if (!doc.is_object() || !doc.contains("human")) {
        failAt(file, 0, 0, "expected a labels array or a labels export with a \"human\" field");
    }
    std::vector<SkillLabel> labels;
    const nlohmann::json& human = doc["human"];
    if (!human.is_array()) failAt(file, 0, 0, "should be an array", "human");
    for (std::size_t i = 0; i < human.size(); ++i)
        labels.push_back(labelFromJson(human[i], file, "human[" + std::to_string(i) + "]"));
    if (acceptProposals && doc.contains("proposals")) {
        for (const LabelProposal& p : proposalsFromJson(doc["proposals"], file)) {
            if (p.action.empty()) continue;  // the machine had nothing to say
            SkillLabel label;
            label.skillId = p.skillId;
            label.action = p.action;
            label.location = p.location;
            label.text = p.text;
            label.source = p.provider;
            label.time = p.time;
            labels.push_back(label);
        }
    }
    return labels;
}

DiscoverySkillModel loadDiscoverySkillModel(const std::filesystem::path& discoveryDir) {
    const DiscoveryFiles files{discoveryDir};
    if (std::filesystem::exists(files.skills())) {
        return {loadModel(files.skills()), files.skills(), {}};
    }
    const DiscoveryReport report = loadReport(files.report());
    std::vector<int> codeOfSkill;
    for (const DiscoveredSkill& s : report.skills) {
        if (s.id >= static_cast<int>(codeOfSkill.size()))
            codeOfSkill.resize(static_cast<std::size_t>(s.id) + 1, -1);
        codeOfSkill[static_cast<std::size_t>(s.id)] = s.code;
    }
    return {loadModel(files.selected()), files.selected(), codeOfSkill};
}

}  // namespace sb
