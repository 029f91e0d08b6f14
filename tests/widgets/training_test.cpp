// GUI test of skill discovery: the Training panel starts a tiny fold, shows progress,
// cancels, resumes and finishes; the Skills dock fills, a skill highlights its demos and draws
// its band; the project reopens with its skills and without training. Runs under xvfb-run.
#include <QAreaSeries>
#include <QChart>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <filesystem>
#include <fstream>

#include "core/discovery/discovery.h"
#include "core/sim/demonstrator.h"
#include "tests/widgets/gui_test_setup.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/data/channel_plot.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demo_table_model.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/loss_chart.h"
#include "widgets/training/training_controller.h"
#include "widgets/training/training_panel.h"

namespace {

namespace fs = std::filesystem;

// Hang guards, not speed bounds: under the sanitizers a discovery here takes over a minute.
constexpr int kImportTimeoutMs = 120000;
constexpr int kDiscoveryTimeoutMs = 300000;

bool importAndWait(sb::MainWindow& window, const QString& path) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    window.data()->importPath(path);
    return spy.wait(kImportTimeoutMs) && spy.first().first().toBool();
}

bool openAndWait(sb::MainWindow& window, const QString& file) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    return window.session()->openProject(file) && spy.wait(kImportTimeoutMs) &&
           spy.first().first().toBool();
}

// Small enough to finish in a few seconds on a shared 2-core machine, big enough that a run
// lasts long enough to cancel between runs: 2 sizes x 2 seeds, one job.
void setTinySettings(sb::TrainingPanel& panel, int iterations) {
    panel.sizesEdit()->setText("2,3");
    panel.seedsSpin()->setValue(2);
    panel.iterationsSpin()->setValue(iterations);
    panel.latentSpin()->setValue(16);
    panel.jobsSpin()->setValue(1);
}

}  // namespace

class TrainingTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void badSettingsAreNamed();
    void discoversCancelsResumesAndReopens();
    void uncheckedChannelsAreLeftOut();
    void closingDuringDiscoveryAsksAndStops();
    void missingDiscoveryFolderIsAWarning();
    void unreadableReportIsPassedOverAndSaid();

private:
    void startAndFinish(sb::TrainingPanel& panel);

    QTemporaryDir temp_;
    QString data_;
    sb::MainWindow* window_ = nullptr;
};

void TrainingTest::initTestCase() {
    QVERIFY(temp_.isValid());
    sb::test::setUpTestApplication(temp_.filePath("settings"));
    data_ = temp_.filePath("kitchen");
    sb::writeKitchenDataset(data_.toStdString(), 2, 1);  // 10 skills x 2 demos
}

void TrainingTest::init() {
    window_ = new sb::MainWindow;
    sb::test::quietPrompts(*window_);
    window_->training()->setStopPrompt([] { return true; });
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QVERIFY(importAndWait(*window_, data_));
}

void TrainingTest::cleanup() {
    window_->close();
    delete window_;
    window_ = nullptr;
}

void TrainingTest::startAndFinish(sb::TrainingPanel& panel) {
    QVERIFY(panel.start());
    QVERIFY(panel.isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), kDiscoveryTimeoutMs);
    QVERIFY2(panel.statusText().startsWith("Found"), qPrintable(panel.statusText()));
}

void TrainingTest::badSettingsAreNamed() {
    sb::TrainingPanel* panel = window_->training()->panel();
    auto* start = panel->findChild<QWidget*>("startDiscoveryButton");
    QVERIFY(start && start->isEnabled());

    panel->sizesEdit()->setText("2,,3");
    QVERIFY(!start->isEnabled());
    QVERIFY(panel->statusText().startsWith("Sizes:"));
    QVERIFY(!panel->start());

    panel->sizesEdit()->setText("3,3");  // the fold's own check: named, not started
    QVERIFY(!panel->start());
    QVERIFY2(panel->statusText().contains("given twice"), qPrintable(panel->statusText()));

    // More codes than demonstrations: allowed, with a warning.
    const int demos = static_cast<int>(window_->session()->dataset()->demos.size());
    panel->sizesEdit()->setText(QString::number(demos + 1));
    QVERIFY(start->isEnabled());
    QVERIFY2(panel->statusText().startsWith(QString("K = %1 is more than the").arg(demos + 1)),
             qPrintable(panel->statusText()));
    panel->sizesEdit()->setText(QString::number(demos));
    QVERIFY2(panel->statusText().isEmpty(), qPrintable(panel->statusText()));

    panel->sizesEdit()->setText("3");
    for (int i = 0; i < panel->channelList()->count(); ++i)
        panel->channelList()->item(i)->setCheckState(Qt::Unchecked);
    QVERIFY(!panel->start());
    QVERIFY(panel->statusText().contains("channel"));
    QVERIFY(!panel->isRunning());
}

void TrainingTest::discoversCancelsResumesAndReopens() {
    const QString projectFile = temp_.filePath("cancel.sbproj");
    QVERIFY(window_->session()->saveProjectTo(projectFile));
    sb::TrainingPanel* panel = window_->training()->panel();
    setTinySettings(*panel, 1500);

    QVERIFY(panel->start());
    const fs::path folder = temp_.filePath("cancel.discovery").toStdString();
    QCOMPARE(panel->folder(), folder);
    // Progress appears: the overall bar moves, a job row names its run, the chart gets points.
    QTRY_VERIFY_WITH_TIMEOUT(panel->overallBar()->value() > 0, kDiscoveryTimeoutMs);
    QCOMPARE(panel->jobBars().size(), size_t(1));
    QTRY_VERIFY(panel->lossChart()->pointCount(0, sb::LossChart::Kind::Total) > 0);
    QVERIFY(panel->overallBar()->format().contains("ETA"));
    const QString runningShot = sb::test::saveShot(*window_, "training_running.png", temp_.path());
    QVERIFY(!runningShot.isEmpty());

    // Cancel once a run is finished: idle again, the finished runs on disk. (How fast a fold
    // stops is measured in bench/discovery_fold_bench.cpp.)
    QTRY_VERIFY_WITH_TIMEOUT(panel->finishedRuns() >= 1, kDiscoveryTimeoutMs);
    QElapsedTimer clock;
    clock.start();
    panel->cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning(), kDiscoveryTimeoutMs);
    qInfo("cancel: idle after %lld ms", clock.elapsed());
    const sb::DiscoveryReport partial = sb::loadReport(folder / "report.json");
    const auto kept = partial.runs.size();
    QVERIFY2(kept >= 1 && kept < 4, qPrintable(QString::number(kept)));
    QVERIFY(panel->statusText().startsWith("Stopped"));
    QCOMPARE(window_->skills()->panel()->model()->rowCount(), 0);
    QVERIFY(!window_->session()->isModified());  // nothing was discovered yet

    // Start again: same folder, continued, and finished.
    startAndFinish(*panel);
    QCOMPARE(panel->folder(), folder);
    QVERIFY(window_->logView()->toPlainText().contains(
        QStringLiteral("Continuing the discovery in %1: %2 of 4 runs are done")
            .arg(QString::fromStdString(folder.string()))
            .arg(kept)));
    const sb::DiscoveryReport done = sb::loadReport(folder / "report.json");
    QCOMPARE(done.runs.size(), size_t(4));
    for (size_t i = 0; i < kept; ++i) {  // the kept runs were not trained again
        QCOMPARE(done.runs[i].seed, partial.runs[i].seed);
        QCOMPARE(done.runs[i].seconds, partial.runs[i].seconds);
    }
    QVERIFY(fs::exists(folder / "skills.model"));
    QCOMPARE(window_->session()->project().discoveryDir, folder);
    QVERIFY(window_->session()->isModified());

    // The Skills dock: one row per skill, the summary names the selected run.
    sb::SkillsPanel* skills = window_->skills()->panel();
    const int rows = skills->model()->rowCount();
    QCOMPARE(rows, static_cast<int>(done.skills.size()));
    QVERIFY(rows >= 2 && rows <= 3);
    QVERIFY2(skills->summary().contains("from K = "), qPrintable(skills->summary()));
    QCOMPARE(skills->model()->index(0, sb::SkillTableModel::kDemosColumn).data().toInt(),
             static_cast<int>(done.skills[0].members.size()));

    // Selecting a skill selects its demos and draws its band over them.
    skills->selectSkill(0);
    std::vector<int> members;
    for (const std::string& id : done.skills[0].members)
        members.push_back(static_cast<int>(window_->session()->dataset()->find(id) -
                                           window_->session()->dataset()->demos.data()));
    std::sort(members.begin(), members.end());
    QCOMPARE(window_->data()->panel()->selectedDemos(), members);
    sb::ChannelPlot* plot = window_->data()->panel()->plot();
    QVERIFY(plot->band().has_value());
    int areas = 0;
    for (QAbstractSeries* series : plot->chart()->series())
        areas += qobject_cast<QAreaSeries*>(series) ? 1 : 0;
    QCOMPARE(areas, static_cast<int>(plot->shownChannels().size()));
    // ... and the 3D view replays its decoded mean.
    QVERIFY(window_->robotView()->panel() && window_->robotView()->panel()->replay());
    QCOMPARE(window_->robotView()->panel()->replay()->samples(),
             static_cast<size_t>(skills->skills()[0].decoded.times.size()));
    // View > Camera > Top looks down on the kitchen.
    auto* top = window_->findChild<QAction*>(QStringLiteral("cameraPreset1"));
    QVERIFY(top && top->isEnabled());
    top->trigger();
    const sb::Camera camera = window_->robotView()->panel()->view()->camera();
    QVERIFY((camera.eye - camera.center).normalized().z() > 0.9);
    QVERIFY(!sb::test::saveShot(*window_, "skills_selected.png", temp_.path()).isEmpty());

    // Picking other demos leaves the skill.
    const int other = members.front() == 0 ? 1 : 0;
    window_->data()->panel()->selectDemos({other});
    QVERIFY(!plot->band().has_value());
    QCOMPARE(skills->selectedSkill(), -1);

    // Saved and reopened: the skills come back from the folder, nothing trains.
    QVERIFY(window_->session()->saveProjectTo(projectFile));
    const auto written = fs::last_write_time(folder / "report.json");
    sb::MainWindow reopened;
    sb::test::quietPrompts(reopened);
    reopened.show();
    QVERIFY(openAndWait(reopened, projectFile));
    QCOMPARE(reopened.session()->project().discoveryDir, folder);
    QCOMPARE(reopened.skills()->panel()->model()->rowCount(), rows);
    QCOMPARE(reopened.skills()->panel()->summary(), skills->summary());
    QVERIFY(!reopened.training()->panel()->isRunning());
    QVERIFY(!reopened.session()->isModified());
    QCOMPARE(fs::last_write_time(folder / "report.json"), written);
    // The Training dock tells of the saved discovery: its settings, loss curves and summary.
    sb::TrainingPanel* again = reopened.training()->panel();
    QVERIFY2(again->statusText().startsWith("Saved discovery: "), qPrintable(again->statusText()));
    QVERIFY2(again->statusText().contains(QStringLiteral("K = %1").arg(done.count.size)),
             qPrintable(again->statusText()));
    QCOMPARE(again->iterationsSpin()->value(), 1500);
    QCOMPARE(again->seedsSpin()->value(), panel->seedsSpin()->value());
    QCOMPARE(again->sizesEdit()->text(), panel->sizesEdit()->text());
    for (int run = 0; run < 4; ++run)
        QVERIFY(again->lossChart()->pointCount(run, sb::LossChart::Kind::Total) > 0);
    QVERIFY(again->overallBar()->format().contains("4 of 4 runs"));
    QVERIFY(!sb::test::saveShot(reopened, "training_reopened.png", temp_.path()).isEmpty());
    reopened.skills()->panel()->selectSkill(rows - 1);
    QVERIFY(reopened.data()->panel()->plot()->band().has_value());

    // A corrupt model: a warning naming the file, the demos still load.
    std::ofstream(folder / "selected.model", std::ios::binary) << "not a model";
    sb::MainWindow broken;
    sb::test::quietPrompts(broken);
    QVERIFY(openAndWait(broken, projectFile));
    QCOMPARE(broken.data()->panel()->model()->rowCount(), 20);
    QCOMPARE(broken.skills()->panel()->model()->rowCount(), 0);
    QVERIFY(broken.logView()->toPlainText().contains("selected.model"));
}

void TrainingTest::uncheckedChannelsAreLeftOut() {
    sb::TrainingPanel* panel = window_->training()->panel();
    setTinySettings(*panel, 300);
    panel->sizesEdit()->setText("3");
    panel->seedsSpin()->setValue(1);
    for (int i = 3; i < panel->channelList()->count(); ++i)  // keep x, y, z
        panel->channelList()->item(i)->setCheckState(Qt::Unchecked);
    startAndFinish(*panel);
    // Not saved: the folder is a fresh one under the application's data folder.
    const QString appData = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QVERIFY(QString::fromStdString(panel->folder().string()).startsWith(appData + "/discovery/"));
    const sb::DiscoveryReport report = sb::loadReport(panel->folder() / "report.json");
    QCOMPARE(report.channels, (std::vector<std::string>{"x", "y", "z"}));
    QVERIFY(window_->skills()->panel()->model()->rowCount() > 0);
    window_->skills()->panel()->selectSkill(0);
    QCOMPARE(window_->data()->panel()->plot()->band()->channels, report.channels);
    fs::remove_all(panel->folder());
}

void TrainingTest::closingDuringDiscoveryAsksAndStops() {
    QVERIFY(window_->session()->saveProjectTo(temp_.filePath("close.sbproj")));
    sb::TrainingPanel* panel = window_->training()->panel();
    setTinySettings(*panel, 200000);  // far longer than the test: it must be stopped
    panel->jobsSpin()->setValue(2);
    QVERIFY(panel->start());
    QTRY_VERIFY_WITH_TIMEOUT(panel->overallBar()->value() > 0, kDiscoveryTimeoutMs);
    QCOMPARE(panel->jobBars().size(), size_t(2));

    // Two trainers on two cores, and the event loop still runs: progress is throttled and queued.
    QElapsedTimer loop;
    loop.start();
    qint64 last = 0, worstGap = 0;
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, this, [&] {
        ++ticks;
        worstGap = std::max(worstGap, loop.elapsed() - last);
        last = loop.elapsed();
    });
    tick.start(5);
    QTest::qWait(1000);
    tick.stop();
    qInfo("discovery with 2 jobs: longest event-loop gap over 1 s: %lld ms", worstGap);
    QVERIFY2(ticks > 1, qPrintable(QString::number(ticks)));
    QVERIFY(panel->isRunning());

    int asked = 0;
    bool answer = false;
    window_->training()->setStopPrompt([&] {
        ++asked;
        return answer;
    });
    QVERIFY(!window_->close());  // "no": keeps running, the window stays
    QCOMPARE(asked, 1);
    QVERIFY(panel->isRunning());

    answer = true;
    QElapsedTimer clock;
    clock.start();
    QVERIFY(window_->close());
    qInfo("closing during discovery: stopped and joined in %lld ms", clock.elapsed());
    QVERIFY(clock.elapsed() < 1000);
    QCOMPARE(asked, 2);
    QVERIFY(!panel->isRunning());
    QVERIFY(fs::exists(panel->folder() / "report.json"));
    QVERIFY(window_->logView()->toPlainText().contains("Discovery stopped after"));
}

void TrainingTest::missingDiscoveryFolderIsAWarning() {
    const QString file = temp_.filePath("missing.sbproj");
    QVERIFY(window_->session()->saveProjectTo(file));
    QFile in(file);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QByteArray text = in.readAll();
    in.close();
    text.replace("\"discovery\": null", "\"discovery\": \"gone.discovery\"");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
    out.write(text);
    out.close();

    QVERIFY(openAndWait(*window_, file));
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 20);
    QCOMPARE(window_->skills()->panel()->model()->rowCount(), 0);
    const QString log = window_->logView()->toPlainText();
    QVERIFY2(log.contains("gone.discovery/report.json"), qPrintable(log));
}

// A folder whose report cannot be read is left as it is: the discovery goes to a sibling, and
// the log says which folder was passed over and why.
void TrainingTest::unreadableReportIsPassedOverAndSaid() {
    const QString file = temp_.filePath("broken.sbproj");
    QVERIFY(window_->session()->saveProjectTo(file));
    const fs::path base = temp_.filePath("broken.discovery").toStdString();
    fs::create_directories(base);
    { std::ofstream(base / "report.json") << "{ not json"; }
    sb::TrainingPanel* panel = window_->training()->panel();
    setTinySettings(*panel, 300);
    panel->sizesEdit()->setText("3");
    panel->seedsSpin()->setValue(1);
    startAndFinish(*panel);
    QCOMPARE(panel->folder(), fs::path(base.string() + "-2"));
    const QString log = window_->logView()->toPlainText();
    QVERIFY2(log.contains("Not continued: " + QString::fromStdString(base.string()) +
                          " holds a report that cannot be read"),
             qPrintable(log));
    std::ifstream kept(base / "report.json");
    QCOMPARE(std::string(std::istreambuf_iterator<char>(kept), {}), std::string("{ not json"));
}

QTEST_MAIN(TrainingTest)
#include "training_test.moc"
