// Composing snapshot grids with OpenCV from offscreen renders of a replay.
#include "core/render/snapshot_grid.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace sb {
namespace {

constexpr int kMaxCells = 64;

// The mean of every drawn path point; nullopt when nothing is drawn.
std::optional<Eigen::Vector3d> pathCentroid(const SceneDescription& d) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    auto add = [&](const std::vector<Eigen::Vector3d>& points) {
        for (const Eigen::Vector3d& p : points) sum += p;
        n += points.size();
    };
    for (const Tube& t : d.tubes) add(t.points);
    for (const Polyline& p : d.polylines) add(p.points);
    if (n == 0) return std::nullopt;
    return sum / static_cast<double>(n);
}

// The angle at the eye between two points: the larger, the less one hides the other.
double separation(const Camera& c, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp((a - c.eye).normalized().dot((b - c.eye).normalized()), -1.0, 1.0));
}

// The preset, or for the oblique Reset view its mirror image (from the other front corner) when
// that sees the drawn path farther from the robot's base: from one corner the arm stands in
// front of everything it does on that side of the kitchen.
Camera gridCamera(const SceneDescription& middle, CameraPreset view) {
    const Camera preset = presetCamera(view, framedBounds(middle));
    const auto path = pathCentroid(middle);
    const auto base =
        std::find_if(middle.drawables.begin(), middle.drawables.end(),
                     [](const Drawable& d) { return d.id.starts_with("robot/base"); });
    if (view != CameraPreset::Reset || !path || base == middle.drawables.end()) return preset;
    Camera mirrored = preset;
    mirrored.eye.y() = 2.0 * preset.center.y() - preset.eye.y();
    const Eigen::Vector3d at = base->pose.translation();
    return separation(mirrored, at, *path) > separation(preset, at, *path) ? mirrored : preset;
}

}  // namespace

std::vector<double> gridTimes(int count) {
    std::vector<double> times(static_cast<std::size_t>(std::max(count, 0)), 0.0);
    for (int i = 1; i < count; ++i) times[static_cast<std::size_t>(i)] = double(i) / (count - 1);
    return times;
}

void drawCellNumber(cv::Mat& cell, int number) {
    const std::string text = std::to_string(number);
    const int font = cv::FONT_HERSHEY_SIMPLEX;
    // Scaled with the cell so the number reads the same at any size (about 1/10 of its height).
    const double scale = std::max(0.4, cell.rows / 320.0);
    const int thickness = std::max(1, cvRound(2.0 * scale));
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
    const int pad = std::max(3, size.height / 3);
    const cv::Rect box(0, 0, size.width + 2 * pad, size.height + baseline + 2 * pad);
    cv::rectangle(cell, box & cv::Rect(0, 0, cell.cols, cell.rows), cv::Scalar(40, 40, 40),
                  cv::FILLED);
    cv::putText(cell, text, cv::Point(pad, pad + size.height), font, scale,
                cv::Scalar(255, 255, 255), thickness, cv::LINE_AA);
}

SnapshotGrid renderSnapshotGrid(OffscreenRenderer& renderer, const KitchenReplay& replay,
                                const GridOptions& options) {
    if (options.rows < 1 || options.cols < 1 || options.rows * options.cols > kMaxCells) {
        throw RenderError("a snapshot grid needs 1 to " + std::to_string(kMaxCells) +
                          " cells, not " + std::to_string(options.rows) + " x " +
                          std::to_string(options.cols));
    }
    // One camera for every cell, so only the robot and what it moves change between them.
    const SceneDescription middle = replay.describe(0.5);
    const Camera camera = options.camera ? *options.camera : gridCamera(middle, options.view);

    SnapshotGrid grid;
    grid.times = gridTimes(options.rows * options.cols);
    grid.camera = camera;
    const cv::Size cell = options.cellSize;
    grid.image = cv::Mat(cell.height * options.rows, cell.width * options.cols, CV_8UC3);
    RenderOptions cellOptions{cell.width, cell.height, options.supersample};
    for (int i = 0; i < options.rows * options.cols; ++i) {
        cv::Mat frame = renderer.render(replay.describe(grid.times[static_cast<std::size_t>(i)]),
                                        camera, cellOptions);
        drawCellNumber(frame, i + 1);
        const cv::Rect where((i % options.cols) * cell.width, (i / options.cols) * cell.height,
                             cell.width, cell.height);
        frame.copyTo(grid.image(where));
    }
    RenderOptions environmentOptions{options.environmentSize.width, options.environmentSize.height,
                                     options.supersample};
    grid.environment = renderer.render(middle, camera, environmentOptions);
    return grid;
}

SnapshotGrid renderSnapshotGrid(const KitchenReplay& replay, const GridOptions& options) {
    OffscreenRenderer renderer;
    return renderSnapshotGrid(renderer, replay, options);
}

}  // namespace sb
