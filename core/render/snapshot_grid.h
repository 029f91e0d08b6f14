// Snapshot grids of a replay: R x C frames at evenly spaced times in one image, each numbered in
// execution order, plus one frame of the whole environment. This is what a VLM is shown.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/render/kitchen_replay.h"
#include "core/render/offscreen_renderer.h"

namespace sb {

struct GridOptions {
    int rows = 4;
    int cols = 4;
    cv::Size cellSize{320, 240};
    // The camera of every cell and of the environment frame; by default the preset framing the
    // replay's focus (robot base, regions, objects) at mid-execution. Reset (the 3D view's
    // default) is seen from whichever front corner keeps the arm out of the drawn path's way.
    CameraPreset view = CameraPreset::Reset;
    std::optional<Camera> camera;
    int supersample = 2;
    cv::Size environmentSize{640, 480};
};

struct SnapshotGrid {
    cv::Mat image;              // rows x cols cells, row-major in execution order, BGR 8-bit
    cv::Mat environment;        // the scene at mid-execution
    std::vector<double> times;  // normalized time of each cell, 0 first and 1 last
    Camera camera;              // the one every cell was seen from
};

// The normalized times of `count` cells: evenly spaced, the first at 0 and the last at 1.
std::vector<double> gridTimes(int count);

// Throws RenderError when OSMesa is unusable or rows/cols are not positive.
SnapshotGrid renderSnapshotGrid(OffscreenRenderer& renderer, const KitchenReplay& replay,
                                const GridOptions& options = {});
// The same with a renderer of its own (making one costs a few milliseconds).
SnapshotGrid renderSnapshotGrid(const KitchenReplay& replay, const GridOptions& options = {});

// Writes the number in the top-left corner of an image (a cell), white on a dark box that
// stays readable over any scene.
void drawCellNumber(cv::Mat& cell, int number);

}  // namespace sb
