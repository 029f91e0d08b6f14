// `skillbench-cli plan` and `eval`: plans printed as numbered steps, goals without a
// plan explained, steps no labeled skill can do warned about, and the eval dispatcher.
#include <gtest/gtest.h>

#include "tests/cli/cli_runner.h"
#include "tests/cli/labeled_kitchen.h"

namespace sb::test {
namespace {

TEST(PlanCli, PrintsTheShortestPlanEndingWithDone) {
    const CliResult r = runCli({"plan", "--goal", "in(tomato, pot) and poured(salt, pot)"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "1. pick(tomato, left of stove)\n2. place(tomato, pot)\n"
              "3. pick(salt, left cupboard)\n4. pour(salt, pot)\n5. Done\n");
}

TEST(PlanCli, GoalWithoutAPlanSaysWhyAndExitsWithOne) {
    const CliResult r = runCli({"plan", "--goal", "in(salt, pot)"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(contains(r.err, "no plan (symbolic): ")) << r.err;
    EXPECT_TRUE(contains(r.err, "salt")) << r.err;
}

TEST(PlanCli, BadGoalNamesTheOptionAndTheUnknownObject) {
    const CliResult r = runCli({"plan", "--goal", "in(banana, pot)"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "--goal")) << r.err;
    EXPECT_TRUE(contains(r.err, "banana")) << r.err;
}

TEST(PlanCli, UnknownPlannerIsAUsageError) {
    const CliResult r = runCli({"plan", "--goal", "in(tomato, pot)", "--planner", "oracle"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "--planner oracle")) << r.err;
}

TEST(EvalCli, DispatchesToItsSubcommandsAndRejectsOthers) {
    EXPECT_EQ(runCli({"eval"}).exitCode, 2);
    const CliResult bogus = runCli({"eval", "bogus"});
    EXPECT_EQ(bogus.exitCode, 2);
    EXPECT_TRUE(contains(bogus.err, "unknown evaluation 'bogus'")) << bogus.err;
    const CliResult tasks = runCli({"eval", "tasks", "--help"});
    EXPECT_EQ(tasks.exitCode, 0);
    EXPECT_TRUE(contains(tasks.out, "--trials")) << tasks.out;
    const CliResult low = runCli({"eval", "low-level", "--help"});
    EXPECT_EQ(low.exitCode, 0);
    EXPECT_TRUE(contains(low.out, "--demos-per-skill")) << low.out;
}

class PlanSkillsCli : public LabeledKitchenTest {};

TEST_F(PlanSkillsCli, WarnsAboutStepsNoLabeledSkillCanDo) {
    // The model knows pick(left cupboard), pick(left of stove) and place(pot) only.
    const CliResult r = runCli(
        {"plan", "--goal", "poured(salt, pot)", "--model", model(), "--labels", labelsFile()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "1. pick(salt, left cupboard)\n2. pour(salt, pot)\n3. Done\n");
    EXPECT_EQ(r.err, "warning: step 2: no skill labeled pour(pot); label one\n");
}

TEST_F(PlanSkillsCli, EvalTasksReportsPlanValidityAndExecutionPerTaskAndClass) {
    const CliResult r = runCli({"eval", "tasks", "--model", model(), "--labels", labelsFile(),
                                "--task", "02_pick_tomato", "--trials", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_GE(out.size(), 8u) << r.out;
    EXPECT_EQ(out[2].rfind("02_pick_tomato", 0), 0u) << r.out;
    EXPECT_TRUE(contains(out[2], " short ")) << out[2];
    EXPECT_TRUE(contains(out[2], "  2/2   100.0%")) << out[2];
    EXPECT_EQ(out[4].rfind("short", 0), 0u) << r.out;
    EXPECT_TRUE(contains(r.out, "\nall ")) << r.out;
}

}  // namespace
}  // namespace sb::test
