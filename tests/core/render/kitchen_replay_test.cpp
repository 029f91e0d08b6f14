// Tests of the kitchen replay: sample lookup, the grasped object following the gripper, paths.
#include "core/render/kitchen_replay.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/sim/demonstrator.h"

namespace sb {
namespace {

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

const Drawable* find(const SceneDescription& d, const std::string& id) {
    const auto it = std::find_if(d.drawables.begin(), d.drawables.end(),
                                 [&](const Drawable& x) { return x.id == id; });
    return it == d.drawables.end() ? nullptr : &*it;
}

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
    // The held object keeps its offset to the palm from the grasp on.
    const Drawable* palm = find(last, "gripper/palm");
    ASSERT_NE(palm, nullptr);
    const Drawable* palmEarlier = find(replay.describe(0.9), "gripper/palm");
    const Drawable* objectEarlier = find(replay.describe(0.9), id);
    ASSERT_TRUE(palmEarlier && objectEarlier);
    EXPECT_TRUE((palm->pose.inverse() * after->pose)
                    .isApprox(palmEarlier->pose.inverse() * objectEarlier->pose, 1e-9));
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
}

}  // namespace
}  // namespace sb
