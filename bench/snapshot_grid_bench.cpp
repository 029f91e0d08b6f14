// Time to render a 4 x 4 snapshot grid of 320 x 240 cells (2x supersampled) of a pick by the
// bundled UR10, headless through OSMesa (target <= 2 s).
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include "core/render/snapshot_grid.h"
#include "core/sim/demonstrator.h"

namespace {

sb::KitchenReplay pickReplay() {
    static const sb::KitchenScene scene = sb::loadDefaultScene();
    const sb::GeneratedDemo demo =
        sb::generateDemo(scene, *sb::parseSkillLabel(scene, "pick(left of stove)"), 7);
    sb::ReplayPaths paths;
    paths.mean = demo.trajectory;
    return sb::KitchenReplay(scene, demo.start, demo.trajectory, paths);
}

// The grid alone, with a renderer kept across grids (as the labeling panel would).
void BM_SnapshotGrid4x4(benchmark::State& state) {
    unsetenv("DISPLAY");
    const sb::KitchenReplay replay = pickReplay();
    sb::OffscreenRenderer renderer;
    for (auto _ : state) {
        const sb::SnapshotGrid grid = sb::renderSnapshotGrid(renderer, replay);
        benchmark::DoNotOptimize(grid.image.data);
    }
}
// llvmpipe draws on its own threads: wall time is what the user waits for.
BENCHMARK(BM_SnapshotGrid4x4)->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything from a cold start: OSMesa opened, shader built, replay (IK) solved, grid drawn.
void BM_SnapshotGrid4x4Cold(benchmark::State& state) {
    unsetenv("DISPLAY");
    for (auto _ : state) {
        const sb::SnapshotGrid grid = sb::renderSnapshotGrid(pickReplay());
        benchmark::DoNotOptimize(grid.image.data);
    }
}
BENCHMARK(BM_SnapshotGrid4x4Cold)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
