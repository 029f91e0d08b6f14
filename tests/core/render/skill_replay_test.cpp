// Tests of a discovered skill's replay: its decoded mean played over the members' mean duration,
// the members drawn beside it, and the reasons a skill cannot be replayed.
#include "core/render/skill_replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "core/data/channel_selection.h"
#include "core/data/importer.h"
#include "core/sim/demonstrator.h"
#include "core/util/diagnostic.h"
#include "tests/core/render/render_fixtures.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

using test::kitchen;

// The message of the sb::Error `f` throws; empty when it throws none.
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

// Two demos of each of the kitchen's ten skills, as the importer reads them.
const Dataset& kitchenData() {
    static const Dataset data = [] {
        test::TempDir dir;
        writeKitchenDataset(dir.path(), 2, 1);
        return importDataset(dir.path()).dataset;
    }();
    return data;
}

// A skill of the first two demos whose decoded mean is the first one's samples, with a
// positional sigma of length 0.05 m (0.03 in x, 0.04 in y).
DiscoveredSkill skillOfFirstTwo(const Dataset& data) {
    DiscoveredSkill skill;
    skill.members = {data.demos[0].id, data.demos[1].id};
    skill.decoded.times = data.demos[0].time;
    skill.decoded.mean = data.demos[0].values;
    skill.decoded.sigma = Eigen::MatrixXd::Zero(data.demos[0].samples(), data.channelCount());
    const auto column = [&](const char* name) {
        return std::find(data.channels.begin(), data.channels.end(), name) - data.channels.begin();
    };
    skill.decoded.sigma.col(column("x")).setConstant(0.03);
    skill.decoded.sigma.col(column("y")).setConstant(0.04);
    return skill;
}

const Tube* findTube(const SceneDescription& d, const std::string& id) {
    const auto it =
        std::find_if(d.tubes.begin(), d.tubes.end(), [&](const Tube& t) { return t.id == id; });
    return it == d.tubes.end() ? nullptr : &*it;
}

TEST(SkillReplay, PlaysTheMeanOverTheMembersMeanDuration) {
    const Dataset& data = kitchenData();
    const DiscoveredSkill skill = skillOfFirstTwo(data);
    const auto replay = skillReplay(kitchen(), data, skill, data.channels);
    ASSERT_NE(replay, nullptr);
    EXPECT_EQ(replay->samples(), static_cast<size_t>(skill.decoded.times.size()));
    EXPECT_NEAR(replay->duration(), (data.demos[0].duration + data.demos[1].duration) / 2, 1e-9);

    const SceneDescription scene = replay->describe(0.5);
    const auto demoLines =
        std::count_if(scene.polylines.begin(), scene.polylines.end(),
                      [](const Polyline& p) { return p.id.starts_with("demo/"); });
    EXPECT_EQ(demoLines, 2) << "one line per member demo";
    const Tube* mean = findTube(scene, "mean");
    const Tube* sigma = findTube(scene, "sigma");
    ASSERT_TRUE(mean && sigma);
    EXPECT_EQ(mean->points.size(), replay->samples());
    ASSERT_EQ(sigma->radii.size(), replay->samples());
    for (double r : sigma->radii) EXPECT_NEAR(r, 0.05, 1e-12);
}

TEST(SkillReplay, MembersMissingFromTheDataAreLeftOut) {
    const Dataset& data = kitchenData();
    DiscoveredSkill skill = skillOfFirstTwo(data);
    skill.members.push_back("not-in-the-data");
    const auto replay = skillReplay(kitchen(), data, skill, data.channels);
    ASSERT_NE(replay, nullptr);
    const SceneDescription scene = replay->describe(0.0);
    EXPECT_EQ(std::count_if(scene.polylines.begin(), scene.polylines.end(),
                            [](const Polyline& p) { return p.id.starts_with("demo/"); }),
              2);
    EXPECT_NEAR(replay->duration(), (data.demos[0].duration + data.demos[1].duration) / 2, 1e-9);
}

// A skill whose decoded mean is its first member demo, over the channels of `narrowed`.
DiscoveredSkill firstDemoAsSkill(const Dataset& narrowed) {
    DiscoveredSkill skill;
    skill.members = {narrowed.demos[0].id};
    skill.decoded.times = narrowed.demos[0].time;
    skill.decoded.mean = narrowed.demos[0].values;
    skill.decoded.sigma =
        Eigen::MatrixXd::Zero(narrowed.demos[0].samples(), narrowed.channelCount());
    return skill;
}

TEST(SkillReplay, WithoutThePositionTheReasonIsNamed) {
    const Dataset narrowed = selectChannels(kitchenData(), {"y", "z", "gripper"});
    const DiscoveredSkill skill = firstDemoAsSkill(narrowed);
    const std::string why =
        errorOf([&] { skillReplay(kitchen(), narrowed, skill, narrowed.channels); });
    EXPECT_NE(why.find("no position channels"), std::string::npos) << why;
    EXPECT_NE(why.find("--position"), std::string::npos) << why;
}

// A log without orientation still replays (with the fixed orientation: offline_labeler_test).
TEST(SkillReplay, APositionOnlyDatasetReplays) {
    const Dataset narrowed = selectChannels(kitchenData(), {"x", "y", "z", "gripper"});
    const DiscoveredSkill skill = firstDemoAsSkill(narrowed);
    const auto replay = skillReplay(kitchen(), narrowed, skill, narrowed.channels);
    ASSERT_NE(replay, nullptr);
    EXPECT_EQ(replay->samples(), std::size_t(narrowed.demos[0].samples()));
}

TEST(SkillReplay, WithoutADecodedTrajectoryTheReasonIsNamed) {
    const Dataset& data = kitchenData();
    DiscoveredSkill skill;
    skill.members = {data.demos[0].id};
    EXPECT_EQ(errorOf([&] { skillReplay(kitchen(), data, skill, data.channels); }),
              "the skill has no decoded trajectory");
}

// A place demo (gripper closed at the start, open at the end) replayed as a skill: the arm
// starts holding an object and lets go of it, so the replay shows the place, not an empty hand.
TEST(SkillReplay, APlaceStartsWithAnObjectInHandAndLetsGo) {
    const Dataset& data = kitchenData();
    const auto gripper =
        std::find(data.channels.begin(), data.channels.end(), "gripper") - data.channels.begin();
    int placed = 0;
    for (const Demonstration& demo : data.demos) {
        const auto g = demo.values.col(gripper);
        if (!(g(0) < 0.5 && g(g.size() - 1) > 0.5)) continue;
        DiscoveredSkill skill;
        skill.members = {demo.id};
        skill.decoded.times = demo.time;
        skill.decoded.mean = demo.values;
        skill.decoded.sigma = Eigen::MatrixXd::Zero(demo.samples(), data.channelCount());
        const auto replay = skillReplay(kitchen(), data, skill, data.channels);
        ASSERT_NE(replay, nullptr);
        EXPECT_FALSE(replay->stateAt(0).handEmpty()) << demo.id;
        EXPECT_TRUE(replay->stateAt(replay->samples() - 1).handEmpty()) << demo.id;
        ++placed;
    }
    EXPECT_EQ(placed, 2 * 5);  // two demos of each of the five place skills
}

}  // namespace
}  // namespace sb
