// The 3D view playing a 400-step kitchen replay with the bundled UR10 (>= 30 frames
// per second under Xvfb with llvmpipe). Run under xvfb-run. One iteration is one timeline step
// whose frame Qt3D rendered and handed back (a render capture), so it counts frames really drawn.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QEventLoop>
#include <QTest>
#include <QTimer>

#include "core/render/kitchen_replay.h"
#include "core/sim/demonstrator.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"

namespace {

// Waits for the next rendered frame, sleeping in an event loop (a busy wait would take a core
// from llvmpipe); false when Qt3D did not deliver within 10 s.
bool renderedFrame(sb::RobotView* view) {
    QEventLoop loop;
    bool done = false;
    view->captureFrame([&](const QImage&) {
        done = true;
        loop.quit();
    });
    QTimer::singleShot(10000, &loop, &QEventLoop::quit);
    if (!done) loop.exec();
    return done;
}

// A pick with three demos and the decoded mean with its sigma band beside it, as a skill replay
// shows it.
std::shared_ptr<const sb::KitchenReplay> pickReplay(const sb::KitchenScene& scene, int samples) {
    const auto skill = sb::parseSkillLabel(scene, "pick(left of stove)");
    sb::DemoOptions options;
    options.samples = samples;
    const sb::GeneratedDemo played = sb::generateDemo(scene, *skill, 1, options);
    sb::ReplayPaths paths;
    for (std::uint64_t seed = 2; seed < 5; ++seed)
        paths.demos.push_back(sb::generateDemo(scene, *skill, seed, options).trajectory);
    paths.mean = played.trajectory;
    paths.sigma.assign(played.trajectory.size(), 0.015);
    return std::make_shared<sb::KitchenReplay>(scene, played.start, played.trajectory, paths);
}

// Arguments: the view's width and height in pixels.
void BM_RobotViewPlay400Steps(benchmark::State& state) {
    const sb::KitchenScene scene = sb::loadDefaultScene();
    sb::RobotViewPanel panel;
    panel.resize(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    panel.show();
    if (!QTest::qWaitForWindowExposed(&panel)) {
        state.SkipWithError("the window was not exposed (run under xvfb-run)");
        return;
    }
    constexpr int kSteps = 400;
    panel.setReplay(pickReplay(scene, kSteps));
    if (!renderedFrame(panel.view())) {  // the first frame builds every buffer
        state.SkipWithError("Qt3D rendered no frame");
        return;
    }
    int step = 0;
    for (auto _ : state) {
        panel.timeline()->setTime(static_cast<double>(step % kSteps) / (kSteps - 1));
        if (!renderedFrame(panel.view())) {
            state.SkipWithError("a frame was not rendered");
            return;
        }
        ++step;
    }
    state.counters["fps"] = benchmark::Counter(static_cast<double>(step), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobotViewPlay400Steps)
    ->Args({800, 600})
    ->Args({1100, 700})
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
