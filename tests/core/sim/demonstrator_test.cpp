// Tests of the scripted demonstrator: skills, determinism, shape of the demos, files written,
// and the intended effect of every demo over all skills and 50 seeds.
#include "core/sim/demonstrator.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/data/ground_truth.h"
#include "core/data/importer.h"
#include "core/util/text_file.h"
#include "core/sim/execution.h"
#include "sim_test_util.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& tag) {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    return fs::temp_directory_path() / ("sb_sim_" + tag + "_" + std::to_string(stamp));
}

class DemonstratorTest : public ::testing::Test {
protected:
    const KitchenScene& scene = test::kitchen();
    const std::vector<SkillSpec> skills = kitchenSkills(scene);
};

TEST_F(DemonstratorTest, TheTenSkillsOfThePaper) {
    std::vector<std::string> labels;
    for (const SkillSpec& s : skills) labels.push_back(skillLabel(scene, s));
    const std::vector<std::string> expected = {"pick(left cupboard)",
                                               "pick(right cupboard)",
                                               "pick(left of stove)",
                                               "pick(right of stove)",
                                               "place(left cupboard)",
                                               "place(right cupboard)",
                                               "place(left of stove)",
                                               "place(right of stove)",
                                               "pour(pot)",
                                               "place(pot)"};
    EXPECT_EQ(labels, expected);
    for (const SkillSpec& s : skills) {
        const auto parsed = parseSkillLabel(scene, skillLabel(scene, s));
        ASSERT_TRUE(parsed.has_value());
        EXPECT_EQ(*parsed, s);
    }
    EXPECT_FALSE(parseSkillLabel(scene, "pick(pot)"));
    EXPECT_FALSE(parseSkillLabel(scene, "pour(left cupboard)"));
    EXPECT_FALSE(parseSkillLabel(scene, "throw(pot)"));
    EXPECT_FALSE(parseSkillLabel(scene, "pick(garden)"));
}

TEST_F(DemonstratorTest, DemosRunHomeToHomeAtAFixedRate) {
    const Eigen::Isometry3d toBase = scene.baseToWorld().inverse();
    const Eigen::Vector3d home = toBase * scene.robot.home.position;
    for (const GeneratedDemo& d : generateDemos(scene, skills, 2, 7)) {
        const auto& s = d.trajectory.samples;
        ASSERT_EQ(s.size(), 200U) << d.label;
        EXPECT_NEAR(s.front().t, 0.0, 1e-12);
        EXPECT_NEAR(s[1].t - s[0].t, 0.05, 1e-12);
        EXPECT_NEAR(s.back().t, 9.95, 1e-9);
        EXPECT_LT((s.front().position - home).norm(), 1e-9) << d.label;
        EXPECT_LT((s.back().position - home).norm(), 1e-9) << d.label;
        const bool pick = d.skill.action == SkillAction::Pick;
        const bool pour = d.skill.action == SkillAction::Pour;
        EXPECT_EQ(s.front().gripper, pick ? 1.0 : 0.0) << d.label;
        EXPECT_EQ(s.back().gripper, pick || pour ? 0.0 : 1.0) << d.label;
        // Smooth: no jump between samples larger than 3 cm (at 20 Hz).
        for (std::size_t i = 1; i < s.size(); ++i) {
            EXPECT_LT((s[i].position - s[i - 1].position).norm(), 0.03) << d.label << " " << i;
            EXPECT_GT(s[i].orientation.dot(s[i - 1].orientation), 0.99) << d.label << " " << i;
        }
    }
}

TEST_F(DemonstratorTest, EveryPositionStaysWellInsideTheRobotsReach) {
    for (const GeneratedDemo& d : generateDemos(scene, skills, 5, 3)) {
        for (const EeSample& s : d.trajectory.samples) {
            EXPECT_LT(s.position.norm(), 1.0) << d.label;
            EXPECT_GT(s.position.z(), 0.0) << d.label;               // never below the base
            EXPECT_GT(s.position.head<2>().norm(), 0.3) << d.label;  // clear of the base column
        }
    }
}

TEST_F(DemonstratorTest, SameSeedSameDemosOtherSeedOtherDemos) {
    const auto a = generateDemos(scene, skills, 3, 11);
    const auto b = generateDemos(scene, skills, 3, 11);
    const auto c = generateDemos(scene, skills, 3, 12);
    ASSERT_EQ(a.size(), 30U);
    int differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(trajectoryCsv(a[i].trajectory), trajectoryCsv(b[i].trajectory));
        differ += trajectoryCsv(a[i].trajectory) != trajectoryCsv(c[i].trajectory);
    }
    EXPECT_EQ(differ, 30);
    // Asking for one skill alone gives that skill's demos unchanged.
    const auto only = generateDemos(scene, {skills[4]}, 3, 11);
    EXPECT_EQ(trajectoryCsv(only[1].trajectory), trajectoryCsv(a[4 * 3 + 1].trajectory));
}

TEST_F(DemonstratorTest, DemosOfOneSkillVaryInsideTheRegion) {
    const auto demos = generateDemos(scene, {skills[0]}, 20, 5);
    const Region& r = scene.regions[skills[0].region];
    double minX = 1e9, maxX = -1e9;
    for (const GeneratedDemo& d : demos) {
        EXPECT_TRUE(r.containsXy(d.target.head<2>()));
        minX = std::min(minX, d.target.x());
        maxX = std::max(maxX, d.target.x());
    }
    EXPECT_GT(maxX - minX, 0.5 * r.demoSize.x());
}

TEST_F(DemonstratorTest, NoiseIsOptionalAndSeeded) {
    DemoOptions noisy;
    noisy.noise = 0.002;
    const GeneratedDemo clean = generateDemo(scene, skills[2], 9);
    const GeneratedDemo a = generateDemo(scene, skills[2], 9, noisy);
    const GeneratedDemo b = generateDemo(scene, skills[2], 9, noisy);
    EXPECT_EQ(trajectoryCsv(a.trajectory), trajectoryCsv(b.trajectory));
    double sq = 0.0;
    for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
        sq +=
            (a.trajectory.samples[i].position - clean.trajectory.samples[i].position).squaredNorm();
    }
    const double sigma = std::sqrt(sq / (3.0 * a.trajectory.size()));
    EXPECT_NEAR(sigma, 0.002, 0.0005);
}

TEST_F(DemonstratorTest, WritesShuffledFilesAndLabels) {
    const fs::path dir = tempDir("write");
    const auto demos = generateDemos(scene, skills, 2, 21);
    const auto ids = writeDemoDataset(dir, scene, demos, 21);
    ASSERT_EQ(ids.size(), 20U);
    const nlohmann::json labels = nlohmann::json::parse(readWholeFile(dir / "labels.json"));
    EXPECT_EQ(labels.size(), 20U);
    bool shuffled = false;
    for (std::size_t i = 0; i < demos.size(); ++i) {
        EXPECT_TRUE(fs::exists(dir / (ids[i] + ".csv")));
        EXPECT_EQ(labels.at(ids[i]), demos[i].label);
        shuffled =
            shuffled || ids[i] != "demo_" + std::string(i < 10 ? "00" : "0") + std::to_string(i);
        const EeTrajectory back = loadTrajectoryCsv(dir / (ids[i] + ".csv"));
        ASSERT_EQ(back.size(), demos[i].trajectory.size());
        EXPECT_NEAR((back.samples[77].position - demos[i].trajectory.samples[77].position).norm(),
                    0.0, 1e-8);
    }
    EXPECT_TRUE(shuffled);
    EXPECT_TRUE(fs::exists(dir / "demo_000.csv"));
    EXPECT_TRUE(fs::exists(dir / "demo_019.csv"));
    // Same seed, same files.
    const fs::path again = tempDir("again");
    writeDemoDataset(again, scene, generateDemos(scene, skills, 2, 21), 21);
    for (const auto& id : ids) {
        EXPECT_EQ(readWholeFile(dir / (id + ".csv")), readWholeFile(again / (id + ".csv")));
    }
    EXPECT_EQ(readWholeFile(dir / "labels.json"), readWholeFile(again / "labels.json"));
    fs::remove_all(dir);
    fs::remove_all(again);
}

// A demo replays from the scene written beside it to the effect its label names, as `simulate`
// replays it: ten skills, five seeds.
TEST_F(DemonstratorTest, EveryDemoReplaysToItsEffectFromItsOwnScene) {
    const fs::path dir = tempDir("sidecar");
    int checked = 0;
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
        const fs::path out = dir / std::to_string(seed);
        writeDemoDataset(out, scene, generateDemos(scene, skills, 1, seed), seed);
        const GroundTruth truth = loadGroundTruth(out / "labels.json");
        for (const auto& [id, label] : truth.skillOf) {
            const fs::path csv = out / (id + ".csv");
            ASSERT_TRUE(fs::exists(demoScenePath(csv))) << csv;
            const KitchenScene own = loadScene(demoScenePath(csv));
            ExecutionTrace t = execute(own, initialState(own), loadTrajectoryCsv(csv));
            requireEffect(own, *parseSkillLabel(own, label), t);
            EXPECT_TRUE(t.success) << label << " seed " << seed << ": " << t.failure;
            ++checked;
        }
        // The scenes beside the demos are not demos themselves.
        EXPECT_EQ(importDataset(out).dataset.demos.size(), skills.size());
    }
    EXPECT_EQ(checked, 50);
    fs::remove_all(dir);
}

TEST_F(DemonstratorTest, ATraceWithoutTheLabeledEffectIsNoSuccess) {
    // A pick run where its object does not stand: the gripper closes on nothing, the run itself
    // has no failure, the label's effect is missing.
    const GeneratedDemo pick = generateDemo(scene, skills[3], 1);
    WorldState empty = pick.start;
    empty.objects[pick.object].status = ObjectStatus::Absent;
    ExecutionTrace t = execute(scene, empty, pick.trajectory);
    ASSERT_TRUE(t.success) << t.failure;
    requireEffect(scene, pick.skill, t);
    EXPECT_FALSE(t.success);
    EXPECT_NE(t.failure.find("pick(right of stove) did not happen: holding(an object) does not "
                             "hold"),
              std::string::npos)
        << t.failure;
    // From its own world it has the effect.
    t = execute(scene, pick.start, pick.trajectory);
    requireEffect(scene, pick.skill, t);
    EXPECT_TRUE(t.success) << t.failure;
    // A place labeled as a pour lacks poured(...).
    const GeneratedDemo place = generateDemo(scene, skills[9], 1);
    t = execute(scene, place.start, place.trajectory);
    requireEffect(scene, skills[8], t);
    EXPECT_NE(t.failure.find("holding(" + scene.objects[place.object].name + ")"),
              std::string::npos)
        << t.failure;
}

// The effect a skill must have on the world it ran in.
::testing::AssertionResult achieved(const KitchenScene& scene, const GeneratedDemo& d,
                                    const ExecutionTrace& t) {
    if (!t.success) return ::testing::AssertionFailure() << t.failure;
    const SymbolicState after = symbolicState(scene, t.after);
    const std::vector<Fact> need = skillEffect(scene, d.skill, d.object);
    for (const Fact& f : need) {
        if (!after.holds(f)) {
            return ::testing::AssertionFailure() << "missing " << factText(scene, f) << "\n"
                                                 << traceText(scene, t);
        }
    }
    return ::testing::AssertionSuccess();
}

TEST_F(DemonstratorTest, EveryDemoAchievesItsIntendedEffectOver50Seeds) {
    CollisionWorld world(scene);
    int runs = 0, ok = 0;
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
        for (const GeneratedDemo& d : generateDemos(scene, skills, 1, seed)) {
            const ExecutionTrace t = execute(scene, world, d.start, d.trajectory);
            const auto r = achieved(scene, d, t);
            EXPECT_TRUE(r) << d.label << " seed " << seed << " object "
                           << scene.objects[d.object].name;
            ++runs;
            ok += static_cast<bool>(r);
        }
    }
    EXPECT_EQ(runs, 500);
    EXPECT_EQ(ok, runs);
}

// A replayed place or pour starts with an object in hand, found from the trajectory alone, and
// the demo then does what its skill says with that object.
TEST_F(DemonstratorTest, ReplayStartHoldsAnObjectTheTrajectoryCanPlaceOrPour) {
    CollisionWorld world(scene);
    int checked = 0;
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
        for (const GeneratedDemo& d : generateDemos(scene, skills, 1, seed)) {
            const WorldState start = replayStart(scene, d.trajectory);
            if (d.skill.action == SkillAction::Pick) {
                EXPECT_TRUE(start.handEmpty()) << d.label;
                continue;
            }
            ASSERT_FALSE(start.handEmpty()) << d.label << " seed " << seed;
            GeneratedDemo replayed = d;
            replayed.object = start.held;
            const ExecutionTrace t = execute(scene, world, start, d.trajectory);
            EXPECT_TRUE(achieved(scene, replayed, t))
                << d.label << " seed " << seed << " holding " << scene.objects[start.held].name;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 60);
    EXPECT_TRUE(replayStart(scene, EeTrajectory{}).handEmpty());
}

TEST_F(DemonstratorTest, SkillsChainFromTheInitialKitchen) {
    // pick(left of stove) then place(pot) with the same trajectories on the real initial state:
    // skills are not object-specific, so the tomato standing there goes into the pot.
    const int lr = scene.findRegion("left of stove");
    GeneratedDemo pick = generateDemo(scene, {SkillAction::Pick, lr}, 1);
    WorldState s = initialState(scene);
    // Aim the pick at the tomato's slot: shift the demo so its grasp lands on the tomato.
    const int tomato = scene.findObject("tomato");
    const Eigen::Vector3d grasp = s.objects[tomato].pose.position + scene.objects[tomato].grasp;
    const Eigen::Vector3d shift = scene.baseToWorld().inverse().linear() * (grasp - pick.target);
    for (std::size_t i = 1; i + 1 < pick.trajectory.size(); ++i) {
        // Only the part away from home moves; home stays home.
        const double w = std::min(1.0, std::min(i, pick.trajectory.size() - 1 - i) / 40.0);
        pick.trajectory.samples[i].position += w * shift;
    }
    const ExecutionTrace t1 = execute(scene, s, pick.trajectory);
    ASSERT_TRUE(t1.success) << traceText(scene, t1);
    ASSERT_TRUE(holding(t1.after, tomato));
    const ExecutionTrace t2 =
        execute(scene, t1.after,
                generateDemo(scene, {SkillAction::Place, scene.potRegion()}, 2).trajectory);
    ASSERT_TRUE(t2.success) << traceText(scene, t2);
    EXPECT_TRUE(inPot(t2.after, tomato));
}

}  // namespace
}  // namespace sb
