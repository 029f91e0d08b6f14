// Time normalization, resampling and standardization after import.
#include <gtest/gtest.h>

#include <cmath>

#include "core/util/diagnostic.h"
#include "core/data/importer.h"
#include "data_test_util.h"

namespace sb {
namespace {

Demonstration makeDemo(std::vector<double> time, std::vector<double> x) {
    Demonstration d;
    d.id = std::string("demo");
    d.time = Eigen::Map<Eigen::VectorXd>(time.data(), static_cast<Eigen::Index>(time.size()));
    d.values = Eigen::Map<Eigen::MatrixXd>(x.data(), static_cast<Eigen::Index>(x.size()), 1);
    return d;
}

TEST(Processing, NormalizeTimeKeepsStartAndDuration) {
    Demonstration d = makeDemo({1700148724.640, 1700148724.650, 1700148724.690}, {0, 1, 2});
    normalizeTime(d);
    EXPECT_DOUBLE_EQ(d.startTime, 1700148724.640);
    EXPECT_NEAR(d.duration, 0.05, 1e-6);
    EXPECT_DOUBLE_EQ(d.time[0], 0.0);
    EXPECT_NEAR(d.time[1], 0.2, 1e-5);
    EXPECT_DOUBLE_EQ(d.time[2], 1.0);
}

TEST(Processing, ResampleInterpolatesLinearly) {
    // Uneven samples of x = 10 t (0 <= t <= 0.25) then x = 2.5 + 2 (t - 0.25).
    Demonstration d = makeDemo({0.0, 0.25, 1.0}, {0.0, 2.5, 4.0});
    resampleDemonstration(d, 5);
    ASSERT_EQ(d.samples(), 5);
    const double want[] = {0.0, 2.5, 3.0, 3.5, 4.0};
    for (int k = 0; k < 5; ++k) {
        EXPECT_DOUBLE_EQ(d.time[k], 0.25 * k);
        EXPECT_NEAR(d.values(k, 0), want[k], 1e-12) << k;
    }
    resampleDemonstration(d, 2);
    EXPECT_DOUBLE_EQ(d.values(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(d.values(1, 0), 4.0);
    EXPECT_THROW(resampleDemonstration(d, 1), sb::Error);
}

TEST(Processing, ResampleOptionGivesCommonLength) {
    test::TempDir dir;
    dir.write("a.csv", "t,x\n0,0\n1,10\n");
    dir.write("b.csv", "t,x\n0,0\n1,1\n2,4\n3,9\n4,16\n");
    ImportOptions o;
    o.resample = 3;
    const ImportResult r = importDataset(dir.path(), o);
    ASSERT_EQ(r.dataset.demos.size(), 2u);
    for (const Demonstration& d : r.dataset.demos) EXPECT_EQ(d.samples(), 3);
    EXPECT_DOUBLE_EQ(r.dataset.demos[0].values(1, 0), 5.0);
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].values(1, 0), 4.0);  // t = 0.5 is the sample t = 2
    EXPECT_DOUBLE_EQ(r.dataset.demos[1].duration, 4.0);      // original units survive
}

TEST(Processing, StandardizationOverAllSamplesOfAllDemos) {
    Dataset set;
    set.channels = {"x", "y"};
    Demonstration a = makeDemo({0, 1}, {0, 0});
    a.values.resize(2, 2);
    a.values << 1, 10, 2, 10;
    Demonstration b = a;
    b.values.resize(3, 2);
    b.values << 3, 20, 4, 20, 5, 20;
    set.demos = {a, b};
    const std::vector<Diagnostic> warnings = computeStandardization(set);
    EXPECT_TRUE(warnings.empty());
    EXPECT_DOUBLE_EQ(set.stats.mean[0], 3.0);
    EXPECT_DOUBLE_EQ(set.stats.scale[0], std::sqrt(2.0));  // population std of 1..5
    EXPECT_DOUBLE_EQ(set.stats.mean[1], 16.0);
    EXPECT_DOUBLE_EQ(set.stats.scale[1], std::sqrt(24.0));
}

TEST(Processing, ZeroVarianceChannelWarnsAndGetsScaleOne) {
    test::TempDir dir;
    dir.write("a.csv", "t,x,qz\n0,1,0.5\n1,2,0.5\n");
    dir.write("b.csv", "t,x,qz\n0,3,0.5\n1,4,0.5\n");
    const ImportResult r = importDataset(dir.path());
    ASSERT_EQ(r.dataset.demos.size(), 2u);  // a warning skips nothing
    EXPECT_FALSE(r.hasErrors());
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].severity, Severity::Warning);
    EXPECT_EQ(r.problems[0].text(),
              dir.path().string() +
                  ": warning: zero-variance channel qz (constant 0.5 in every "
                  "demonstration; its scale is set to 1)");
    EXPECT_DOUBLE_EQ(r.dataset.stats.scale[1], 1.0);
    EXPECT_DOUBLE_EQ(r.dataset.stats.mean[1], 0.5);
    EXPECT_DOUBLE_EQ(r.dataset.stats.mean[0], 2.5);
}

TEST(Processing, NearConstantLargeChannelCountsAsZeroVariance) {
    // Relative threshold: a 1e-4 wobble on a value of 1e6 is noise, not signal.
    Dataset set;
    set.channels = {"stamp_like"};
    set.demos = {makeDemo({0, 1}, {1e6, 1e6 + 1e-4})};
    EXPECT_EQ(computeStandardization(set).size(), 1u);
    EXPECT_DOUBLE_EQ(set.stats.scale[0], 1.0);
    set.demos = {makeDemo({0, 1}, {0, 1e-6})};  // small but real on a small value
    EXPECT_TRUE(computeStandardization(set).empty());
    EXPECT_DOUBLE_EQ(set.stats.scale[0], 5e-7);
}

}  // namespace
}  // namespace sb
