// Model selection and the skill-count estimate on hand-made run lists, no training.
#include "core/discovery/selection.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace sb {
namespace {

RunResult run(int size, std::uint64_t seed, double total, std::vector<int> assignment,
              double vq = 0.1) {
    RunResult r;
    r.size = size;
    r.seed = seed;
    r.loss = {total - vq, vq, total};
    r.assignment = std::move(assignment);
    r.usage.assign(size_t(size), 0);
    for (int c : r.assignment) ++r.usage[size_t(c)];
    r.codesUsed = int(std::count_if(r.usage.begin(), r.usage.end(), [](int u) { return u > 0; }));
    return r;
}

TEST(SelectRun, LowestLossOnlyLooksAtTheLoss) {
    const std::vector<RunResult> runs = {
        run(3, 1, -2.0, {0, 0, 1, 1, 2, 2}),
        run(5, 1, -9.0, {0, 1, 2, 3, 4, 4}),  // another size: not a candidate
        run(3, 2, -3.0, {0, 0, 0, 1, 2, 2}),
    };
    const Selection s = selectRun(runs, 3, SelectionRule::LowestLoss);
    EXPECT_EQ(s.run, 2);
    EXPECT_EQ(s.rule, SelectionRule::LowestLoss);
    EXPECT_NE(s.reason.find("lowest total loss"), std::string::npos) << s.reason;
    EXPECT_STREQ(selectionRuleName(s.rule), "lowest-loss");
}

// A run that diverged has no partition and no loss: neither rule selects it, and the skill count
// is read from the runs that finished.
TEST(SelectRun, AFailedRunIsNeverSelectedNorCounted) {
    RunResult failed = run(3, 3, -9.0, {});
    failed.failure = "training diverged at iteration 4 of 300: the loss is nan";
    failed.usage.assign(3, 0);
    const std::vector<RunResult> runs = {
        run(3, 1, -2.0, {0, 0, 1, 1, 2, 2}),
        failed,
        run(3, 2, -2.5, {0, 0, 1, 1, 2, 2}),
    };
    for (SelectionRule rule : {SelectionRule::LowestLoss, SelectionRule::Consensus})
        EXPECT_EQ(selectRun(runs, 3, rule).run, 2) << selectionRuleName(rule);
    const SkillCountEstimate est = estimateSkillCount(runs);
    ASSERT_EQ(est.evidence.size(), 1u);
    EXPECT_EQ(est.evidence[0].runs, 2);
    EXPECT_EQ(est.skills, 3);
    EXPECT_EQ(estimateSkillCount({failed}).evidence.size(), 0u);
}

TEST(SelectRun, ConsensusPicksTheMajorityPartitionAndBreaksTiesByLoss) {
    const std::vector<RunResult> runs = {
        run(3, 1, -2.0, {0, 0, 1, 1, 2, 2}),
        run(3, 2, -2.5, {2, 2, 0, 0, 1, 1}),  // the same partition, lower loss
        run(3, 3, -4.0, {0, 0, 0, 1, 2, 2}),  // lowest loss, but alone in its partition
    };
    const Selection s = selectRun(runs, 3, SelectionRule::Consensus);
    EXPECT_EQ(s.run, 1);
    // Run 1 against run 0: ARI 1. Against run 2: cells 2,1,1,2 -> index 2; row pairs 3, column
    // pairs 3 + 0 + 1 = 4, all pairs 15: expected 0.8, max 3.5, ARI 1.2 / 2.7 = 4/9.
    EXPECT_NEAR(s.agreement, (1.0 + 4.0 / 9.0) / 2, 1e-12);
    EXPECT_NE(s.reason.find("other 2 runs of K=3"), std::string::npos) << s.reason;
    EXPECT_EQ(selectRun(runs, 3, SelectionRule::LowestLoss).run, 2);
}

TEST(SelectRun, OneRunOrNone) {
    const std::vector<RunResult> runs = {run(4, 1, 0.0, {0, 1, 2, 3, 0, 1})};
    const Selection one = selectRun(runs, 4, SelectionRule::Consensus);
    EXPECT_EQ(one.run, 0);
    EXPECT_DOUBLE_EQ(one.agreement, 1.0);
    const Selection none = selectRun(runs, 7, SelectionRule::Consensus);
    EXPECT_EQ(none.run, -1);
    EXPECT_NE(none.reason.find("K=7"), std::string::npos);
}

TEST(EstimateSkillCount, TakesTheLargestSizeWhoseRunsAgree) {
    const std::vector<RunResult> runs = {
        // K=2: every seed merges skills 1 and 2 the same way.
        run(2, 1, -1.0, {0, 0, 1, 1, 1, 1}, 1.0),
        run(2, 2, -1.1, {1, 1, 0, 0, 0, 0}, 1.0),
        // K=3: every seed finds the true partition.
        run(3, 1, -3.0, {0, 0, 1, 1, 2, 2}, 0.105),
        run(3, 2, -3.1, {1, 1, 2, 2, 0, 0}, 0.105),
        // K=4: the extra code splits a different skill in each seed.
        run(4, 1, -3.2, {0, 3, 1, 1, 2, 2}, 0.1),
        run(4, 2, -3.3, {0, 0, 1, 3, 2, 2}, 0.1),
    };
    const SkillCountEstimate e = estimateSkillCount(runs);
    ASSERT_EQ(e.evidence.size(), 3u);
    EXPECT_EQ(e.evidence[0].size, 2);
    EXPECT_DOUBLE_EQ(e.evidence[0].agreement, 1.0);
    EXPECT_DOUBLE_EQ(e.evidence[1].agreement, 1.0);
    EXPECT_LT(e.evidence[2].agreement, 0.9);
    EXPECT_EQ(e.evidence[2].runs, 2);
    EXPECT_DOUBLE_EQ(e.evidence[2].meanCodesUsed, 4.0);
    EXPECT_NEAR(e.evidence[2].meanTotal, -3.25, 1e-12);
    EXPECT_NEAR(e.evidence[0].meanVq, 1.0, 1e-12);
    EXPECT_EQ(e.size, 3);
    EXPECT_EQ(e.skills, 3);
    // The paper's rule: 0.105 is within 10 % of the lowest mean VQ (0.1), so K=3.
    EXPECT_EQ(e.paperSkills, 3);
    EXPECT_NE(e.reason.find("K=3"), std::string::npos) << e.reason;
}

TEST(EstimateSkillCount, WithoutAStableSizeTakesTheMostAgreeingOne) {
    const std::vector<RunResult> runs = {
        run(2, 1, 0.0, {0, 0, 1, 1, 1, 1}), run(2, 2, 0.0, {0, 1, 1, 1, 1, 1}),
        run(3, 1, 0.0, {0, 0, 1, 1, 2, 2}), run(3, 2, 0.0, {0, 0, 1, 2, 2, 2}),
        run(4, 1, 0.0, {0, 1, 2, 3, 0, 1}), run(4, 2, 0.0, {0, 0, 1, 2, 3, 3}),
    };
    const SkillCountEstimate e = estimateSkillCount(runs);
    double best = -1;
    int bestSize = 0;
    for (const SizeEvidence& s : e.evidence) {
        EXPECT_LT(s.agreement, 0.9);
        if (s.agreement > best) best = s.agreement, bestSize = s.size;
    }
    EXPECT_EQ(e.size, bestSize);
    EXPECT_NE(e.reason.find("no size reaches"), std::string::npos) << e.reason;
}

TEST(EstimateSkillCount, SkillsAreTheMostCommonCodeCountOfTheChosenSize) {
    // Two runs use 3 codes, the third splits one skill over a fourth code.
    const std::vector<RunResult> runs = {
        run(5, 1, 0.0, {0, 0, 1, 1, 2, 2}),
        run(5, 2, 0.0, {4, 4, 1, 1, 3, 3}),
        run(5, 3, 0.0, {2, 2, 0, 0, 4, 3}),
    };
    const SkillCountEstimate e = estimateSkillCount(runs);
    EXPECT_EQ(e.size, 5);
    EXPECT_EQ(e.skills, 3);
    EXPECT_EQ(estimateSkillCount({}).skills, 0);
    EXPECT_TRUE(estimateSkillCount({}).evidence.empty());
}

TEST(EstimateSkillCount, ATieInCodeCountsGoesToTheConsensusRun) {
    // Two runs use 3 codes, two use 2: the consensus run (the true partition, agreeing with
    // its twin) decides.
    const std::vector<RunResult> runs = {
        run(3, 1, 0.0, {0, 0, 1, 1, 2, 2}),
        run(3, 2, 0.0, {1, 1, 2, 2, 0, 0}),
        run(3, 3, 0.0, {0, 0, 1, 1, 1, 1}),
        run(3, 4, 0.0, {0, 0, 0, 0, 1, 1}),
    };
    const SkillCountEstimate e = estimateSkillCount(runs);
    EXPECT_EQ(e.size, 3);
    EXPECT_EQ(e.skills, 3);
}

TEST(EstimateSkillCount, ALoneRunPerSizeIsThinEvidenceAndThePapersRuleDecides) {
    // One run per size: no size can show that seeds agree. The K=4 run uses all its codes and
    // would have "agreed with itself"; the paper's rule picks K=3 (VQ 0.105 within 10 % of 0.1).
    const std::vector<RunResult> runs = {
        run(2, 1, 0.0, {0, 0, 1, 1, 1, 1}, 1.0),
        run(3, 1, 0.0, {0, 0, 1, 1, 2, 2}, 0.105),
        run(4, 1, 0.0, {0, 3, 1, 1, 2, 2}, 0.1),
    };
    const SkillCountEstimate e = estimateSkillCount(runs);
    EXPECT_TRUE(e.thin);
    EXPECT_EQ(e.size, 3);
    EXPECT_EQ(e.skills, 3);
    EXPECT_NE(e.reason.find("thin evidence"), std::string::npos) << e.reason;
    EXPECT_NE(e.reason.find("2 or more seeds"), std::string::npos) << e.reason;
    // A second run at K=2 is evidence again, and sizes with one run still take no part.
    std::vector<RunResult> more = runs;
    more.push_back(run(2, 2, 0.0, {1, 1, 0, 0, 0, 0}, 1.0));
    const SkillCountEstimate f = estimateSkillCount(more);
    EXPECT_FALSE(f.thin);
    EXPECT_EQ(f.size, 2);
}

TEST(EstimateSkillCount, CollapsedRunsAgreeWithNothing) {
    // Both K=5 runs put every demo under one code: equal partitions, no evidence.
    const std::vector<RunResult> runs = {
        run(3, 1, 0.0, {0, 0, 1, 1, 2, 2}),
        run(3, 2, 0.0, {1, 1, 2, 2, 0, 0}),
        run(5, 1, 0.0, {4, 4, 4, 4, 4, 4}),
        run(5, 2, 0.0, {2, 2, 2, 2, 2, 2}),
    };
    const SkillCountEstimate e = estimateSkillCount(runs);
    ASSERT_EQ(e.evidence.size(), 2u);
    EXPECT_DOUBLE_EQ(e.evidence[1].agreement, 0.0);
    EXPECT_EQ(e.size, 3);
    EXPECT_EQ(e.skills, 3);
}

}  // namespace
}  // namespace sb
