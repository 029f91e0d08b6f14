// The checked-in fixture tests/data/data/three_demos (kitchen demonstrator layout) and its
// labels file import as documented in docs/formats.md.
#include <gtest/gtest.h>

#include "core/data/ground_truth.h"
#include "core/data/importer.h"
#include "core/data/summary.h"

namespace sb {
namespace {

const std::filesystem::path kData = std::filesystem::path(SKILLBENCH_TEST_DATA) / "data";

TEST(Fixture, ThreeKitchenDemosAndTheirLabels) {
    const ImportResult r = importDataset(kData / "three_demos");
    ASSERT_EQ(r.dataset.demos.size(), 3u);
    EXPECT_EQ(r.dataset.channels,
              (std::vector<std::string>{"x", "y", "z", "qx", "qy", "qz", "qw", "gripper"}));
    // qx, qy, qz, qw are constant in this fixture: four warnings, no errors.
    EXPECT_FALSE(r.hasErrors());
    EXPECT_EQ(r.problems.size(), 4u);
    EXPECT_EQ(summarizeDemonstration(r.dataset, r.dataset.demos[2]),
              "demo_002  samples=6  duration=0.500s  x[0.42,0.52] y[-0.2,-0.15] z[0.2,0.3] "
              "qx[0,0] qy[0,0] qz[0,0] qw[1,1] gripper[0,1]");
    const GroundTruth gt = loadGroundTruth(kData / "three_demos_labels.json");
    for (const Demonstration& d : r.dataset.demos) EXPECT_EQ(gt.skillOf.count(d.id), 1u) << d.id;
    EXPECT_EQ(gt.skillOf.at("demo_002"), "place(table)");
}

}  // namespace
}  // namespace sb
