// Tests of variations: objects moved inside their regions with the keys relative to them, noise,
// only runs with the authored effect kept, reasons for the rest.
#include "core/sim/variations.h"

#include <gtest/gtest.h>

#include "core/util/diagnostic.h"
#include "sim_test_util.h"

namespace sb {
namespace {

class VariationsTest : public ::testing::Test {
protected:
    const KitchenScene& scene = test::kitchen();
    AuthoredDemo demo = loadKeyframes(
        std::filesystem::path(SKILLBENCH_TEST_DATA) / "keyframes" / "pick_salt.json", scene);
    CollisionWorld world{scene};
};

TEST_F(VariationsTest, MovedObjectsCarryTheirKeysAndEveryKeptOneHasTheEffect) {
    const AuthoredRun run = runAuthored(scene, world, demo);
    ASSERT_TRUE(run.trace.success) << run.trace.failure;
    VariationOptions options;
    options.count = 12;
    options.tries = 200;
    int calls = 0;
    const VariationReport report =
        makeVariations(scene, demo, run.trace, options, [&](int, int) { ++calls; });
    ASSERT_EQ(report.kept.size(), 12U) << report.summary();
    EXPECT_EQ(calls, report.tries);
    EXPECT_EQ(report.moved, std::vector<std::string>{"salt"});
    const int salt = scene.findObject("salt");
    const Region& cupboard = scene.regions[scene.findRegion("left cupboard")];
    double spread = 0.0;
    for (const SceneDemo& v : report.kept) {
        const WorldState start = initialState(v.scene);
        const Eigen::Vector3d at = start.objects[salt].pose.position;
        EXPECT_TRUE(cupboard.containsXy(at.head<2>())) << at.transpose();
        spread = std::max(spread, (at - initialState(scene).objects[salt].pose.position).norm());
        // The grasp key went with the salt: the motion closes at its grasp point.
        const EeTrajectory& t = v.trajectory;
        const auto closes = std::find_if(t.samples.begin(), t.samples.end(),
                                         [](const EeSample& s) { return s.gripper < 0.5; });
        ASSERT_NE(closes, t.samples.end());
        const Eigen::Vector3d tcp = v.scene.baseToWorld() * closes->position;
        EXPECT_LT((tcp - (at + scene.objects[salt].grasp)).norm(), 0.01);
        // Replayed from its own scene, it picks the salt.
        CollisionWorld own(v.scene);
        const ExecutionTrace again = execute(v.scene, own, start, t);
        EXPECT_TRUE(again.success) << again.failure;
        EXPECT_EQ(again.after.held, salt);
    }
    EXPECT_GT(spread, 0.01);
    EXPECT_EQ(report.tries, 12 + [&] {
        int n = 0;
        for (const auto& [why, count] : report.rejected) n += count;
        return n;
    }());
}

TEST_F(VariationsTest, ASeedGivesTheSameVariations) {
    const AuthoredRun run = runAuthored(scene, world, demo);
    VariationOptions options;
    options.count = 3;
    options.noise = 0.001;
    const VariationReport a = makeVariations(scene, demo, run.trace, options);
    const VariationReport b = makeVariations(scene, demo, run.trace, options);
    ASSERT_EQ(a.kept.size(), b.kept.size());
    for (std::size_t i = 0; i < a.kept.size(); ++i) {
        EXPECT_EQ(trajectoryCsv(a.kept[i].trajectory), trajectoryCsv(b.kept[i].trajectory));
    }
}

TEST_F(VariationsTest, NothingKeptSaysWhyAndNothingToVaryIsAnError) {
    const AuthoredRun run = runAuthored(scene, world, demo);
    VariationOptions options;
    options.count = 5;
    options.tries = 8;
    options.noise = 0.05;  // 5 cm of tremor on every sample: the shelf and the walls get hit
    const VariationReport report = makeVariations(scene, demo, run.trace, options);
    EXPECT_TRUE(report.kept.empty()) << report.summary();
    EXPECT_EQ(report.tries, 8);
    EXPECT_EQ(report.summary().rfind("kept 0 of 8 tries; rejected: ", 0), 0U) << report.summary();

    AuthoredDemo still = demo;
    for (Keyframe& k : still.keys) {
        if (k.object.empty()) continue;
        const int o = scene.findObject(k.object);
        k.position += initialState(scene).objects[o].pose.position;
        k.object.clear();
    }
    EXPECT_THROW(makeVariations(scene, still, run.trace, {}), Error);
    ExecutionTrace failed = run.trace;
    failed.success = false;
    EXPECT_THROW(makeVariations(scene, demo, failed, {}), Error);
}

TEST_F(VariationsTest, AStopRequestEndsEarly) {
    const AuthoredRun run = runAuthored(scene, world, demo);
    std::stop_source stop;
    VariationOptions options;
    options.count = 50;
    const VariationReport report = makeVariations(
        scene, demo, run.trace, options,
        [&](int tries, int) {
            if (tries == 3) stop.request_stop();
        },
        stop.get_token());
    EXPECT_TRUE(report.stopped);
    EXPECT_EQ(report.tries, 3);
}

}  // namespace
}  // namespace sb
