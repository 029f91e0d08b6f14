// `skillbench-cli run`: a plan executed with labeled skills, one line per step, the
// trace file, and the failures a user can act on (a missing skill, no skill source).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"
#include "tests/cli/labeled_kitchen.h"

namespace sb::test {
namespace {

class RunCli : public LabeledKitchenTest {
protected:
    static std::vector<std::string> skills() {
        return {"--model", model(), "--labels", labelsFile()};
    }
};

TEST_F(RunCli, ReportsEachStepAndWritesTheTrace) {
    std::vector<std::string> args = {"run", "--goal", "holding(salt)", "--out", path("t.json")};
    for (const std::string& a : skills()) args.push_back(a);
    const CliResult r = runCli(args);
    const auto out = lines(r.out);
    ASSERT_GE(out.size(), 5u) << r.out << r.err;
    EXPECT_EQ(out[0], "plan (symbolic):");
    EXPECT_EQ(out[1], "1. pick(salt, left cupboard)");
    EXPECT_EQ(out[2], "2. Done");
    EXPECT_TRUE(out[3].rfind("✓ 1. pick(salt, left cupboard)  residual ", 0) == 0 ||
                out[3].rfind("✗ 1. pick(salt, left cupboard)  residual ", 0) == 0)
        << out[3];
    EXPECT_EQ(out.back(), "wrote " + path("t.json"));

    const nlohmann::json trace = nlohmann::json::parse(readFile(path("t.json")));
    EXPECT_EQ(r.exitCode, trace["success"].get<bool>() ? 0 : 1) << r.out;
    EXPECT_EQ(trace["goal"], "holding(salt)");
    ASSERT_EQ(trace["steps"].size(), 1u);
    const nlohmann::json& step = trace["steps"][0];
    EXPECT_EQ(step["step"], "pick(salt, left cupboard)");
    EXPECT_EQ(step["trajectory"].size(), 100u);
    EXPECT_EQ(step["joints"].size(), 100u);
    EXPECT_EQ(step["success"].get<bool>(), out[3].rfind("✓", 0) == 0);
    if (trace["success"].get<bool>()) {
        EXPECT_TRUE(contains(r.out, "goal reached\nresult: success\n")) << r.out;
    } else {
        EXPECT_TRUE(contains(r.out, "result: FAILED: step 1 pick(salt, left cupboard): ")) << r.out;
    }
}

TEST_F(RunCli, StepWithoutALabeledSkillFailsBeforeAnythingMoves) {
    std::vector<std::string> args = {"run", "--goal", "poured(salt, pot)"};
    for (const std::string& a : skills()) args.push_back(a);
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_FALSE(contains(r.out, "1. pick(salt, left cupboard)  residual")) << r.out;
    EXPECT_TRUE(contains(r.out, "✗ 2. pour(salt, pot): no skill labeled pour(pot); label one\n"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "result: FAILED: step 2 pour(salt, pot): no skill")) << r.out;
}

TEST_F(RunCli, ProjectSkillsComeFromItsDiscoveryAndItsLabels) {
    const CliResult d = runCli({"discover", "--data", path("kitchen"), "--sizes", "3", "--seeds",
                                "1", "--iterations", "3000", "--out", path("disc")});
    ASSERT_EQ(d.exitCode, 0) << d.err;
    const CliResult i = runCli({"import", "--data", path("kitchen"), "--out", path("p.sbproj")});
    ASSERT_EQ(i.exitCode, 0) << i.err;
    const CliResult none =
        runCli({"run", "--project", path("p.sbproj"), "--goal", "holding(salt)"});
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_TRUE(contains(none.err, "no skill discovery yet")) << none.err;

    // Label every discovered skill after its first demo, as the GUI's labeling would.
    nlohmann::json project = nlohmann::json::parse(readFile(path("p.sbproj")));
    const nlohmann::json report = nlohmann::json::parse(readFile(path("disc/report.json")));
    const nlohmann::json truth = nlohmann::json::parse(readFile(path("kitchen/labels.json")));
    project["discovery"] = path("disc");
    for (const nlohmann::json& skill : report["skills"]) {
        const std::string demo = skill["members"][0];
        project["labels"].push_back({{"skill", skill["id"]}, {"label", truth[demo]}});
    }
    writeFile(path("p.sbproj"), project.dump());
    const CliResult r =
        runCli({"plan", "--project", path("p.sbproj"), "--goal", "poured(salt, pot)"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "warning: step 2: no skill labeled pour(pot); label one\n");
}

TEST_F(RunCli, NeedsAProjectOrAModelWithLabels) {
    const CliResult r = runCli({"run", "--goal", "holding(salt)"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--project")) << r.err;
}

TEST_F(RunCli, LabelsFileErrorsNameTheFile) {
    writeFile(path("bad.json"), "{\"labels\": 3}");
    const CliResult r = runCli(
        {"run", "--goal", "holding(salt)", "--model", model(), "--labels", path("bad.json")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, path("bad.json"))) << r.err;
}

}  // namespace
}  // namespace sb::test
