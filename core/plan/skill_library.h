// Which latent each plan step starts from: the skills people labeled, mapped onto a model's codes.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/plan/plan_step.h"
#include "core/project/labels.h"
#include "core/sim/scene.h"

namespace sb {

// One labeled skill the planner can use.
struct LibrarySkill {
    SkillSpec skill;
    int skillId = -1;        // the discovered skill the label names
    int code = -1;           // its code in the model
    Eigen::VectorXd latent;  // that code's vector: where the latent planner starts
};

class SkillLibrary {
public:
    // codeOfSkill[id] is the model's code of discovered skill `id`; empty means code = id
    // (skills.model, or a model whose codes were labeled directly). A label is used when its
    // action and location (or, without them, its text) name a skill of the scene and its id has
    // a code; the others are listed in ignored(). The first label of a skill wins.
    SkillLibrary(const KitchenScene& scene, const VqCnmp& model,
                 const std::vector<SkillLabel>& labels, const std::vector<int>& codeOfSkill = {});

    const std::vector<LibrarySkill>& skills() const { return skills_; }
    const std::vector<std::string>& ignored() const { return ignored_; }
    // nullptr when no label names this skill.
    const LibrarySkill* find(const SkillSpec& skill) const;
    // "no skill labeled place(left of stove); label one" for the first step without a skill;
    // empty when every step has one.
    std::string missingSkill(const KitchenScene& scene, const Plan& plan) const;

private:
    std::vector<LibrarySkill> skills_;
    std::vector<std::string> ignored_;
};

// Labels read from a file: a labels array (as a project stores them) or a labels export
// ({"human": [...], "proposals": [...]}, as `label --out` writes), whose human labels are used;
// with acceptProposals, the export's machine proposals are taken as labels too (after the
// human ones, so a human label of the same skill wins). Throws InputError naming the file.
std::vector<SkillLabel> readLabelsFile(const std::filesystem::path& file, bool acceptProposals);

// The model whose codes a discovery's skill ids refer to: skills.model when the discovery was
// retrained (code = id), else selected.model with the report's id -> code map.
struct DiscoverySkillModel {
    VqCnmp model;
    std::filesystem::path file;
    std::vector<int> codeOfSkill;  // empty for skills.model
};
// Throws InputError (report, model files) naming the file.
DiscoverySkillModel loadDiscoverySkillModel(const std::filesystem::path& discoveryDir);

}  // namespace sb
