// Tests of snapshot grids: layout, numbering in execution order, frames over time.
#include "core/render/snapshot_grid.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/sim/demonstrator.h"
#include "tests/core/render/render_fixtures.h"

namespace sb {
namespace {

using test::kitchen;

// A pick with its path drawn, as a discovered skill's replay shows it.
KitchenReplay pickReplay(const std::string& label = "pick(left of stove)") {
    const auto skill = parseSkillLabel(kitchen(), label);
    EXPECT_TRUE(skill.has_value());
    const GeneratedDemo demo = generateDemo(kitchen(), *skill, 7);
    ReplayPaths paths;
    paths.mean = demo.trajectory;
    return KitchenReplay(kitchen(), demo.start, demo.trajectory, paths);
}

GridOptions smallGrid() {
    GridOptions o;
    o.rows = 2;
    o.cols = 3;
    o.cellSize = cv::Size(96, 72);
    o.environmentSize = cv::Size(128, 96);
    return o;
}

double difference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1); }

TEST(SnapshotGrid, TimesAreEvenAndIncludeTheFirstAndLastSample) {
    const std::vector<double> t = gridTimes(5);
    ASSERT_EQ(t.size(), 5U);
    EXPECT_DOUBLE_EQ(t.front(), 0.0);
    EXPECT_DOUBLE_EQ(t[2], 0.5);
    EXPECT_DOUBLE_EQ(t.back(), 1.0);
    EXPECT_EQ(gridTimes(1), std::vector<double>{0.0});
}

TEST(SnapshotGrid, TwoByThreeGridIsLaidOutRowMajorAndNumbered) {
    unsetenv("DISPLAY");
    const KitchenReplay replay = pickReplay();
    GridOptions options = smallGrid();
    OffscreenRenderer renderer;
    const Camera camera = presetCamera(CameraPreset::Reset, framedBounds(replay.describe(0.5)));
    options.camera = camera;
    const SnapshotGrid grid = renderSnapshotGrid(renderer, replay, options);
    ASSERT_EQ(grid.image.type(), CV_8UC3);
    EXPECT_EQ(grid.image.cols, 3 * 96);
    EXPECT_EQ(grid.image.rows, 2 * 72);
    EXPECT_EQ(grid.environment.size(), cv::Size(128, 96));
    ASSERT_EQ(grid.times.size(), 6U);

    // Cell 5 (second row, middle column) is the plain frame at its time plus its number.
    const RenderOptions cellOptions{96, 72, 2};
    cv::Mat plain = renderer.render(replay.describe(grid.times[4]), camera, cellOptions);
    const cv::Mat cell = grid.image(cv::Rect(96, 72, 96, 72));
    const cv::Rect corner(0, 0, 20, 18), rest(40, 30, 56, 42);
    EXPECT_GT(difference(cell(corner), plain(corner)), 1000.0) << "the number is drawn";
    EXPECT_EQ(difference(cell(rest), plain(rest)), 0.0) << "and nothing else changes";
    // Both numbers sit on the same dark box (at least 12 x 16 pixels for one digit), so there
    // the two cells differ only where the digits 5 and 6 do.
    const cv::Mat cell6 = grid.image(cv::Rect(2 * 96, 72, 96, 72));
    const cv::Rect digit(0, 0, 12, 16);
    EXPECT_GT(difference(cell(digit), cell6(digit)), 1000.0) << "another number looks different";
}

TEST(SnapshotGrid, CellsChangeOverAPickWhileTheKitchenStays) {
    unsetenv("DISPLAY");
    const SnapshotGrid grid = renderSnapshotGrid(pickReplay(), smallGrid());
    const cv::Mat first = grid.image(cv::Rect(0, 0, 96, 72));
    const cv::Mat last = grid.image(cv::Rect(2 * 96, 72, 96, 72));
    const cv::Rect body(0, 20, 96, 52);  // below the number
    EXPECT_GT(difference(first(body), last(body)), 2000.0) << "the arm moved";
    // The environment frame is the scene itself, not the background colour.
    cv::Scalar mean = cv::mean(grid.environment);
    EXPECT_LT(mean[0], 235.0);
}

TEST(SnapshotGrid, DefaultViewKeepsTheArmOutOfThePathsWay) {
    unsetenv("DISPLAY");
    GridOptions options = smallGrid();
    options.rows = options.cols = 1;
    OffscreenRenderer renderer;
    const KitchenReplay right = pickReplay("pick(right cupboard)");
    const KitchenReplay left = pickReplay("pick(left of stove)");
    const Camera reset = presetCamera(CameraPreset::Reset, framedBounds(right.describe(0.5)));
    const Camera a = renderSnapshotGrid(renderer, right, options).camera;
    const Camera b = renderSnapshotGrid(renderer, left, options).camera;
    EXPECT_LT((a.eye - reset.eye).norm(), 1e-9) << "the 3D view's corner sees the right side";
    EXPECT_LT(a.eye.y(), a.center.y());
    EXPECT_GT(b.eye.y(), b.center.y()) << "the other corner sees what the arm hides";
    EXPECT_NEAR((b.eye - b.center).norm(), (a.eye - a.center).norm(), 0.3);
}

TEST(SnapshotGrid, RejectsAnEmptyGrid) {
    unsetenv("DISPLAY");
    GridOptions options = smallGrid();
    options.rows = 0;
    EXPECT_THROW(renderSnapshotGrid(pickReplay(), options), RenderError);
}

}  // namespace
}  // namespace sb
