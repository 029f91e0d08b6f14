// Tests of the execution semantics on hand-made trajectories: grasp, release, pour, collisions,
// blocking.
#include "core/sim/execution.h"

#include <gtest/gtest.h>

#include "core/sim/demonstrator.h"
#include "sim_test_util.h"

namespace sb {
namespace {

using Eigen::Vector3d;
using test::key;

class ExecutionTest : public ::testing::Test {
protected:
    const KitchenScene& scene = test::kitchen();
    const Vector3d home = scene.robot.home.position;
    WorldState start = initialState(scene);

    int obj(const char* name) const { return scene.findObject(name); }
    int region(const char* name) const { return scene.findRegion(name); }
    bool holds(const WorldState& s, Predicate p, const char* o, const char* r = nullptr) const {
        return symbolicState(scene, s).holds({p, o ? obj(o) : -1, r ? region(r) : -1});
    }
    // Start holding `name` at home, as a place or pour skill does.
    void holdAtHome(const char* name) {
        const int i = obj(name);
        start.held = i;
        start.heldOffset = canonicalHeldOffset(scene, i);
        start.objects[i].status = ObjectStatus::Held;
    }
    // Home, above p, down to p, gripper to g, up, home.
    EeTrajectory topDown(const Vector3d& p, double g0, double g1, double up = 0.15) const {
        const Vector3d above = p + Vector3d(0, 0, up);
        return test::worldMotion(scene, {key(home, g0, 0), key(above, g0, 3), key(p, g0, 1.5),
                                         key(p, g1, 0.8), key(above, g1, 1.5), key(home, g1, 3)});
    }
    // Home, in front of a cupboard at p's height, in to p, gripper to g, lift, out, home.
    EeTrajectory fromFront(const Vector3d& p, double g0, double g1) const {
        const Vector3d front(0.40, p.y(), p.z()), lift(0, 0, 0.02);
        return test::worldMotion(
            scene, {key(home, g0, 0), key(front, g0, 3), key(p, g0, 1.5), key(p, g1, 0.8),
                    key(p + lift, g1, 0.5), key(front + lift, g1, 1.5), key(home, g1, 2.6)});
    }
};

TEST_F(ExecutionTest, ClosingAtTheGraspPointPicksTheObject) {
    const ExecutionTrace t = execute(scene, start, topDown({0.545, 0.27, 0.935}, 1, 0));
    ASSERT_TRUE(t.success) << t.failure;
    ASSERT_EQ(t.events.size(), 1U);
    EXPECT_EQ(t.events[0].kind, EventKind::Grasp);
    EXPECT_EQ(t.events[0].object, obj("tomato"));
    EXPECT_GT(t.events[0].time, 4.0);
    EXPECT_LT(t.events[0].time, 6.0);
    EXPECT_TRUE(holding(t.after, obj("tomato")));
    // The tomato came along: it ends under the tool at home.
    EXPECT_NEAR(
        (t.after.objects[obj("tomato")].pose.position - (home - Vector3d(0, 0, 0.035))).norm(), 0.0,
        1e-6);
    const std::string diff = diffText(scene, t.diff);
    EXPECT_NE(diff.find("+ holding(tomato)"), std::string::npos) << diff;
    EXPECT_NE(diff.find("- at(tomato, left of stove)"), std::string::npos) << diff;
    EXPECT_NE(diff.find("- hand-empty"), std::string::npos) << diff;
}

TEST_F(ExecutionTest, GraspToleranceIsTwoCentimetres) {
    EXPECT_TRUE(
        holding(execute(scene, start, topDown({0.545, 0.27, 0.950}, 1, 0)).after, obj("tomato")));
    const ExecutionTrace miss = execute(scene, start, topDown({0.545, 0.27, 0.960}, 1, 0));
    ASSERT_TRUE(miss.success) << miss.failure;
    ASSERT_EQ(miss.events.size(), 1U);
    EXPECT_EQ(miss.events[0].kind, EventKind::GraspMiss);
    EXPECT_NE(miss.events[0].text.find("nearest: tomato"), std::string::npos);
    EXPECT_TRUE(miss.after.handEmpty());
    EXPECT_TRUE(miss.diff.empty());
}

TEST_F(ExecutionTest, ClosingOnNothingIsAnEvent) {
    const ExecutionTrace t = execute(scene, start, topDown({0.42, 0.0, 1.1}, 1, 0));
    ASSERT_EQ(t.events.size(), 1U);
    EXPECT_EQ(t.events[0].kind, EventKind::GraspMiss);
    EXPECT_TRUE(t.success);
}

TEST_F(ExecutionTest, OpeningReleasesOntoTheSupportBelow) {
    holdAtHome("tomato");
    const ExecutionTrace t = execute(scene, start, topDown({0.60, 0.27, 0.955}, 0, 1));
    ASSERT_TRUE(t.success) << t.failure;
    ASSERT_EQ(t.events.size(), 1U);
    EXPECT_EQ(t.events[0].kind, EventKind::Release);
    EXPECT_EQ(t.events[0].other, "left of stove");
    EXPECT_TRUE(holds(t.after, Predicate::At, "tomato", "left of stove"));
    EXPECT_TRUE(t.after.handEmpty());
    EXPECT_NEAR(t.after.objects[obj("tomato")].pose.position.z(), 0.90, 1e-9);
}

TEST_F(ExecutionTest, OpeningAboveThePotDropsTheObjectIn) {
    holdAtHome("tomato");
    const ExecutionTrace t = execute(scene, start, topDown({0.62, 0.0, 1.115}, 0, 1, 0.08));
    ASSERT_TRUE(t.success) << t.failure;
    EXPECT_TRUE(holds(t.after, Predicate::In, "tomato", "pot"));
    EXPECT_FALSE(holds(t.after, Predicate::At, "tomato", "pot"));
    EXPECT_EQ(t.after.objects[obj("tomato")].status, ObjectStatus::InPot);
}

TEST_F(ExecutionTest, OpeningHighAboveTheCounterFails) {
    holdAtHome("tomato");
    const ExecutionTrace t =
        execute(scene, start, test::worldMotion(scene, {key(home, 0, 0), key(home, 1, 2)}, 40));
    EXPECT_FALSE(t.success);
    ASSERT_FALSE(t.events.empty());
    EXPECT_EQ(t.events.back().kind, EventKind::Fall);
    EXPECT_NE(t.failure.find("falls"), std::string::npos) << t.failure;
}

TEST_F(ExecutionTest, TiltingAPourableObjectOverThePotPours) {
    holdAtHome("oil bottle");
    const Eigen::Quaterniond q = scene.robot.home.orientation;
    const Eigen::Quaterniond tilted =
        Eigen::AngleAxisd(110.0 * M_PI / 180.0, Vector3d::UnitX()) * q;
    const Vector3d p(0.62, 0.103, 1.18);
    const ExecutionTrace t =
        execute(scene, start,
                test::worldMotion(scene, {key(home, 0, 0), key(p, 0, 3), key(p, 0, 1.5, tilted),
                                          key(p, 0, 1, tilted), key(p, 0, 1.5), key(home, 0, 3)}));
    ASSERT_TRUE(t.success) << t.failure;
    ASSERT_EQ(t.events.size(), 1U);
    EXPECT_EQ(t.events[0].kind, EventKind::Pour);
    EXPECT_TRUE(holds(t.after, Predicate::Poured, "oil bottle", "pot"));
    EXPECT_TRUE(holding(t.after, obj("oil bottle")));
    EXPECT_EQ(diffText(scene, t.diff), "+ poured(oil bottle, pot)\n");
}

TEST_F(ExecutionTest, TiltingAwayFromThePotSpillsAndDoesNotPour) {
    holdAtHome("oil bottle");
    const Eigen::Quaterniond tilted =
        Eigen::AngleAxisd(110.0 * M_PI / 180.0, Vector3d::UnitX()) * scene.robot.home.orientation;
    const ExecutionTrace t = execute(
        scene, start,
        test::worldMotion(scene, {key(home, 0, 0), key(home, 0, 2, tilted), key(home, 0, 2)}, 80));
    ASSERT_TRUE(t.success) << t.failure;
    ASSERT_EQ(t.events.size(), 1U);
    EXPECT_EQ(t.events[0].kind, EventKind::Spill);
    EXPECT_FALSE(poured(t.after, obj("oil bottle")));
}

TEST_F(ExecutionTest, GripperThroughAFixtureFailsAtThatStep) {
    const ExecutionTrace t = execute(
        scene, start, test::worldMotion(scene, {key(home, 1, 0), key({0.62, 0.0, 1.0}, 1, 3)}, 60));
    EXPECT_FALSE(t.success);
    ASSERT_EQ(t.events.size(), 1U);
    EXPECT_EQ(t.events[0].kind, EventKind::Collision);
    EXPECT_EQ(t.events[0].other, "pot");
    EXPECT_GT(t.failedStep, 0);
    EXPECT_LT(t.failedStep, 59);
    EXPECT_NE(t.failure.find("gripper collides with pot"), std::string::npos) << t.failure;
}

TEST_F(ExecutionTest, HeldObjectMayPressLightlyOnItsSupport) {
    const Vector3d g(0.545, 0.27, 0.935), up(0, 0, 0.15);
    auto pressing = [&](double depth) {
        const Vector3d down = g - Vector3d(0, 0, depth);
        return test::worldMotion(
            scene, {key(home, 1, 0), key(g + up, 1, 3), key(g, 1, 1.5), key(g, 0, 0.8),
                    key(down, 0, 0.5), key(g + up, 0, 1.5), key(home, 0, 2.7)});
    };
    const ExecutionTrace light = execute(scene, start, pressing(0.003));
    EXPECT_TRUE(light.success) << light.failure;
    const ExecutionTrace hard = execute(scene, start, pressing(0.012));
    EXPECT_FALSE(hard.success);
    EXPECT_NE(hard.failure.find("held tomato collides with counter"), std::string::npos)
        << hard.failure;
}

TEST_F(ExecutionTest, HeldObjectThroughAFixtureFails) {
    holdAtHome("oil bottle");
    const ExecutionTrace t =
        execute(scene, start,
                test::worldMotion(scene, {key(home, 0, 0), key({0.62, 0.0, 1.10}, 0, 3)}, 60));
    EXPECT_FALSE(t.success);
    ASSERT_FALSE(t.events.empty());
    EXPECT_EQ(t.events.back().kind, EventKind::Collision);
    EXPECT_NE(t.failure.find("held oil bottle collides with pot"), std::string::npos) << t.failure;
    EXPECT_TRUE(holding(t.after, obj("oil bottle")));
}

TEST_F(ExecutionTest, BackObjectCollidesUntilTheFrontOneIsMoved) {
    const EeTrajectory pickBack = fromFront({0.71, 0.56, 1.01}, 1, 0);
    const ExecutionTrace blockedRun = execute(scene, start, pickBack);
    EXPECT_FALSE(blockedRun.success);
    ASSERT_FALSE(blockedRun.events.empty());
    EXPECT_EQ(blockedRun.events.back().kind, EventKind::Collision);
    EXPECT_EQ(blockedRun.events.back().other, "salt");

    // Move the salt: pick it from the front slot, set it down on the counter.
    const ExecutionTrace pickSalt = execute(scene, start, fromFront({0.58, 0.56, 0.98}, 1, 0));
    ASSERT_TRUE(pickSalt.success) << pickSalt.failure;
    ASSERT_TRUE(holding(pickSalt.after, obj("salt")));
    const ExecutionTrace putSalt =
        execute(scene, pickSalt.after, topDown({0.35, 0.25, 0.98}, 0, 1));
    ASSERT_TRUE(putSalt.success) << putSalt.failure;
    EXPECT_EQ(regionOf(scene, putSalt.after, obj("salt")), -1);
    EXPECT_FALSE(blocked(scene, putSalt.after, obj("oil bottle")));

    const ExecutionTrace pickOil = execute(scene, putSalt.after, pickBack);
    ASSERT_TRUE(pickOil.success) << pickOil.failure;
    EXPECT_TRUE(holding(pickOil.after, obj("oil bottle")));
}

TEST_F(ExecutionTest, StepByStepExposesTheStateAfterEachSample) {
    CollisionWorld world(scene);
    const EeTrajectory traj = topDown({0.545, 0.27, 0.935}, 1, 0);
    Execution run(scene, world, start);
    bool sawHeld = false;
    for (const EeSample& s : traj.samples) {
        ASSERT_TRUE(run.step(s));
        sawHeld = sawHeld || holding(run.state(), obj("tomato"));
    }
    EXPECT_TRUE(sawHeld);
    EXPECT_TRUE(run.finish().success);
}

TEST_F(ExecutionTest, TraceTextNamesEventsAndChange) {
    const ExecutionTrace t = execute(scene, start, topDown({0.545, 0.27, 0.935}, 1, 0));
    const std::string text = traceText(scene, t);
    EXPECT_NE(text.find("grasp: grasp tomato from left of stove"), std::string::npos) << text;
    EXPECT_NE(text.find("result: success"), std::string::npos) << text;
    EXPECT_NE(text.find("+ holding(tomato)"), std::string::npos) << text;
}

TEST_F(ExecutionTest, CollisionsCanBeSwitchedOff) {
    ExecutionOptions o;
    o.checkCollisions = false;
    const ExecutionTrace t =
        execute(scene, start,
                test::worldMotion(scene, {key(home, 1, 0), key({0.62, 0.0, 1.0}, 1, 3)}, 60), o);
    EXPECT_TRUE(t.success);
}

}  // namespace
}  // namespace sb
