// The plan executor: a two-step plan that runs on a trained model, and each failure
// reason a step can end with: missing skill, unreachable target, missed grasp, collision, wrong
// effect; then the goal, the stop token and the trace JSON.
#include "core/plan/executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "core/robot/robot_model.h"
#include "core/sim/demonstrator.h"
#include "tests/core/plan/kitchen_model.h"

namespace sb {
namespace {

// The plan tests' model of the ten kitchen skills (kitchen_model.h) and the bundled UR10.
class ExecutorTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = std::make_unique<KitchenScene>(loadDefaultScene());
        const std::vector<SkillSpec> skills = kitchenSkills(*scene_);
        model_ = &test::kitchenPlanningModel();
        robot_ = std::make_unique<RobotModel>(loadUrdf(defaultRobotPath()));
        chain_ = std::make_unique<KinematicChain>(*robot_, robot_->root, defaultTipLink(*robot_));
        for (int k = 0; k < static_cast<int>(skills.size()); ++k)
            labels_.push_back(label(k, skillLabel(*scene_, skills[static_cast<std::size_t>(k)])));
    }
    static void TearDownTestSuite() {
        chain_.reset();
        robot_.reset();
        model_ = nullptr;
        scene_.reset();
        labels_.clear();
    }

    static SkillLabel label(int id, const std::string& text) {
        SkillLabel l;
        l.skillId = id;
        l.text = text;
        return l;
    }
    static const KitchenScene& scene() { return *scene_; }
    static int object(const char* name) { return scene_->findObject(name); }
    static PlanStep step(const char* label, const char* objectName) {
        return {*parseSkillLabel(*scene_, label), object(objectName)};
    }
    // The world holding `name` at home, as a pick leaves it.
    static WorldState holding(const char* name) {
        WorldState s = initialState(*scene_);
        const int o = object(name);
        s.held = o;
        s.heldOffset = canonicalHeldOffset(*scene_, o);
        s.objects[static_cast<std::size_t>(o)].status = ObjectStatus::Held;
        s.objects[static_cast<std::size_t>(o)].pose =
            Pose::fromIsometry(scene_->robot.home.isometry() * s.heldOffset.isometry());
        return s;
    }

    // The initial world with the lemon gone and the tomato in the middle of left of stove, where
    // the demos of its skills pick on average: the latent plans have little to move.
    static WorldState tomatoInTheMiddle(const Eigen::Vector2d& shift = Eigen::Vector2d::Zero()) {
        WorldState s = initialState(*scene_);
        s.objects[static_cast<std::size_t>(object("lemon"))].status = ObjectStatus::Absent;
        const Region& r =
            scene_->regions[static_cast<std::size_t>(scene_->findRegion("left of stove"))];
        s.objects[static_cast<std::size_t>(object("tomato"))].pose.position.head<2>() =
            r.demoCenter + shift;
        return s;
    }

    inline static std::unique_ptr<KitchenScene> scene_;
    inline static const VqCnmp* model_ = nullptr;
    inline static std::unique_ptr<RobotModel> robot_;
    inline static std::unique_ptr<KinematicChain> chain_;
    inline static std::vector<SkillLabel> labels_;
};

TEST_F(ExecutorTest, TwoStepPlanPutsTheTomatoIntoThePot) {
    const SkillLibrary library(scene(), *model_, labels_);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const Plan plan = {step("pick(left of stove)", "tomato"), step("place(pot)", "tomato")};
    const int tomato = object("tomato");
    int calls = 0;
    const PlanRun run = executor.run(
        tomatoInTheMiddle(), plan,
        [&](const std::vector<WorldState>& worlds) {
            EXPECT_EQ(worlds.size(), 3u);
            return inPot(worlds.back(), tomato) ? "" : "tomato is not in the pot";
        },
        [&](const StepResult&, int index, int total) {
            EXPECT_EQ(index, calls++);
            EXPECT_EQ(total, 2);
        });
    ASSERT_TRUE(run.success) << run.failure << "\n" << planRunText(run);
    EXPECT_EQ(calls, 2);
    ASSERT_EQ(run.steps.size(), 2u);
    for (const StepResult& s : run.steps) {
        EXPECT_TRUE(s.latent.reached) << s.text << " residual " << s.latent.residual;
        EXPECT_LE(s.latent.residual, 0.02);
        EXPECT_EQ(s.joints.size(), s.latent.trajectory.size());
        EXPECT_TRUE(s.unreachable.empty());
    }
    EXPECT_EQ(run.steps[0].trace.events.front().kind, EventKind::Grasp);
    EXPECT_TRUE(run.goalChecked);
    EXPECT_TRUE(inPot(run.end, tomato));
    EXPECT_TRUE(run.end.handEmpty());
    EXPECT_NE(planRunText(run).find("✓ 2. place(tomato, pot)  residual"), std::string::npos);
}

TEST_F(ExecutorTest, MissingSkillFailsBeforeAnythingMoves) {
    std::vector<SkillLabel> labels;
    for (const SkillLabel& l : labels_) {
        if (l.text != "place(right of stove)") labels.push_back(l);
    }
    const SkillLibrary library(scene(), *model_, labels);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const Plan plan = {step("pick(left of stove)", "tomato"),
                       step("place(right of stove)", "tomato")};
    const PlanRun run = executor.run(initialState(scene()), plan);
    EXPECT_FALSE(run.success);
    ASSERT_EQ(run.steps.size(), 1u);
    EXPECT_EQ(run.steps[0].index, 1);
    EXPECT_EQ(run.failure,
              "step 2 place(tomato, right of stove): no skill labeled place(right of stove); "
              "label one");
    EXPECT_TRUE(run.steps[0].trace.events.empty());
    EXPECT_EQ(run.end.objects[static_cast<std::size_t>(object("tomato"))].status,
              ObjectStatus::Placed);
}

TEST_F(ExecutorTest, TargetOutOfTheArmsReachIsUnreachableAtASampleTime) {
    // The same arm with its shoulder kept from lowering the upper arm toward the counter.
    RobotModel stiff = *robot_;
    for (Joint& j : stiff.joints) {
        if (j.name.find("shoulder_lift") != std::string::npos) {
            j.limits.lower = -0.3;
            j.limits.upper = 0.3;
        }
    }
    const KinematicChain chain(stiff, stiff.root, defaultTipLink(stiff));
    const SkillLibrary library(scene(), *model_, labels_);
    ExecutorOptions options;
    options.ik.restarts = 2;
    PlanExecutor executor(scene(), *model_, library, chain, options);
    const PlanRun run =
        executor.run(initialState(scene()), {step("pick(left of stove)", "tomato")});
    ASSERT_EQ(run.steps.size(), 1u);
    const StepResult& s = run.steps[0];
    EXPECT_FALSE(s.success);
    EXPECT_FALSE(s.unreachable.empty());
    EXPECT_EQ(s.reason.rfind("unreachable at t=", 0), 0u) << s.reason;
    EXPECT_TRUE(s.trace.events.empty());  // nothing moved
}

TEST_F(ExecutorTest, ClosingAwayFromTheObjectIsAMissedGrasp) {
    // No latent planning: the skill's mean closes where the demos did, not 10 cm further along
    // the fingers, where the tomato stands now.
    const WorldState start = tomatoInTheMiddle({0.1, 0.0});
    const SkillLibrary library(scene(), *model_, labels_);
    ExecutorOptions options;
    options.latent.maxIterations = 0;
    PlanExecutor executor(scene(), *model_, library, *chain_, options);
    const PlanRun run = executor.run(start, {step("pick(left of stove)", "tomato")});
    ASSERT_EQ(run.steps.size(), 1u);
    EXPECT_EQ(run.steps[0].reason.rfind("missed grasp at t=", 0), 0u) << run.steps[0].reason;
    EXPECT_NE(run.steps[0].reason.find("gripper closed on nothing"), std::string::npos);
}

TEST_F(ExecutorTest, SomethingInTheWayIsACollisionNamingIt) {
    // The potato hangs right above the tomato, where the gripper comes down.
    WorldState start = tomatoInTheMiddle();
    const ObjectState& tomato = start.objects[static_cast<std::size_t>(object("tomato"))];
    ObjectState& potato = start.objects[static_cast<std::size_t>(object("potato"))];
    potato.pose.position = tomato.pose.position + Eigen::Vector3d(0.0, 0.0, 0.2);
    const SkillLibrary library(scene(), *model_, labels_);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const PlanRun run = executor.run(start, {step("pick(left of stove)", "tomato")});
    ASSERT_EQ(run.steps.size(), 1u);
    EXPECT_EQ(run.steps[0].reason.rfind("collision at t=", 0), 0u) << run.steps[0].reason;
    EXPECT_NE(run.steps[0].reason.find("potato"), std::string::npos) << run.steps[0].reason;
    EXPECT_EQ(run.failure.rfind("step 1 pick(tomato, left of stove): collision", 0), 0u);
}

TEST_F(ExecutorTest, AStepFailsOnlyOnceEveryCandidatePlanFailedItsCheck) {
    // The potato above the tomato again: no latent plan gets the fingers past it.
    WorldState start = tomatoInTheMiddle();
    start.objects[static_cast<std::size_t>(object("potato"))].pose.position =
        start.objects[static_cast<std::size_t>(object("tomato"))].pose.position +
        Eigen::Vector3d(0.0, 0.0, 0.2);
    const SkillLibrary library(scene(), *model_, labels_);
    const Plan plan = {step("pick(left of stove)", "tomato")};
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const PlanRun run = executor.run(start, plan);
    ASSERT_EQ(run.steps.size(), 1u);
    const StepResult& all = run.steps[0];
    EXPECT_EQ(all.candidatesTried, ExecutorOptions().candidates);
    EXPECT_EQ(all.candidate, 0);  // the failure reported is that of the skill's own code
    EXPECT_NE(all.reason.find("[all 20 candidate plans failed]"), std::string::npos) << all.reason;

    ExecutorOptions one;
    one.candidates = 1;
    PlanExecutor single(scene(), *model_, library, *chain_, one);
    const PlanRun alone = single.run(start, plan);
    ASSERT_EQ(alone.steps.size(), 1u);
    EXPECT_EQ(alone.steps[0].candidatesTried, 1);
    EXPECT_EQ(alone.steps[0].reason.find("candidate"), std::string::npos);
    // The first candidate is the same plan either way, and a rerun repeats the run exactly.
    EXPECT_EQ(alone.steps[0].latent.z, all.latent.z);
    EXPECT_EQ(executor.run(start, plan).steps[0].reason, all.reason);
}

TEST_F(ExecutorTest, AMislabeledSkillHasTheWrongEffect) {
    // Someone labeled the place-into-pot skill "pour(pot)": it lets go of the salt.
    std::vector<SkillLabel> labels;
    const std::vector<SkillSpec> skills = kitchenSkills(scene());
    const int placePot = static_cast<int>(
        std::find(skills.begin(), skills.end(), *parseSkillLabel(scene(), "place(pot)")) -
        skills.begin());
    labels.push_back(label(placePot, "pour(pot)"));
    const SkillLibrary library(scene(), *model_, labels);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const PlanRun run = executor.run(holding("salt"), {step("pour(pot)", "salt")});
    ASSERT_EQ(run.steps.size(), 1u);
    const std::string& reason = run.steps[0].reason;
    EXPECT_EQ(reason.rfind("wrong effect: expected holding(salt), poured(salt, pot)", 0), 0u)
        << reason;
}

TEST_F(ExecutorTest, GoalNotReachedAfterGoodStepsIsTheFailure) {
    const SkillLibrary library(scene(), *model_, labels_);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const PlanRun run =
        executor.run(tomatoInTheMiddle(), {step("pick(left of stove)", "tomato")},
                     [](const std::vector<WorldState>&) { return "potato is not in the pot"; });
    EXPECT_TRUE(run.stepsSucceeded) << run.failure;
    EXPECT_FALSE(run.success);
    EXPECT_EQ(run.failure, "goal not reached: potato is not in the pot");
    EXPECT_TRUE(sb::holding(run.end, object("tomato")));
}

TEST_F(ExecutorTest, StopRequestEndsBeforeTheNextStep) {
    const SkillLibrary library(scene(), *model_, labels_);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    std::stop_source stop;
    stop.request_stop();
    const PlanRun run = executor.run(initialState(scene()), {step("pick(left of stove)", "lemon")},
                                     {}, {}, stop.get_token());
    EXPECT_TRUE(run.stopped);
    EXPECT_TRUE(run.steps.empty());
    EXPECT_EQ(run.failure, "stopped before step 1");
}

TEST_F(ExecutorTest, TraceJsonHoldsEveryStepsPlanPathAndEvents) {
    const SkillLibrary library(scene(), *model_, labels_);
    PlanExecutor executor(scene(), *model_, library, *chain_);
    const PlanRun run = executor.run(tomatoInTheMiddle(), {step("pick(left of stove)", "tomato")});
    const nlohmann::json j = planRunToJson(scene(), run);
    EXPECT_EQ(j["success"], run.success);
    ASSERT_EQ(j["steps"].size(), 1u);
    const nlohmann::json& s = j["steps"][0];
    EXPECT_EQ(s["step"], "pick(tomato, left of stove)");
    EXPECT_EQ(s["trajectory"].size(), run.steps[0].latent.trajectory.size());
    EXPECT_EQ(s["trajectory"][0].size(), 9u);
    EXPECT_EQ(s["joints"].size(), s["trajectory"].size());
    EXPECT_EQ(s["events"][0]["kind"], "grasp");
    EXPECT_EQ(s["added"][0], "holding(tomato)");
    EXPECT_EQ(s["candidate"], run.steps[0].candidate);
    EXPECT_EQ(s["candidatesTried"], run.steps[0].candidatesTried);
}

TEST_F(ExecutorTest, LibraryMapsLabelsToCodesAndSaysWhatItIgnored) {
    const VqCnmp& model = *model_;
    auto make = [](int id, const std::string& action, const std::string& location,
                   const std::string& text) {
        SkillLabel l;
        l.skillId = id;
        l.action = action;
        l.location = location;
        l.text = text;
        return l;
    };
    // Skill 1 has code 2, skill 2 code 1, skill 0 code 0, skill 5 none.
    const SkillLibrary library(
        scene(), model,
        {make(0, "pick", "left cupboard", "pick(left cupboard)"), make(1, "", "", "place(pot)"),
         make(5, "pour", "pot", "pour(pot)"), make(0, "stir", "pot", "stir(pot)"),
         make(2, "pick", "left cupboard", "pick(left cupboard)")},
        {0, 2, 1});
    ASSERT_EQ(library.skills().size(), 2u);
    EXPECT_EQ(library.skills()[1].code, 2);
    EXPECT_EQ(library.skills()[1].latent, model.code(2));
    ASSERT_EQ(library.ignored().size(), 3u);
    EXPECT_NE(library.ignored()[0].find("the model has no such skill"), std::string::npos);
    EXPECT_NE(library.ignored()[1].find("not a skill of"), std::string::npos);
    EXPECT_NE(library.ignored()[2].find("already labeled"), std::string::npos);
    const Plan plan = {step("pick(left cupboard)", "salt"), step("place(left of stove)", "salt")};
    EXPECT_EQ(library.missingSkill(scene(), plan),
              "no skill labeled place(left of stove); label one");
}

}  // namespace
}  // namespace sb
