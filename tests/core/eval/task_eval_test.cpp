// One task of the suite end to end (runTaskTrials, behind `eval tasks`): a symbolic plan that
// runs, and plans that fail their symbolic check before anything moves.
#include "core/eval/task_eval.h"

#include <gtest/gtest.h>

#include "core/robot/robot_model.h"
#include "core/sim/demonstrator.h"
#include "tests/core/plan/kitchen_model.h"

namespace sb {
namespace {

class TaskEvalTest : public ::testing::Test {
protected:
    TaskEvalTest()
        : scene_(loadDefaultScene()),
          robot_(loadUrdf(defaultRobotPath())),
          chain_(robot_, robot_.root, defaultTipLink(robot_)) {
        const std::vector<SkillSpec> skills = kitchenSkills(scene_);
        for (int k = 0; k < int(skills.size()); ++k) {
            SkillLabel l;
            l.skillId = k;
            l.text = skillLabel(scene_, skills[std::size_t(k)]);
            labels_.push_back(l);
        }
    }
    Task task(const char* id) const {
        return loadTask(defaultTaskDir() / (std::string(id) + ".json"), scene_);
    }
    std::vector<TaskTrial> run(const Task& t, int trials, const GoalPlanner& planner) const {
        const TaskSkills skills{test::kitchenPlanningModel(), labels_, noCodes_};
        return runTaskTrials(scene_, t, trials, planner, skills, chain_);
    }

    KitchenScene scene_;
    RobotModel robot_;
    KinematicChain chain_;
    std::vector<SkillLabel> labels_;
    std::vector<int> noCodes_;
};

TEST_F(TaskEvalTest, ASymbolicPlanIsValidAndRunsToTheGoal) {
    const GoalPlanner symbolic = [](const KitchenScene& s, const WorldState& w, const Goal& g) {
        return planSymbolic(s, w, g);
    };
    const std::vector<TaskTrial> trials = run(task("02_pick_tomato"), 2, symbolic);
    ASSERT_EQ(trials.size(), 2u);
    for (int v = 0; v < 2; ++v) {
        const TaskTrial& t = trials[std::size_t(v)];
        EXPECT_EQ(t.variation, v);
        EXPECT_EQ(t.length, LengthClass::Short);
        EXPECT_TRUE(t.valid);
        EXPECT_TRUE(t.executed) << t.failure;
        EXPECT_EQ(t.failure, "");
    }
    // No planner: the symbolic one, through the shortest plan the trial makes anyway.
    const std::vector<TaskTrial> again = run(task("02_pick_tomato"), 2, {});
    ASSERT_EQ(again.size(), 2u);
    for (const TaskTrial& t : again) EXPECT_TRUE(t.executed) << t.failure;
}

TEST_F(TaskEvalTest, APlanThatMissesTheGoalIsInvalidAndNeverRuns) {
    const Task stew = task("17_stew_tomato_lemon");
    int calls = 0;
    const GoalPlanner none = [&](const KitchenScene&, const WorldState&, const Goal&) {
        ++calls;
        return PlanResult{false, {}, "the model gave no plan"};
    };
    std::vector<TaskTrial> trials = run(stew, 1, none);
    ASSERT_EQ(trials.size(), 1u);
    EXPECT_EQ(calls, 1);
    EXPECT_FALSE(trials[0].valid);
    EXPECT_FALSE(trials[0].executed);
    EXPECT_EQ(trials[0].failure, "no valid plan: the model gave no plan");
    // The class is the shortest plan's (a stew of two takes several actions), not the answer's.
    EXPECT_NE(trials[0].length, LengthClass::Short);

    const GoalPlanner empty = [](const KitchenScene&, const WorldState&, const Goal&) {
        return PlanResult{true, {}, ""};
    };
    trials = run(stew, 1000, empty);  // more trials than kitchens: each kitchen once
    ASSERT_EQ(trials.size(), stew.variations.size());
    for (const TaskTrial& t : trials) {
        EXPECT_FALSE(t.valid);
        EXPECT_EQ(t.failure.rfind("no valid plan: ", 0), 0u) << t.failure;
        EXPECT_GT(t.failure.size(), std::string("no valid plan: ").size());
    }
}

}  // namespace
}  // namespace sb
