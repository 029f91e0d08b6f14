// The main window's event loop while long work runs on worker threads: the longest wait between
// two 5 ms timer ticks while an import runs, and over one second of a two-job discovery. Run
// under xvfb-run. The figures are the counters: gap_ms (the longest wait of an iteration; the
// median over the repetitions is the one to quote) and, for the import, import_ms.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProgressBar>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <filesystem>

#include "core/sim/demonstrator.h"
#include "tests/support/large_dataset.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"
#include "widgets/training/training_controller.h"
#include "widgets/training/training_panel.h"

namespace {

constexpr int kTickMs = 5;
constexpr int kTimeoutMs = 120000;

// The longest wait between ticks of a 5 ms timer while it lives.
class GapMeter {
public:
    GapMeter() {
        clock_.start();
        QObject::connect(&tick_, &QTimer::timeout, [this] {
            worst_ = std::max(worst_, clock_.elapsed() - last_);
            last_ = clock_.elapsed();
        });
        tick_.start(kTickMs);
    }
    qint64 worstMs() const { return worst_; }
    qint64 elapsedMs() const { return clock_.elapsed(); }

private:
    QElapsedTimer clock_;
    QTimer tick_;
    qint64 last_ = 0;
    qint64 worst_ = 0;
};

// A window as a user sees it, with its settings in a folder of its own.
struct Window {
    Window() {
        sb::test::quietPrompts(window);
        window.training()->setStopPrompt([] { return true; });
        window.resize(1500, 950);
        window.show();
        exposed = QTest::qWaitForWindowExposed(&window);
    }
    bool import(const QString& path) {
        QSignalSpy done(window.data(), &sb::DataController::importFinished);
        window.data()->importPath(path);
        return done.wait(kTimeoutMs) && done.first().first().toBool();
    }
    sb::MainWindow window;
    bool exposed = false;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// Arguments: demonstrations per skill (10 skills, 200 samples each).
void BM_ImportEventLoopGap(benchmark::State& state) {
    QTemporaryDir data;
    sb::writeKitchenDataset(data.path().toStdString(), static_cast<int>(state.range(0)), 1);
    Window w;
    if (!w.exposed) {
        state.SkipWithError("the window was not exposed (run under xvfb-run)");
        return;
    }
    std::vector<double> gaps, times;
    for (auto _ : state) {
        GapMeter meter;
        if (!w.import(data.path())) {
            state.SkipWithError("the import failed");
            return;
        }
        gaps.push_back(double(meter.worstMs()));
        times.push_back(double(meter.elapsedMs()));
    }
    state.counters["gap_ms"] = median(gaps);
    state.counters["import_ms"] = median(times);
}
BENCHMARK(BM_ImportEventLoopGap)
    ->Arg(20)
    ->Arg(100)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The large dataset (5,000 demos x 1,000 samples x 8 channels, tests/support/large_dataset.h),
// imported into a window that already shows 20 demos in its 3D view: the longest wait while it
// imports (gap_ms, import_ms), then while the demo table is scrolled
// from top to bottom in 50 steps, each selecting a demo so the plot and the 3D view redraw
// (scroll_gap_ms; 20 ms between steps, as a fast scroll-wheel spin), and from the start of a
// two-job discovery on all of it to one second after its first progress (discovery_gap_ms).
void BM_LargeImportAndScrollEventLoopGap(benchmark::State& state) {
    QTemporaryDir data;
    const std::filesystem::path folder =
        sb::test::writeLargeCsvFolder(data.path().toStdString() + "/large");
    Window w;
    if (!w.exposed) {
        state.SkipWithError("the window was not exposed (run under xvfb-run)");
        return;
    }
    QTableView* table = w.window.data()->panel()->table();
    {
        // The 3D view opens with the first replay shown: Qt3D and Mesa start once per window,
        // whatever the data. That start is measured apart (first_view_gap_ms), on 20 demos.
        QTemporaryDir small;
        sb::writeKitchenDataset(small.path().toStdString(), 2, 1);
        GapMeter opening;
        if (!w.import(small.path()) ||
            !QTest::qWaitFor([&] { return w.window.robotView()->panel() != nullptr; },
                             kTimeoutMs)) {
            state.SkipWithError("the 3D view did not open");
            return;
        }
        QTest::qWait(500);
        state.counters["first_view_gap_ms"] = double(opening.worstMs());
    }
    for (auto _ : state) {
        GapMeter importing;
        if (!w.import(QString::fromStdString(folder.string()))) {
            state.SkipWithError("the import failed");
            return;
        }
        state.counters["gap_ms"] = double(importing.worstMs());
        state.counters["import_ms"] = double(importing.elapsedMs());
        GapMeter scrolling;
        const int rows = table->model()->rowCount();
        for (int step = 0; step <= 50; ++step) {
            const int row = std::min(rows - 1, step * rows / 50);
            table->selectRow(row);
            table->scrollTo(table->model()->index(row, 0));
            QTest::qWait(20);
        }
        state.counters["scroll_gap_ms"] = double(scrolling.worstMs());
        state.counters["demos"] = double(rows);

        sb::TrainingPanel* panel = w.window.training()->panel();
        panel->sizesEdit()->setText("2,3");
        panel->seedsSpin()->setValue(1);
        panel->iterationsSpin()->setValue(200000);  // longer than the measurement: it is stopped
        panel->jobsSpin()->setValue(2);
        GapMeter discovering;
        if (!panel->start() ||
            !QTest::qWaitFor([&] { return panel->overallBar()->value() > 0; }, kTimeoutMs)) {
            state.SkipWithError("the discovery did not start");
            return;
        }
        QTest::qWait(1000);
        state.counters["discovery_gap_ms"] = double(discovering.worstMs());
        panel->stopAndWait();
        std::filesystem::remove_all(panel->folder());
        panel->forgetFolder();
    }
}
BENCHMARK(BM_LargeImportAndScrollEventLoopGap)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One second of a discovery with two jobs (40 demos, sizes 2 and 3, two seeds).
void BM_DiscoveryEventLoopGap(benchmark::State& state) {
    QTemporaryDir data;
    sb::writeKitchenDataset(data.path().toStdString(), 4, 1);
    Window w;
    if (!w.exposed || !w.import(data.path())) {
        state.SkipWithError("no window or no data (run under xvfb-run)");
        return;
    }
    sb::TrainingPanel* panel = w.window.training()->panel();
    panel->sizesEdit()->setText("2,3");
    panel->seedsSpin()->setValue(2);
    panel->iterationsSpin()->setValue(200000);  // longer than the measurement: it is stopped
    panel->latentSpin()->setValue(16);
    panel->jobsSpin()->setValue(2);
    std::vector<double> gaps;
    for (auto _ : state) {
        if (!panel->start() ||
            !QTest::qWaitFor([&] { return panel->overallBar()->value() > 0; }, kTimeoutMs)) {
            state.SkipWithError("the discovery did not start");
            return;
        }
        GapMeter meter;
        QTest::qWait(1000);
        gaps.push_back(double(meter.worstMs()));
        panel->stopAndWait();
        std::filesystem::remove_all(panel->folder());
        panel->forgetFolder();
    }
    state.counters["gap_ms"] = median(gaps);
}
BENCHMARK(BM_DiscoveryEventLoopGap)->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QTemporaryDir settings;
    QStandardPaths::setTestModeEnabled(true);  // unsaved projects discover into a test folder
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
    sb::configureApplication();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
