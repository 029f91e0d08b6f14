// Clustering metrics against values worked out by hand.
#include "core/util/diagnostic.h"
#include "core/discovery/metrics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace sb {
namespace {

TEST(SamePartition, IgnoresHowCodesAreNumbered) {
    EXPECT_TRUE(samePartition({1, 1, 2, 2, 0}, {7, 7, 3, 3, 9}));
    EXPECT_TRUE(samePartition({}, {}));
    EXPECT_FALSE(samePartition({0, 0, 1, 1}, {0, 0, 0, 1}));
    // One code for two groups fails in either direction.
    EXPECT_FALSE(samePartition({0, 1}, {0, 0}));
    EXPECT_FALSE(samePartition({0, 0}, {0, 1}));
    EXPECT_THROW(samePartition({0, 1}, {0}), sb::Error);
}

TEST(AdjustedRandIndex, MatchesHandComputedValues) {
    // a = {0,0,0,1,1,1}, b = {0,0,1,1,2,2}. Contingency cells 2,1,1,2 -> index = C(2,2) * 2 = 2.
    // Row pairs C(3,2) * 2 = 6, column pairs C(2,2) * 3 = 3, all pairs C(6,2) = 15.
    // expected = 6 * 3 / 15 = 1.2, max = (6 + 3) / 2 = 4.5, ARI = 0.8 / 3.3 = 8/33.
    EXPECT_NEAR(adjustedRandIndex({0, 0, 0, 1, 1, 1}, {0, 0, 1, 1, 2, 2}), 8.0 / 33.0, 1e-12);
    // a = {0,0,1,1}, b = {0,0,1,2}: index 1, rows 2, columns 1, pairs 6: expected 1/3,
    // max 1.5, ARI = (2/3) / (7/6) = 4/7.
    EXPECT_NEAR(adjustedRandIndex({0, 0, 1, 1}, {0, 0, 1, 2}), 4.0 / 7.0, 1e-12);
    // a = {0,0,1,1}, b = {0,1,0,1}: index 0, rows 2, columns 2: expected 2/3, max 2,
    // ARI = (-2/3) / (4/3) = -1/2 (worse than chance).
    EXPECT_NEAR(adjustedRandIndex({0, 0, 1, 1}, {0, 1, 0, 1}), -0.5, 1e-12);
    EXPECT_DOUBLE_EQ(adjustedRandIndex({4, 4, 9, 9, 1}, {0, 0, 2, 2, 5}), 1.0);
}

TEST(AdjustedRandIndex, TrivialPartitions) {
    EXPECT_DOUBLE_EQ(adjustedRandIndex({3, 3, 3}, {1, 1, 1}), 1.0);
    EXPECT_DOUBLE_EQ(adjustedRandIndex({0, 1, 2}, {5, 6, 7}), 1.0);
    // One cluster against all singletons: index 0, expected 0, max 1.5 -> 0.
    EXPECT_DOUBLE_EQ(adjustedRandIndex({0, 0, 0}, {0, 1, 2}), 0.0);
    EXPECT_DOUBLE_EQ(adjustedRandIndex({2}, {5}), 1.0);
}

TEST(ScoreClustering, PaperAccuracyCountsEachSkillsMajorityCode) {
    // Skill 0: codes 5,5,7 -> 2 right; skill 1: codes 7,7,7 -> 3 right; 5 of 6.
    const ClusteringScore s = scoreClustering({5, 5, 7, 7, 7, 7}, {0, 0, 0, 1, 1, 1});
    EXPECT_NEAR(s.accuracy, 5.0 / 6.0, 1e-12);
    EXPECT_FALSE(s.perfect);
    // Contingency cells 2,1,3: index 1 + 3 = 4; rows C(2,2) + C(4,2) = 7; columns 3 + 3 = 6;
    // expected 7 * 6 / 15 = 2.8, max 6.5: ARI = 1.2 / 3.7.
    EXPECT_NEAR(s.ari, 1.2 / 3.7, 1e-12);
}

TEST(ScoreClustering, AccuracyCannotSeeCollapseButTheOthersCan) {
    const ClusteringScore collapsed = scoreClustering({0, 0, 0, 0, 0, 0}, {0, 0, 0, 1, 1, 1});
    EXPECT_DOUBLE_EQ(collapsed.accuracy, 1.0);
    EXPECT_FALSE(collapsed.perfect);
    EXPECT_NEAR(collapsed.ari, 0.0, 1e-12);
    const ClusteringScore right = scoreClustering({4, 4, 4, 2, 2, 2}, {0, 0, 0, 1, 1, 1});
    EXPECT_TRUE(right.perfect);
    EXPECT_DOUBLE_EQ(right.accuracy, 1.0);
    EXPECT_DOUBLE_EQ(right.ari, 1.0);
}

}  // namespace
}  // namespace sb
