// Tests of the symbolic action model: step text, preconditions (blocking, hand, free places) and
// the effects applyStep gives, checked against the symbolic state of the kitchen.
#include "core/plan/plan_step.h"

#include <gtest/gtest.h>

#include "core/plan/task_suite.h"
#include "core/sim/execution.h"

namespace sb {
namespace {

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

KitchenScene kitchenWith(std::vector<TaskPlacement> placement) {
    Task task;
    task.file = "test-task.json";
    task.variations.push_back({std::move(placement)});
    return variationScene(kitchen(), task, 0);
}

PlanStep step(const KitchenScene& scene, SkillAction a, const std::string& object,
              const std::string& region) {
    return {{a, scene.findRegion(region)}, scene.findObject(object)};
}

TEST(PlanStep, TextNamesActionObjectAndLocation) {
    const KitchenScene& k = kitchen();
    const Plan plan = {step(k, SkillAction::Pick, "tomato", "left of stove"),
                       step(k, SkillAction::Place, "tomato", "pot")};
    EXPECT_EQ(stepText(k, plan[0]), "pick(tomato, left of stove)");
    EXPECT_EQ(planText(k, plan),
              "1. pick(tomato, left of stove)\n2. place(tomato, pot)\n3. Done\n");
    EXPECT_EQ(planText(k, {}), "1. Done\n");
}

TEST(PlanStep, BackObjectIsBlockedUntilTheFrontOneIsGone) {
    const KitchenScene& k = kitchen();
    const WorldState s = initialState(k);
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Pick, "oil bottle", "left cupboard")),
              "oil bottle is blocked by salt");
    const PlanStep pickSalt = step(k, SkillAction::Pick, "salt", "left cupboard");
    ASSERT_EQ(preconditionFailure(k, s, pickSalt), "");
    WorldState held = applyStep(k, s, pickSalt);
    EXPECT_TRUE(holding(held, k.findObject("salt")));
    EXPECT_FALSE(blocked(k, held, k.findObject("oil bottle")));
    // The hand is full now.
    EXPECT_EQ(preconditionFailure(k, held, step(k, SkillAction::Pick, "tomato", "left of stove")),
              "the hand is not empty (it holds salt)");
}

TEST(PlanStep, PickNeedsTheObjectAtThatRegion) {
    const KitchenScene& k = kitchen();
    const WorldState s = initialState(k);
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Pick, "tomato", "right cupboard")),
              "tomato is not at right cupboard (it is at left of stove)");
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Pick, "tomato", "pot")),
              "nothing can be picked from the pot");
    WorldState gone = s;
    gone.objects[k.findObject("tomato")].status = ObjectStatus::Absent;
    EXPECT_EQ(preconditionFailure(k, gone, step(k, SkillAction::Pick, "tomato", "left of stove")),
              "tomato is not in the kitchen");
    PlanStep bad = step(k, SkillAction::Pick, "tomato", "left of stove");
    bad.object = 99;
    EXPECT_EQ(preconditionFailure(k, s, bad), "the step names no known object");
}

TEST(PlanStep, PickEndsHoldingAtHomeInTheCanonicalGrasp) {
    const KitchenScene& k = kitchen();
    const int tomato = k.findObject("tomato");
    const WorldState s =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "tomato", "left of stove"));
    EXPECT_EQ(s.held, tomato);
    EXPECT_EQ(s.objects[tomato].status, ObjectStatus::Held);
    const Pose offset = canonicalHeldOffset(k, tomato);
    EXPECT_TRUE(s.heldOffset.position.isApprox(offset.position));
    const Eigen::Vector3d expected = (k.robot.home.isometry() * offset.isometry()).translation();
    EXPECT_TRUE(s.objects[tomato].pose.position.isApprox(expected, 1e-9));
    // The grasp point sits at the tool point at home.
    EXPECT_TRUE((s.objects[tomato].pose.position + k.objects[tomato].grasp)
                    .isApprox(k.robot.home.position, 1e-9));
}

TEST(PlanStep, PlaceFillsAFrontRegionFromTheBack) {
    const KitchenScene k = kitchenWith({{"tomato", "left of stove", "a"}});
    const int tomato = k.findObject("tomato");
    const int cupboard = k.findRegion("right cupboard");
    WorldState s =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "tomato", "left of stove"));
    const std::optional<Pose> pose = placePose(k, s, tomato, cupboard);
    ASSERT_TRUE(pose);
    const Eigen::Vector2d back = k.regions[cupboard].slotPositions.at("back");
    EXPECT_TRUE(pose->position.head<2>().isApprox(back));
    EXPECT_DOUBLE_EQ(pose->position.z(), k.regions[cupboard].support);
    EXPECT_TRUE(pose->orientation.isApprox(Eigen::Quaterniond::Identity()));

    s = applyStep(k, s, step(k, SkillAction::Place, "tomato", "right cupboard"));
    EXPECT_TRUE(s.handEmpty());
    EXPECT_EQ(s.objects[tomato].status, ObjectStatus::Placed);
    EXPECT_TRUE(at(k, s, tomato, cupboard));
    EXPECT_FALSE(blocked(k, s, tomato));
}

TEST(PlanStep, PlaceTakesTheFrontSlotOnlyWhenTheBackIsTaken) {
    const KitchenScene k =
        kitchenWith({{"milk", "right cupboard", "back"}, {"tomato", "left of stove", "a"}});
    const int cupboard = k.findRegion("right cupboard");
    const WorldState s =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "tomato", "left of stove"));
    const std::optional<Pose> pose = placePose(k, s, k.findObject("tomato"), cupboard);
    ASSERT_TRUE(pose);
    EXPECT_TRUE(pose->position.head<2>().isApprox(k.regions[cupboard].slotPositions.at("front")));
    const WorldState after =
        applyStep(k, s, step(k, SkillAction::Place, "tomato", "right cupboard"));
    EXPECT_TRUE(blocked(k, after, k.findObject("milk")));
}

TEST(PlanStep, NoPlaceBehindAnObjectInFront) {
    // The back slot is free, but reaching it means passing the salt in front.
    const KitchenScene k =
        kitchenWith({{"salt", "left cupboard", "front"}, {"tomato", "left of stove", "a"}});
    const WorldState s =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "tomato", "left of stove"));
    EXPECT_FALSE(placePose(k, s, k.findObject("tomato"), k.findRegion("left cupboard")));
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Place, "tomato", "left cupboard")),
              "left cupboard has no free place");
}

TEST(PlanStep, FullRegionHasNoFreePlaceButThePotAlwaysHasRoom) {
    const KitchenScene& k = kitchen();
    const WorldState s =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "potato", "right of stove"));
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Place, "potato", "left of stove")),
              "left of stove has no free place");
    // Its own place is free again.
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Place, "potato", "right of stove")),
              "");
    const PlanStep intoPot = step(k, SkillAction::Place, "potato", "pot");
    ASSERT_EQ(preconditionFailure(k, s, intoPot), "");
    const WorldState after = applyStep(k, s, intoPot);
    EXPECT_TRUE(inPot(after, k.findObject("potato")));
    EXPECT_TRUE(after.handEmpty());
    EXPECT_EQ(regionOf(k, after, k.findObject("potato")), -1);
}

TEST(PlanStep, PlaceNeedsTheObjectInHand) {
    const KitchenScene& k = kitchen();
    const WorldState s = initialState(k);
    EXPECT_EQ(preconditionFailure(k, s, step(k, SkillAction::Place, "tomato", "pot")),
              "not holding tomato (the hand is empty)");
    const WorldState again =
        applyStep(k, applyStep(k, s, step(k, SkillAction::Pick, "bean can", "right cupboard")),
                  step(k, SkillAction::Place, "bean can", "right cupboard"));
    EXPECT_TRUE(at(k, again, k.findObject("bean can"), k.findRegion("right cupboard")));
}

TEST(PlanStep, LiquidsArePouredNotPlacedIntoThePot) {
    const KitchenScene& k = kitchen();
    const WorldState s =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "salt", "left cupboard"));
    EXPECT_NE(preconditionFailure(k, s, step(k, SkillAction::Place, "salt", "pot"))
                  .find("does not go into the pot"),
              std::string::npos);
}

TEST(PlanStep, PourKeepsTheObjectInHandAndMarksItPoured) {
    const KitchenScene& k = kitchen();
    const int salt = k.findObject("salt");
    const WorldState held =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "salt", "left cupboard"));
    EXPECT_EQ(preconditionFailure(k, held, step(k, SkillAction::Pour, "salt", "left of stove")),
              "pour goes into the pot, not left of stove");
    const PlanStep pour = step(k, SkillAction::Pour, "salt", "pot");
    ASSERT_EQ(preconditionFailure(k, held, pour), "");
    const WorldState after = applyStep(k, held, pour);
    EXPECT_TRUE(poured(after, salt));
    EXPECT_TRUE(holding(after, salt));
    EXPECT_TRUE(after.objects[salt].pose.position.isApprox(held.objects[salt].pose.position));
    EXPECT_EQ(preconditionFailure(k, after, pour), "salt was already poured");

    const WorldState tomato =
        applyStep(k, initialState(k), step(k, SkillAction::Pick, "tomato", "left of stove"));
    EXPECT_EQ(preconditionFailure(k, tomato, step(k, SkillAction::Pour, "tomato", "pot")),
              "tomato is not pourable");
    EXPECT_EQ(preconditionFailure(k, initialState(k), pour),
              "not holding salt (the hand is empty)");
}

TEST(PlanStep, EffectsAgreeWithTheSimulatorsSymbolicState) {
    // After each step, the facts skillEffect promises hold in the symbolic state of the world.
    const KitchenScene& k = kitchen();
    const Plan plan = {step(k, SkillAction::Pick, "tomato", "left of stove"),
                       step(k, SkillAction::Place, "tomato", "pot"),
                       step(k, SkillAction::Pick, "salt", "left cupboard"),
                       step(k, SkillAction::Pour, "salt", "pot"),
                       step(k, SkillAction::Place, "salt", "left of stove"),
                       step(k, SkillAction::Pick, "oil bottle", "left cupboard")};
    WorldState s = initialState(k);
    for (const PlanStep& p : plan) {
        ASSERT_EQ(preconditionFailure(k, s, p), "") << stepText(k, p);
        s = applyStep(k, s, p);
        const SymbolicState facts = symbolicState(k, s);
        for (const Fact& f : skillEffect(k, p.skill, p.object))
            EXPECT_TRUE(facts.holds(f)) << stepText(k, p) << ": " << factText(k, f);
    }
}

TEST(PlanStep, ApplyStepGivesWhatTheSimulatorGives) {
    // A demonstration of each skill, executed in the simulator from the world it was made for,
    // ends in the same symbolic state as applyStep; a pick also in the same held pose.
    const KitchenScene& k = kitchen();
    for (const SkillSpec& skill : kitchenSkills(k)) {
        const GeneratedDemo demo = generateDemo(k, skill, 7);
        const PlanStep p{skill, demo.object};
        ASSERT_EQ(preconditionFailure(k, demo.start, p), "") << demo.label;
        const WorldState expected = applyStep(k, demo.start, p);
        const ExecutionTrace trace = execute(k, demo.start, demo.trajectory);
        ASSERT_TRUE(trace.success) << demo.label << ": " << trace.failure;
        EXPECT_EQ(symbolicText(k, symbolicState(k, trace.after)),
                  symbolicText(k, symbolicState(k, expected)))
            << demo.label;
        if (skill.action == SkillAction::Pick) {
            const Eigen::Vector3d sim = trace.after.objects[demo.object].pose.position;
            EXPECT_LT((sim - expected.objects[demo.object].pose.position).norm(), 0.005)
                << demo.label;
        }
    }
}

}  // namespace
}  // namespace sb
