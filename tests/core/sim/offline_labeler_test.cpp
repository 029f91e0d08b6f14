// Tests of the offline labeler on the real kitchen: every demo of the default
// dataset, decoded-mean-like averages of each skill's demos, degraded variants, and trajectories
// that say nothing.
#include "core/util/diagnostic.h"
#include "core/sim/offline_labeler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/util/text_file.h"
#include "core/sim/demonstrator.h"
#include "sim_test_util.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

// The trajectory at n samples evenly spread over its duration (linear, slerp for orientation).
EeTrajectory resample(const EeTrajectory& in, int n) {
    const auto& s = in.samples;
    EeTrajectory out;
    std::size_t j = 0;
    for (int i = 0; i < n; ++i) {
        const double t = s.front().t + (s.back().t - s.front().t) * i / (n - 1);
        while (j + 2 < s.size() && s[j + 1].t < t) ++j;
        const double span = s[j + 1].t - s[j].t;
        const double a = span > 0 ? std::clamp((t - s[j].t) / span, 0.0, 1.0) : 0.0;
        EeSample e;
        e.t = t;
        e.position = (1 - a) * s[j].position + a * s[j + 1].position;
        e.orientation = s[j].orientation.slerp(a, s[j + 1].orientation);
        e.gripper = (1 - a) * s[j].gripper + a * s[j + 1].gripper;
        out.samples.push_back(e);
    }
    return out;
}

// What a decoder's mean looks like: the per-sample mean of the demos, resampled to one length.
EeTrajectory meanTrajectory(const std::vector<const EeTrajectory*>& demos, int n = 100) {
    std::vector<EeTrajectory> r;
    for (const EeTrajectory* d : demos) r.push_back(resample(*d, n));
    EeTrajectory mean = r.front();
    for (int i = 0; i < n; ++i) {
        EeSample& m = mean.samples[i];
        m.position.setZero();
        m.gripper = 0;
        Eigen::Vector4d q = Eigen::Vector4d::Zero();
        const Eigen::Vector4d ref = r.front().samples[i].orientation.coeffs();
        for (const EeTrajectory& t : r) {
            const EeSample& e = t.samples[i];
            m.position += e.position / r.size();
            m.gripper += e.gripper / r.size();
            const Eigen::Vector4d c = e.orientation.coeffs();
            q += c.dot(ref) < 0 ? -c : c;  // q and -q are the same rotation
        }
        m.orientation = Eigen::Quaterniond(q.normalized());
    }
    return mean;
}

// Smoother and slightly off: 2 cm higher, positions and gripper blurred over 9 samples.
EeTrajectory degraded(const EeTrajectory& in) {
    EeTrajectory out = in;
    const int n = static_cast<int>(in.size());
    for (int i = 0; i < n; ++i) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        double g = 0;
        int count = 0;
        for (int k = std::max(0, i - 4); k <= std::min(n - 1, i + 4); ++k, ++count) {
            p += in.samples[k].position;
            g += in.samples[k].gripper;
        }
        out.samples[i].position = p / count + Eigen::Vector3d(0, 0, 0.02);
        out.samples[i].gripper = g / count;
    }
    return out;
}

class OfflineLabelerTest : public ::testing::Test {
protected:
    const KitchenScene& scene = test::kitchen();
    const std::vector<SkillSpec> skills = kitchenSkills(scene);
};

TEST_F(OfflineLabelerTest, LabelsEveryFileOfTheDefaultDatasetRight) {
    test::TempDir dir;
    writeKitchenDataset(dir.path(), 4, 1);
    const auto truth = nlohmann::json::parse(readWholeFile(dir / "labels.json"));
    int right = 0;
    double lowest = 1.0;
    for (const auto& [stem, label] : truth.items()) {
        const OfflineLabel got = labelOffline(scene, loadTrajectoryCsv(dir / (stem + ".csv")));
        EXPECT_EQ(got.label, label.get<std::string>()) << stem << ": " << got.reason;
        right += got.label == label.get<std::string>();
        lowest = std::min(lowest, got.confidence);
    }
    std::printf("default dataset: %d/%zu files labeled right, lowest confidence %.2f\n", right,
                truth.size(), lowest);
    EXPECT_EQ(right, 40);
    EXPECT_GT(lowest, 0.5);
}

TEST_F(OfflineLabelerTest, LabelsEveryDemoRightOverSeedsAndNoise) {
    int right = 0, total = 0;
    double lowest = 1.0;
    std::string weakest;
    for (const double noise : {0.0, 0.005}) {
        DemoOptions options;
        options.noise = noise;
        for (const std::uint64_t seed : {1, 2, 3}) {
            for (const GeneratedDemo& d : generateDemos(scene, skills, 4, seed, options)) {
                const OfflineLabel got = labelOffline(scene, d.trajectory);
                EXPECT_EQ(got.label, d.label)
                    << "seed " << seed << " noise " << noise << ": " << got.reason;
                right += got.label == d.label;
                ++total;
                if (got.confidence < lowest) weakest = got.label + ": " + got.reason;
                lowest = std::min(lowest, got.confidence);
            }
        }
    }
    std::printf(
        "demos over seeds 1-3, noise 0 and 0.005: %d/%d labeled right, lowest "
        "confidence %.2f (%s)\n",
        right, total, lowest, weakest.c_str());
    EXPECT_EQ(right, total);
}

TEST_F(OfflineLabelerTest, FillsActionLocationAndAReadableReason) {
    const GeneratedDemo d = generateDemo(scene, {SkillAction::Pick, 2}, 5);
    const OfflineLabel got = labelOffline(scene, d.trajectory);
    EXPECT_EQ(got.label, "pick(left of stove)");
    EXPECT_EQ(got.action, "pick");
    EXPECT_EQ(got.location, "left of stove");
    EXPECT_GT(got.confidence, 0.0);
    EXPECT_LE(got.confidence, 1.0);
    EXPECT_NE(got.reason.find("gripper closed"), std::string::npos) << got.reason;
    EXPECT_NE(got.reason.find("in left of stove at t="), std::string::npos) << got.reason;
    EXPECT_NE(got.reason.find("lifted"), std::string::npos) << got.reason;
}

TEST_F(OfflineLabelerTest, LabelsTheMeanOfEachSkillsDemosAndItsDegradedVariant) {
    const std::vector<GeneratedDemo> demos = generateDemos(scene, skills, 4, 1);
    int right = 0, rightDegraded = 0;
    for (std::size_t k = 0; k < skills.size(); ++k) {
        std::vector<const EeTrajectory*> members;
        for (int i = 0; i < 4; ++i) members.push_back(&demos[4 * k + i].trajectory);
        const std::string want = skillLabel(scene, skills[k]);
        const EeTrajectory mean = meanTrajectory(members);
        const OfflineLabel got = labelOffline(scene, mean);
        const OfflineLabel worse = labelOffline(scene, degraded(mean));
        std::printf("%-22s mean %.4f  degraded %.4f  | %s\n", want.c_str(), got.confidence,
                    worse.confidence, worse.reason.c_str());
        EXPECT_EQ(got.label, want) << got.reason;
        EXPECT_EQ(worse.label, want) << worse.reason;
        // Lower or equal; equal up to the blur moving the event point by a fraction of a mm.
        EXPECT_LE(worse.confidence, got.confidence + 1e-3) << want;
        right += got.label == want;
        rightDegraded += worse.label == want;
    }
    std::printf("decoded-mean-like: %d/10 right, degraded %d/10 right\n", right, rightDegraded);
}

TEST_F(OfflineLabelerTest, AGripperThatNeverClosesSaysNothing) {
    EeTrajectory t = generateDemo(scene, {SkillAction::Pick, 0}, 3).trajectory;
    for (EeSample& s : t.samples) s.gripper = 1.0;
    const OfflineLabel got = labelOffline(scene, t);
    EXPECT_EQ(got.label, "");
    EXPECT_EQ(got.action, "");
    EXPECT_EQ(got.location, "");
    EXPECT_EQ(got.confidence, 0.0);
    EXPECT_NE(got.reason.find("never closes"), std::string::npos) << got.reason;
    EXPECT_EQ(labelOffline(scene, EeTrajectory{}).label, "");
}

// Data without a gripper: the trajectory stays open and the labeler says why it gives no label
// instead of guessing; without an orientation every sample has the kitchen's approach.
TEST(OfflineLabelerPoseMap, WithoutAGripperItSaysSoAndWithoutOrientationTheApproachIsFixed) {
    Eigen::MatrixXd xyz(3, 3);
    xyz << 0.5, 0.1, 0.3, 0.5, 0.2, 0.2, 0.5, 0.1, 0.3;
    const EeTrajectory t = trajectoryFromMatrix(Eigen::Vector3d(0, 1, 2), xyz, {"x", "y", "z"});
    EXPECT_FALSE(t.hasGripper);
    for (const EeSample& s : t.samples) {
        EXPECT_DOUBLE_EQ(s.gripper, 1.0);
        EXPECT_LT(s.orientation.angularDistance(defaultApproach()), 1e-12);
    }
    // The default kitchen's home orientation in its base frame, not identity.
    EXPECT_GT(defaultApproach().angularDistance(Eigen::Quaterniond::Identity()), 0.1);
    const OfflineLabel label = labelOffline(loadDefaultScene(), t);
    EXPECT_TRUE(label.label.empty());
    EXPECT_NE(label.reason.find("no gripper channel"), std::string::npos) << label.reason;
    PoseMap map;
    map.fixedOrientation = Eigen::Quaterniond(0, 1, 0, 0);
    EXPECT_LT(trajectoryFromMatrix(Eigen::Vector3d(0, 1, 2), xyz, {"x", "y", "z"}, &map)
                  .samples[0]
                  .orientation.angularDistance(*map.fixedOrientation),
              1e-12);
    EXPECT_THROW(trajectoryFromMatrix(Eigen::Vector3d(0, 1, 2), xyz, {"a", "b", "c"}),
                 sb::Error);
}

TEST_F(OfflineLabelerTest, CarryingWithoutTiltingSaysNothing) {
    EeTrajectory t = generateDemo(scene, {SkillAction::Pour, scene.potRegion()}, 3).trajectory;
    for (EeSample& s : t.samples) s.orientation = t.samples.front().orientation;
    const OfflineLabel got = labelOffline(scene, t);
    EXPECT_EQ(got.label, "") << got.reason;
    EXPECT_EQ(got.confidence, 0.0);
    EXPECT_NE(got.reason.find("only carries"), std::string::npos) << got.reason;
}

TEST_F(OfflineLabelerTest, ConfidenceFallsAwayFromTheRegion) {
    const GeneratedDemo d = generateDemo(scene, {SkillAction::Place, 3}, 4);  // right of stove
    const OfflineLabel base = labelOffline(scene, d.trajectory);
    // Shifted 25 cm away from the robot: the release lies outside every region.
    EeTrajectory shifted = d.trajectory;
    const Eigen::Vector3d away =
        scene.baseToWorld().linear().transpose() * Eigen::Vector3d(0.25, 0, 0);
    for (EeSample& s : shifted.samples) s.position += away;
    const OfflineLabel far = labelOffline(scene, shifted);
    EXPECT_EQ(far.label, "place(right of stove)") << far.reason;
    EXPECT_LT(far.confidence, 0.5 * base.confidence);
    EXPECT_NE(far.reason.find("nearest to right of stove"), std::string::npos) << far.reason;
}

TEST_F(OfflineLabelerTest, AGripperThatOpensAgainAfterAPickIsLessCertain) {
    const GeneratedDemo d = generateDemo(scene, {SkillAction::Pick, 3}, 6);
    const OfflineLabel base = labelOffline(scene, d.trajectory);
    EeTrajectory t = d.trajectory;
    for (std::size_t i = t.size() - 20; i < t.size(); ++i) t.samples[i].gripper = 1.0;
    const OfflineLabel got = labelOffline(scene, t);
    EXPECT_EQ(got.label, "pick(right of stove)") << got.reason;
    EXPECT_LT(got.confidence, base.confidence);
    EXPECT_NE(got.reason.find("opened again"), std::string::npos) << got.reason;
}

}  // namespace
}  // namespace sb
