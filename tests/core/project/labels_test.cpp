// Tests of skill labels and proposals: JSON round trip through a saved project, bad fields
// named, the export.
#include "core/project/labels.h"

#include <gtest/gtest.h>

#include "core/project/project.h"
#include "core/util/diagnostic.h"
#include "tests/core/project/test_folder.h"

namespace sb {
namespace {

using nlohmann::json;
using test::TestFolder;

SkillLabel schemaLabel() {
    SkillLabel label;
    label.skillId = 3;
    label.action = "pick";
    label.location = "left cupboard";
    label.text = "pick(left cupboard)";
    label.author = "ayse";
    label.time = "2026-12-13T16:20:00Z";
    label.discovery = "kitchen.discovery";
    label.members = {"demo_000", "demo_007"};
    return label;
}

Diagnostic diagnosticOf(const json& labels) {
    try {
        labelsFromJson(labels, "p.sbproj");
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "no error for " << labels.dump();
    return {};
}

TEST(Labels, RoundTripThroughASavedProject) {
    TestFolder dir;
    SkillLabel free;
    free.skillId = 0;
    free.text = "wipe the table";
    free.author = "ben";
    free.time = "2026-12-13T16:21:00Z";
    SkillLabel accepted = schemaLabel();  // a machine's proposal, accepted: its confidence stays
    accepted.skillId = 3;
    accepted.source = "offline";
    accepted.confidence = 0.75;
    const std::vector<SkillLabel> labels = {schemaLabel(), free, accepted};
    EXPECT_FALSE(labelsToJson(labels)[0].contains("confidence"));  // typed by a person

    Project project;
    project.datasetSource = dir.path() / "data";
    project.labels = labelsToJson(labels);
    saveProject(project, dir.path() / "p.sbproj");
    const Project loaded = loadProject(dir.path() / "p.sbproj");
    EXPECT_EQ(labelsFromJson(loaded.labels, dir.path() / "p.sbproj"), labels);
}

TEST(Labels, OlderFieldsMayBeMissing) {
    const auto labels =
        labelsFromJson(json::parse(R"j([{"skill": 2, "label": "pour(pot)"}])j"), "");
    ASSERT_EQ(labels.size(), 1u);
    EXPECT_EQ(labels[0].skillId, 2);
    EXPECT_EQ(labels[0].source, "human");
    EXPECT_TRUE(labels[0].members.empty());
    EXPECT_FALSE(labels[0].confidence.has_value());
}

TEST(Labels, BadFieldsAreNamed) {
    Diagnostic d = diagnosticOf(json::parse(R"([{"skill": 1, "label": "x"}, {"label": "y"}])"));
    EXPECT_EQ(d.field, "labels[1].skill");
    EXPECT_EQ(d.file, "p.sbproj");
    d = diagnosticOf(json::parse(R"([{"skill": -4, "label": "x"}])"));
    EXPECT_EQ(d.field, "labels[0].skill");
    d = diagnosticOf(json::parse(R"([{"skill": 1, "label": 7}])"));
    EXPECT_EQ(d.field, "labels[0].label");
    EXPECT_NE(d.message.find("string"), std::string::npos);
    d = diagnosticOf(json::parse(R"([{"skill": 1, "label": ""}])"));
    EXPECT_EQ(d.field, "labels[0].label");
    d = diagnosticOf(json::parse(R"([{"skill": 1, "label": "x", "members": ["a", 2]}])"));
    EXPECT_EQ(d.field, "labels[0].members[1]");
    d = diagnosticOf(json::parse(R"([{"skill": 1, "label": "x", "confidence": 1.5}])"));
    EXPECT_EQ(d.field, "labels[0].confidence");
    d = diagnosticOf(json::parse(R"([{"skill": 1, "label": "x", "confidence": "high"}])"));
    EXPECT_EQ(d.field, "labels[0].confidence");
    d = diagnosticOf(json::parse(R"([3])"));
    EXPECT_EQ(d.field, "labels[0]");
    d = diagnosticOf(json::object());
    EXPECT_EQ(d.field, "labels");
}

TEST(Labels, ExportKeepsHumanLabelsApartFromProposals) {
    SkillLabel machine = schemaLabel();
    machine.skillId = 4;
    machine.source = "offline";
    const json out = labelsExportJson({schemaLabel(), machine});
    ASSERT_TRUE(out.contains("proposals"));
    EXPECT_TRUE(out["proposals"].is_array());
    EXPECT_TRUE(out["proposals"].empty());
    ASSERT_EQ(out["human"].size(), 1u);
    const json& h = out["human"][0];
    EXPECT_EQ(h["skill"], 3);
    EXPECT_EQ(h["label"], "pick(left cupboard)");
    EXPECT_EQ(h["author"], "ayse");
    EXPECT_EQ(h["time"], "2026-12-13T16:20:00Z");
    EXPECT_EQ(h["members"], json({"demo_000", "demo_007"}));
}

LabelProposal vlmProposal() {
    LabelProposal p;
    p.skillId = 1;
    p.action = "place";
    p.location = "pot";
    p.text = "place(pot)";
    p.confidence = 0.6;
    p.provider = "openai";
    p.model = "gpt-4o";
    p.time = "2026-12-13T20:10:00Z";
    p.analysis = "The gripper opens over the pot.";
    p.reason = "<skill>place(pot)</skill>";
    return p;
}

// proposals live beside the labels, in the project and in the export.
TEST(Labels, ProposalsRoundTripThroughJsonAndASavedProject) {
    LabelProposal unmapped;
    unmapped.text = "the robot waves";
    unmapped.provider = "offline";
    const std::vector<LabelProposal> proposals = {vlmProposal(), unmapped};
    EXPECT_EQ(proposalsFromJson(proposalsToJson(proposals), "x.json"), proposals);

    TestFolder dir;
    Project project;
    project.datasetSource = dir.path() / "data";
    project.proposals = proposals;
    saveProject(project, dir.path() / "p.sbproj");
    EXPECT_EQ(loadProject(dir.path() / "p.sbproj").proposals, proposals);
}

TEST(Labels, BadProposalFieldsAreNamed) {
    auto fieldOf = [](const std::string& text) {
        try {
            proposalsFromJson(json::parse(text), "p.sbproj");
        } catch (const InputError& e) {
            EXPECT_EQ(e.diagnostic().file, "p.sbproj");
            return e.diagnostic().field;
        }
        return std::string("no error");
    };
    EXPECT_EQ(fieldOf(R"([{"skill": 1, "confidence": 0.5}])"), "proposals[0].provider");
    EXPECT_EQ(fieldOf(R"([{"skill": 1, "confidence": 2, "provider": "x"}])"),
              "proposals[0].confidence");
    EXPECT_EQ(fieldOf(R"([{"skill": 1, "provider": "x"}])"), "proposals[0].confidence");
    EXPECT_EQ(fieldOf(R"({})"), "proposals");
}

TEST(Labels, ExportListsProposalsWithProviderModelConfidenceAndTime) {
    const json out = labelsExportJson({schemaLabel()}, {vlmProposal()});
    ASSERT_EQ(out["human"].size(), 1u);
    ASSERT_EQ(out["proposals"].size(), 1u);
    const json& p = out["proposals"][0];
    EXPECT_EQ(p["skill"], 1);
    EXPECT_EQ(p["label"], "place(pot)");
    EXPECT_EQ(p["provider"], "openai");
    EXPECT_EQ(p["model"], "gpt-4o");
    EXPECT_EQ(p["confidence"], 0.6);
    EXPECT_EQ(p["time"], "2026-12-13T20:10:00Z");
}

}  // namespace
}  // namespace sb
