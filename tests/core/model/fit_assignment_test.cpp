// Decoder-fit assignment: the grid, trajectory-space k-means and the EM step that
// refills an emptied code by splitting the worst-fitting one.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/model/fit_assignment.h"
#include "core/model/trainer.h"
#include "core/model/training_data.h"
#include "shapes.h"

namespace sb {
namespace {

TEST(FitGrid, ResamplesLinearlyAndMeasuresInRangeUnits) {
    Eigen::MatrixXf demo(3, 3);  // t; a; b
    demo << 0.0f, 0.5f, 1.0f,    //
        0.0f, 2.0f, 4.0f,        // range 4
        1.0f, 1.0f, 1.0f;        // constant: unit 1
    const FitGrid grid = makeFitGrid({demo}, channelRange({demo}), 5, 0.1f);
    ASSERT_EQ(grid.times.size(), 5);
    EXPECT_FLOAT_EQ(grid.times(1), 0.25f);
    EXPECT_FLOAT_EQ(grid.demos[0](0, 1), 1.0f);  // halfway between 0 and 2
    EXPECT_FLOAT_EQ(grid.demos[0](0, 4), 4.0f);
    EXPECT_FLOAT_EQ(grid.unit(0), 0.25f);
    EXPECT_FLOAT_EQ(grid.unit(1), 1.0f);
    const Eigen::MatrixXd f = gridFeatures(grid);
    EXPECT_EQ(f.rows(), 10);
    EXPECT_DOUBLE_EQ(f(2, 0), 0.25);  // time 0.25, channel a: 1.0 / 4
}

TEST(KMeans, FindsWellSeparatedGroupsAndUsesEveryLabel) {
    Eigen::MatrixXd points(1, 9);
    points << 0.0, 0.1, 0.2, 5.0, 5.1, 5.2, 10.0, 10.1, 10.2;
    Rng rng(3);
    const std::vector<int> labels = kMeansLabels(points, 3, 5, rng);
    for (int g = 0; g < 3; ++g)
        for (int i = 1; i < 3; ++i) EXPECT_EQ(labels[size_t(3 * g + i)], labels[size_t(3 * g)]);
    EXPECT_EQ(std::set<int>(labels.begin(), labels.end()).size(), 3u);
}

TEST(RefitAssignment, MovesDemosToTheBestFitAndSplitsForAnEmptyCode) {
    // Code 0 fits demos 0-3 best, code 1 fits demos 4-5; code 2 fits nothing best.
    Eigen::MatrixXd fit(3, 6);
    fit << 1, 1, 1, 1, 9, 9,  //
        9, 9, 9, 9, 1, 1,     //
        5, 5, 5, 5, 5, 5;
    // Demos 0-1 and 2-3 are two groups in trajectory space.
    Eigen::MatrixXd features(1, 6);
    features << 0.0, 0.1, 3.0, 3.1, 8.0, 8.1;
    Rng rng(1);
    const std::vector<int> labels = refitAssignment(fit, {0, 0, 0, 0, 0, 0}, features, 0.5, rng);
    EXPECT_EQ(labels[4], 1);
    EXPECT_EQ(labels[5], 1);
    // Code 0 had the larger total misfit among codes with two or more demos: one of its groups
    // went to code 2, whole.
    EXPECT_EQ(labels[0], labels[1]);
    EXPECT_EQ(labels[2], labels[3]);
    EXPECT_NE(labels[0], labels[2]);
    EXPECT_EQ(std::set<int>(labels.begin(), labels.end()).size(), 3u);
}

TEST(RefitAssignment, FewerDemosThanCodesLeavesCodesEmptyWithoutLooping) {
    Eigen::MatrixXd fit(4, 2);
    fit << 1, 2, 2, 1, 3, 3, 3, 3;
    const Eigen::MatrixXd features = Eigen::MatrixXd::Zero(1, 2);
    Rng rng(1);
    EXPECT_EQ(refitAssignment(fit, {0, 0}, features, 0.5, rng), (std::vector<int>{0, 1}));
}

TEST(DecoderFitTraining, ThreeShapesEndOnThreeCodesWithTheDefaults) {
    const Dataset data = test::threeShapes(4, 60);
    TrainConfig config;
    config.iterations = 3000;
    config.fitDelay = 1000;
    config.fitInterval = 500;
    const TrainResult r = train(data, test::smallModel(3), config, 2);
    test::expectOneCodePerShape(r.assignment, 4);
}

}  // namespace
}  // namespace sb
