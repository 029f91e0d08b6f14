// Tests of the kitchen replay: sample lookup, the grasped object following the gripper, paths.
#include "core/render/kitchen_replay.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/render/robot_visuals.h"
#include "core/sim/demonstrator.h"
#include "tests/core/render/render_fixtures.h"

namespace sb {
namespace {

using test::find;
using test::kitchen;

GeneratedDemo pickDemo() {
    const KitchenScene& scene = kitchen();
    const auto skill = parseSkillLabel(scene, "pick(left of stove)");
    EXPECT_TRUE(skill.has_value());
    return generateDemo(scene, *skill, 7);
}

TEST(KitchenReplay, SampleAtMapsNormalizedTimeToTheNearestSample) {
    EeTrajectory t;
    for (double time : {0.0, 1.0, 2.0, 4.0}) {
        EeSample s;
        s.t = time;
        s.position = Eigen::Vector3d(0.3, 0.0, 0.5);
        t.samples.push_back(s);
    }
    const KitchenReplay replay(kitchen(), initialState(kitchen()), t);
    EXPECT_EQ(replay.samples(), 4U);
    EXPECT_DOUBLE_EQ(replay.duration(), 4.0);
    EXPECT_EQ(replay.sampleAt(-1.0), 0U);
    EXPECT_EQ(replay.sampleAt(0.0), 0U);
    EXPECT_EQ(replay.sampleAt(0.26), 1U);  // t = 1.04
    EXPECT_EQ(replay.sampleAt(0.6), 2U);   // t = 2.4
    EXPECT_EQ(replay.sampleAt(0.8), 3U);   // t = 3.2, nearer 4 than 2
    EXPECT_EQ(replay.sampleAt(2.0), 3U);
    EXPECT_TRUE(replay.segmentStarts().empty());
    EXPECT_EQ(replay.segmentAt(0.5), -1);

    // Two steps, the second from sample 2 (t = 2 of 4): its mark at 0.5, and it plays from there.
    const KitchenReplay steps(kitchen(), initialState(kitchen()), t, {}, nullptr, {0, 2});
    EXPECT_EQ(steps.segmentStarts(), (std::vector<double>{0.0, 0.5}));
    EXPECT_EQ(steps.segmentAt(0.0), 0);
    EXPECT_EQ(steps.segmentAt(0.3), 0);  // sample 1
    EXPECT_EQ(steps.segmentAt(0.5), 1);
    EXPECT_EQ(steps.segmentAt(1.0), 1);
}

TEST(KitchenReplay, PickedObjectRidesWithTheGripper) {
    const GeneratedDemo demo = pickDemo();
    const KitchenReplay replay(kitchen(), demo.start, demo.trajectory);
    ASSERT_EQ(replay.samples(), demo.trajectory.size());
    const std::string id = "object/" + kitchen().objects[demo.object].name;

    const SceneDescription first = replay.describe(0.0), last = replay.describe(1.0);
    const Drawable* before = find(first, id);
    const Drawable* after = find(last, id);
    ASSERT_TRUE(before && after);
    EXPECT_GT(after->pose.translation().z(), before->pose.translation().z() + 0.05)
        << "a picked object ends lifted";
    EXPECT_EQ(replay.stateAt(replay.samples() - 1).held, demo.object);
    // The held object keeps its offset to the robot's palm from the grasp on (up to IK error).
    const Drawable* palm = find(last, "robot/gripper_palm/0");
    ASSERT_NE(palm, nullptr);
    const SceneDescription earlier = replay.describe(0.9);
    const Drawable* palmEarlier = find(earlier, "robot/gripper_palm/0");
    const Drawable* objectEarlier = find(earlier, id);
    ASSERT_TRUE(palmEarlier && objectEarlier);
    EXPECT_LT(((palm->pose.inverse() * after->pose).translation() -
               (palmEarlier->pose.inverse() * objectEarlier->pose).translation())
                  .norm(),
              1e-3);
}

// the bundled UR10 is drawn in the replay, posed by IK of the played trajectory.
TEST(KitchenReplay, Ur10FollowsAGeneratedDemoWithinAMillimetre) {
    const GeneratedDemo demo = pickDemo();
    const KitchenReplay replay(kitchen(), demo.start, demo.trajectory);
    ASSERT_TRUE(replay.hasRobot());
    EXPECT_TRUE(replay.unreachableSamples().empty());
    const RobotModel robot = loadUrdf(defaultRobotPath());
    const auto tcp = static_cast<std::size_t>(robot.findLink("tcp"));
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const std::size_t i = replay.sampleAt(t);
        const EeSample& s = demo.trajectory.samples[i];
        const Eigen::Isometry3d tool = robotLinkFrames(robot, replay.jointsAt(i))[tcp];
        EXPECT_LT((tool.translation() - s.position).norm(), 1e-3) << "t = " << t;
        EXPECT_LT(Eigen::Quaterniond(tool.linear()).angularDistance(s.orientation.normalized()),
                  1e-2)
            << "t = " << t;
        const SceneDescription d = replay.describe(t);
        EXPECT_NE(find(d, "robot/base_link/0"), nullptr);
        EXPECT_NE(find(d, "robot/left_finger/0"), nullptr);
        EXPECT_EQ(find(d, "gripper/palm"), nullptr) << "the arm's own gripper is drawn";
    }
    // The fingers open with the gripper channel: wider apart at an open sample than a closed.
    const auto& samples = demo.trajectory.samples;
    const auto open =
        std::max_element(samples.begin(), samples.end(),
                         [](const auto& a, const auto& b) { return a.gripper < b.gripper; });
    const auto closed =
        std::min_element(samples.begin(), samples.end(),
                         [](const auto& a, const auto& b) { return a.gripper < b.gripper; });
    ASSERT_GT(open->gripper, closed->gripper);
    const auto finger = [&](const EeSample& s) {
        return replay.jointsAt(static_cast<std::size_t>(&s - samples.data()))
            .at("left_finger_joint");
    };
    EXPECT_GT(finger(*open), finger(*closed));
}

TEST(KitchenReplay, UnreachableSampleKeepsTheLastPoseAndShowsTheTarget) {
    const GeneratedDemo demo = pickDemo();
    EeTrajectory t;
    for (std::size_t i = 0; i < 4; ++i) t.samples.push_back(demo.trajectory.samples[i * 10]);
    t.samples[2].position = Eigen::Vector3d(5.0, 0.0, 0.0);  // far beyond the UR10's reach
    const KitchenReplay replay(kitchen(), demo.start, t);
    ASSERT_TRUE(replay.hasRobot());
    EXPECT_EQ(replay.unreachableSamples(), std::vector<int>{2});
    EXPECT_EQ(replay.jointsAt(2), replay.jointsAt(1));
    EXPECT_NE(replay.jointsAt(3), replay.jointsAt(1));
    const double at2 = (t.samples[2].t - t.samples[0].t) / (t.samples[3].t - t.samples[0].t);
    const SceneDescription d = replay.describe(at2);
    const Drawable* marker = find(d, "gripper/palm");
    ASSERT_NE(marker, nullptr) << "the target is shown where the arm cannot go";
    EXPECT_GT(marker->pose.translation().x() - kitchen().baseToWorld().translation().x(), 4.0);
    EXPECT_NE(find(d, "robot/base_link/0"), nullptr);
    EXPECT_EQ(find(replay.describe(0.0), "gripper/palm"), nullptr);
}

TEST(KitchenReplay, DescribesDemosThinAndTheMeanWithItsSigmaBand) {
    const GeneratedDemo demo = pickDemo();
    ReplayPaths paths;
    paths.demos = {demo.trajectory, demo.trajectory};
    paths.mean = demo.trajectory;
    paths.sigma.assign(demo.trajectory.size(), 0.01);
    const KitchenReplay replay(kitchen(), demo.start, demo.trajectory, paths);
    const SceneDescription d = replay.describe(0.5);
    ASSERT_EQ(d.polylines.size(), 2U);
    EXPECT_EQ(d.polylines[0].points.size(), demo.trajectory.size());
    ASSERT_EQ(d.tubes.size(), 2U);
    EXPECT_EQ(d.tubes[0].id, "mean");
    EXPECT_EQ(d.tubes[1].id, "sigma");
    EXPECT_DOUBLE_EQ(d.tubes[1].radii[3], 0.01);
    EXPECT_LT(d.tubes[1].color[3], 1.0F);
    paths.sigma.resize(3);  // does not match the mean: no band
    EXPECT_EQ(KitchenReplay(kitchen(), demo.start, demo.trajectory, paths).describe(0).tubes.size(),
              1U);
}

TEST(KitchenReplay, EmptyTrajectoryStillShowsTheKitchen) {
    const KitchenReplay replay(kitchen(), initialState(kitchen()), EeTrajectory{});
    const SceneDescription d = replay.describe(0.5);
    EXPECT_NE(find(d, "fixture/counter"), nullptr);
    EXPECT_EQ(find(d, "gripper/palm"), nullptr);
    EXPECT_NE(find(d, "robot/base_link/0"), nullptr) << "the arm stands at home";
}

}  // namespace
}  // namespace sb
