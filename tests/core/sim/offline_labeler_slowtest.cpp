// The offline labeler on a real discovery: the decoded mean of every skill found in
// the default kitchen dataset gets the label of the demos that formed it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/data/ground_truth.h"
#include "core/data/importer.h"
#include "core/discovery/discovery.h"
#include "core/sim/demonstrator.h"
#include "core/sim/offline_labeler.h"
#include "sim_test_util.h"
#include "tests/support/temp_dir.h"

namespace sb {
namespace {

TEST(OfflineLabelerDiscovery, LabelsEveryDiscoveredSkillFromItsDecodedMean) {
    const auto start = std::chrono::steady_clock::now();
    const KitchenScene& scene = test::kitchen();
    test::TempDir dir;
    writeKitchenDataset(dir / "data", 4, 1);
    const Dataset data = importDataset(dir / "data").dataset;
    ASSERT_EQ(data.demos.size(), 40u);
    const GroundTruth truth = loadGroundTruth(dir / "data" / "labels.json");

    FoldSettings settings;  // the defaults but a small fold: one size, two seeds
    settings.sizes = {10};
    settings.seeds = 2;
    settings.jobs = 2;
    const DiscoveryReport report =
        runDiscovery(data, settings, dir / "discovery", false, nullptr, {});
    ASSERT_EQ(report.skills.size(), 10u);

    int right = 0;
    for (const DiscoveredSkill& skill : report.skills) {
        // The demos' label, when they all share one (a perfect clustering).
        const std::string want = truth.skillOf.at(skill.members.front());
        for (const std::string& m : skill.members) EXPECT_EQ(truth.skillOf.at(m), want) << m;
        // The decoded mean over the members' mean duration, as core/render/skill_replay does.
        double duration = 0;
        for (const std::string& m : skill.members) duration += data.find(m)->duration;
        duration /= double(skill.members.size());
        const EeTrajectory mean = trajectoryFromMatrix(skill.decoded.times * duration,
                                                       skill.decoded.mean, report.channels);
        const OfflineLabel got = labelOffline(scene, mean);
        std::printf("skill %d (%zu demos) %-22s -> %-22s %.2f  %s\n", skill.id,
                    skill.members.size(), want.c_str(), got.label.c_str(), got.confidence,
                    got.reason.c_str());
        EXPECT_EQ(got.label, want) << got.reason;
        right += got.label == want;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("discovered skills labeled right: %d/%zu (%.1f s with the discovery)\n", right,
                report.skills.size(), seconds);
}

}  // namespace
}  // namespace sb
