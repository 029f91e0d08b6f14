// Plans in the project file: a plan with its last run round-trips through JSON, and
// bad fields are errors naming the field.
#include "core/plan/plan_file.h"

#include <gtest/gtest.h>

#include "core/util/diagnostic.h"

namespace sb {
namespace {

class PlanFileTest : public ::testing::Test {
protected:
    PlanFileTest() : scene_(loadDefaultScene()) {}

    PlanStep step(const char* label, const char* object) const {
        return {*parseSkillLabel(scene_, label), scene_.findObject(object)};
    }
    std::string errorOf(const nlohmann::json& json) const {
        try {
            planFromJson(scene_, json, "p.sbproj", "plans[0]");
        } catch (const InputError& e) {
            return e.diagnostic().text();
        }
        return "";
    }

    KitchenScene scene_;
};

TEST_F(PlanFileTest, PlanWithItsLastRunRoundTrips) {
    PlanRecord plan;
    plan.source = {"09_tomato_into_pot", 3};
    plan.name = "Tomato soup";
    plan.goal = "in(tomato, pot)";
    plan.planner = "symbolic";
    plan.steps = {step("pick(left of stove)", "tomato"), step("place(pot)", "tomato")};
    plan.ran = true;
    plan.results = {{true, "", 0.004, 17, 2, 3}, {false, "missed grasp", 0.03, 300, 7}};
    plan.failure = "step 2 place(tomato, pot): missed grasp";
    const nlohmann::json json = planToJson(scene_, plan);
    EXPECT_EQ(json["steps"][0]["object"], "tomato");
    EXPECT_EQ(json["steps"][1]["location"], "pot");
    EXPECT_EQ(json["lastRun"]["steps"][0]["iterations"], 17);

    const PlanRecord back = planFromJson(scene_, json, "p.sbproj", "plans[0]");
    EXPECT_EQ(back.source.task, "09_tomato_into_pot");
    EXPECT_EQ(back.source.variation, 3);
    EXPECT_EQ(back.name, "Tomato soup");
    EXPECT_EQ(back.goal, plan.goal);
    EXPECT_EQ(back.planner, "symbolic");
    EXPECT_EQ(back.steps, plan.steps);
    ASSERT_TRUE(back.ran);
    EXPECT_FALSE(back.success);
    EXPECT_EQ(back.failure, plan.failure);
    ASSERT_EQ(back.results.size(), 2u);
    EXPECT_TRUE(back.results[0].success);
    EXPECT_DOUBLE_EQ(back.results[0].residual, 0.004);
    EXPECT_EQ(back.results[0].candidate, 3);
    EXPECT_EQ(back.results[1].candidate, 0);
    EXPECT_EQ(back.results[1].reason, "missed grasp");
    EXPECT_EQ(back.results[1].skillId, 7);
}

TEST_F(PlanFileTest, PlanNeverRunHasNoResultsAndNoTask) {
    PlanRecord plan;
    plan.goal = "holding(salt)";
    plan.planner = "edited";
    plan.steps = {step("pick(right cupboard)", "salt")};
    const nlohmann::json json = planToJson(scene_, plan);
    EXPECT_FALSE(json.contains("lastRun"));
    EXPECT_FALSE(json.contains("task"));
    EXPECT_FALSE(json.contains("name"));  // named after its goal
    const PlanRecord back = planFromJson(scene_, json, "p.sbproj", "plans[0]");
    EXPECT_TRUE(back.source.task.empty());
    EXPECT_FALSE(back.ran);
    EXPECT_EQ(back.steps, plan.steps);
}

TEST_F(PlanFileTest, BadFieldsNameTheField) {
    PlanRecord plan;
    plan.goal = "in(tomato, pot)";
    plan.planner = "symbolic";
    plan.steps = {step("pick(left of stove)", "tomato"), step("place(pot)", "tomato")};
    nlohmann::json json = planToJson(scene_, plan);

    nlohmann::json banana = json;
    banana["steps"][1]["object"] = "banana";
    EXPECT_NE(errorOf(banana).find("plans[0].steps[1].object"), std::string::npos)
        << errorOf(banana);
    EXPECT_NE(errorOf(banana).find("unknown object 'banana'"), std::string::npos);

    nlohmann::json pour = json;
    pour["steps"][0]["action"] = "pour";
    EXPECT_NE(errorOf(pour).find("plans[0].steps[0].location"), std::string::npos);

    nlohmann::json noGoal = json;
    noGoal.erase("goal");
    EXPECT_NE(errorOf(noGoal).find("plans[0].goal"), std::string::npos);

    nlohmann::json badName = json;
    badName["name"] = 3;
    EXPECT_NE(errorOf(badName).find("plans[0].name"), std::string::npos) << errorOf(badName);

    nlohmann::json badVariation = json;
    badVariation["task"] = "09_tomato_into_pot";
    badVariation["variation"] = -1;
    EXPECT_NE(errorOf(badVariation).find("plans[0].variation"), std::string::npos);
    EXPECT_EQ(errorOf(nlohmann::json::array()).find("p.sbproj"), 0u);
}

}  // namespace
}  // namespace sb
