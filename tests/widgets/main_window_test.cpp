// GUI test of the main window: import, demo list and filter, channel plot, problem list,
// project save/load and the unsaved-changes question. Runs under xvfb-run (label gui).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QChart>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTranslator>
#include <QValueAxis>
#include <cmath>
#include <fstream>

#include "core/project/project.h"
#include "core/render/kitchen_replay.h"
#include "core/render/offscreen_renderer.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/data/channel_plot.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demo_table_model.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/data/problem_table_model.h"
#include "widgets/data/problems_dialog.h"
#include "widgets/planning/goal_edit.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/planning/planning_controller.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"
#include "widgets/shell/qt_text.h"
#include "widgets/shell/recent_files.h"
#include "widgets/shell/shortcuts_dialog.h"
#include "widgets/shell/start_view.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"

namespace {

constexpr int kImportTimeoutMs = 30000;

// A smooth demo: t over `seconds`, x/y on a circle, z rising, gripper closing half-way.
void writeDemo(const QString& file, int samples, double seconds, double phase) {
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
    out.write("t,x,y,z,gripper\n");
    for (int i = 0; i < samples; ++i) {
        const double s = static_cast<double>(i) / (samples - 1);
        out.write(QStringLiteral("%1,%2,%3,%4,%5\n")
                      .arg(s * seconds)
                      .arg(std::cos(phase + 3 * s))
                      .arg(std::sin(phase + 3 * s))
                      .arg(0.2 + 0.1 * s)
                      .arg(s < 0.5 ? 1.0 : 0.0)
                      .toUtf8());
    }
}

// Kitchen-demonstrator-like: reach, grasp, lift and carry, with a wrist turn for some skills.
void writeKitchenDemo(const QString& folder, int index, int baseSamples = 100) {
    QFile out(QStringLiteral("%1/demo_%2.csv").arg(folder).arg(index, 3, 10, QLatin1Char('0')));
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
    out.write("t,x,y,z,qx,qy,qz,qw,gripper\n");
    const int skill = index % 10;
    const int samples = baseSamples + 7 * skill;
    const double seconds = 3.0 + 0.25 * skill;
    const double targetX = 0.3 + 0.05 * (skill % 4), targetY = -0.3 + 0.15 * (skill % 5);
    for (int i = 0; i < samples; ++i) {
        const double s = static_cast<double>(i) / (samples - 1);
        const double ease = s * s * (3 - 2 * s);
        const double turn = skill >= 8 ? 0.6 * std::sin(3.14159 * s) : 0.0;
        out.write(QStringLiteral("%1,%2,%3,%4,%5,%6,0,%7,%8\n")
                      .arg(s * seconds)
                      .arg(0.1 + (targetX - 0.1) * ease + 0.01 * (index / 10))
                      .arg(targetY * ease)
                      .arg(0.45 - 0.2 * std::sin(3.14159 * s) * (skill % 2 ? 1 : 0.5))
                      .arg(std::sin(turn / 2))
                      .arg(0.02 * std::sin(6.28 * s))
                      .arg(std::cos(turn / 2))
                      .arg(skill % 2 == 0 ? (s < 0.55 ? 1.0 : 0.0) : (s < 0.55 ? 0.0 : 1.0))
                      .toUtf8());
    }
}

void writeText(const QString& file, const QByteArray& text) {
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
    out.write(text);
}

bool importAndWait(sb::MainWindow& window, const QString& path) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    window.data()->importPath(path);
    if (!spy.wait(kImportTimeoutMs)) return false;
    return spy.first().first().toBool();
}

QStringList seriesNames(const QChart* chart) {
    QStringList names;
    for (const QAbstractSeries* series : chart->series()) names << series->name();
    return names;
}

}  // namespace

class MainWindowTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void importsFolderIntoList();
    void filterHidesRows();
    void plotShowsSelectedDemosAndChannels();
    void badFileIsListedWithPlace();
    void nothingUsableFailsWithProblem();
    void projectSavesAndLoads();
    void aFailedSaveKeepsTheChangesAndOffersSaveAs();
    void unsavedChangesAreAsked();
    void openingDataAsksWhereItGoes();
    void layoutIsRestoredAndReset();
    void fitsSmallScreens();
    void shortcutsAreListed();
    void importDoesNotBlockTheWindow();
    void importCanBeCancelled();
    void turkishTranslationIsEmbedded();
    void newFromBuiltInKitchen();
    void startPageOffersTheKitchenAndRecentProjects();
    void screenshot();

private:
    QTemporaryDir temp_;
    QString good_;
    QString mixed_;
    QString bad_;
    sb::MainWindow* window_ = nullptr;
};

void MainWindowTest::initTestCase() {
    QVERIFY(temp_.isValid());
    // Never read or overwrite the user's real settings (recent files, layout, language).
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, temp_.filePath("settings"));
    sb::configureApplication();
    // English plural forms ("5 demonstrations") come from the English translation file.
    sb::setLanguageSetting("en");
    sb::installTranslations(*QCoreApplication::instance());

    QDir root(temp_.path());
    QVERIFY(root.mkdir("good") && root.mkdir("mixed") && root.mkdir("bad"));
    good_ = root.filePath("good");
    mixed_ = root.filePath("mixed");
    bad_ = root.filePath("bad");
    for (int i = 0; i < 5; ++i) {
        writeDemo(QStringLiteral("%1/demo_%2.csv").arg(good_).arg(i, 3, 10, QLatin1Char('0')),
                  40 + 10 * i, 2.0 + i, 0.3 * i);
    }
    for (int i = 0; i < 3; ++i) {
        writeDemo(QStringLiteral("%1/demo_%2.csv").arg(mixed_).arg(i, 3, 10, QLatin1Char('0')), 30,
                  1.5, 0.5 * i);
    }
    // Line 3 has a word where the y value should be.
    writeText(mixed_ + "/broken.csv", "t,x,y,z,gripper\n0,1,2,3,1\n0.5,1,oops,3,1\n1,1,2,3,0\n");
    writeText(bad_ + "/only.csv", "t,x\n0,1\n0.5,not-a-number\n");
}

void MainWindowTest::init() {
    window_ = new sb::MainWindow;
    sb::test::quietPrompts(*window_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
}

void MainWindowTest::cleanup() {
    window_->close();
    delete window_;
    window_ = nullptr;
}

void MainWindowTest::importsFolderIntoList() {
    QVERIFY(importAndWait(*window_, good_));
    const sb::DemoTableModel* model = window_->data()->panel()->model();
    QCOMPARE(model->rowCount(), 5);
    QCOMPARE(model->index(0, sb::DemoTableModel::kIdColumn).data().toString(), "demo_000");
    QCOMPARE(model->index(4, sb::DemoTableModel::kIdColumn).data().toString(), "demo_004");
    QCOMPARE(model->index(4, sb::DemoTableModel::kSamplesColumn)
                 .data(sb::DemoTableModel::kSortRole)
                 .toInt(),
             80);
    QCOMPARE(window_->session()->dataset()->channelCount(), 4);
    QCOMPARE(window_->statusBar()->currentMessage(), "Imported 5 demonstrations, 4 channels");
    QVERIFY(window_->logView()->toPlainText().contains("Imported 5 demonstrations"));
    QVERIFY(!window_->data()->problems()->isVisible());
    QVERIFY(window_->session()->isModified());
    // The first demo is selected at once so the plot is not empty.
    QCOMPARE(window_->data()->panel()->selectedDemos(), std::vector<int>{0});
}

void MainWindowTest::filterHidesRows() {
    QVERIFY(importAndWait(*window_, good_));
    sb::DemonstrationsPanel* panel = window_->data()->panel();
    panel->setFilterText("DEMO_003");  // case does not matter
    QCOMPARE(panel->proxy()->rowCount(), 1);
    QCOMPARE(panel->proxy()->index(0, 0).data().toString(), "demo_003");
    panel->setFilterText("demo_00");
    QCOMPARE(panel->proxy()->rowCount(), 5);
    panel->setFilterText("nothing-like-this");
    QCOMPARE(panel->proxy()->rowCount(), 0);
}

void MainWindowTest::plotShowsSelectedDemosAndChannels() {
    QVERIFY(importAndWait(*window_, good_));
    sb::DemonstrationsPanel* panel = window_->data()->panel();
    sb::ChannelPlot* plot = window_->data()->panel()->plot();
    QChart* chart = plot->chart();

    panel->selectDemos({1, 3});
    QCOMPARE(plot->demos(), (std::vector<int>{1, 3}));
    QCOMPARE(plot->shownChannels(), (std::vector<int>{0, 1, 2}));  // x, y, z by default
    // Two lines per channel, and a legend key per channel.
    QCOMPARE(chart->series().size(), 9);
    // Several demos: the legend names each demo once (in its colour), then each channel (in its
    // pen style). (The legend lays its markers out on the next event loop pass, hence QTRY.)
    const auto visibleMarkers = [chart] {
        QStringList labels;
        for (QLegendMarker* marker : chart->legend()->markers()) {
            if (marker->isVisible()) labels << marker->label();
        }
        return labels;
    };
    QTRY_COMPARE(visibleMarkers(), (QStringList{"demo_001", "demo_003", "x", "y", "z"}));

    plot->setChannelShown(3, true);
    QCOMPARE(chart->series().size(), 12);
    QVERIFY(seriesNames(chart).contains("gripper"));

    // One channel: one line per demo, named after it.
    for (int c = 0; c < 3; ++c) plot->setChannelShown(c, false);
    QCOMPARE(seriesNames(chart), (QStringList{"demo_001", "demo_003"}));
    auto* line = qobject_cast<QLineSeries*>(chart->series().at(1));
    QVERIFY(line);
    QCOMPARE(line->count(), 70);      // demo_003 has 70 samples
    QCOMPARE(line->at(69).x(), 5.0);  // and lasts 5 s
    QCOMPARE(line->at(0).y(), 1.0);   // gripper open at the start

    plot->setTimeAxis(sb::ChannelPlot::TimeAxis::Normalized);
    line = qobject_cast<QLineSeries*>(chart->series().at(1));
    QCOMPARE(line->at(69).x(), 1.0);
    auto* x = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
    QVERIFY(x);
    QCOMPARE(x->max(), 1.0);

    panel->selectDemos({});
    QCOMPARE(chart->series().size(), 0);
}

void MainWindowTest::badFileIsListedWithPlace() {
    QVERIFY(importAndWait(*window_, mixed_));
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 3);
    sb::ProblemsDialog* dialog = window_->data()->problems();
    QVERIFY(dialog->isVisible());
    QVERIFY(!dialog->isModal());
    const sb::ProblemTableModel* problems = dialog->model();
    QCOMPARE(problems->errorCount(), 1);
    const int row = 0;  // errors are listed first
    QCOMPARE(problems->index(row, sb::ProblemTableModel::kFileColumn).data().toString(),
             "broken.csv");
    QVERIFY(problems->index(row, sb::ProblemTableModel::kPlaceColumn)
                .data()
                .toString()
                .startsWith("3"));
    QVERIFY(
        !problems->index(row, sb::ProblemTableModel::kMessageColumn).data().toString().isEmpty());
    QVERIFY(dialog->summary().contains("3 demonstrations loaded"));
    QVERIFY(window_->logView()->toPlainText().contains("broken.csv"));
    if (const QByteArray dir = qgetenv("SKILLBENCH_SCREENSHOT_DIR"); !dir.isEmpty()) {
        QVERIFY(dialog->grab().save(QString::fromLocal8Bit(dir) + "/problems_dialog.png"));
    }
}

void MainWindowTest::nothingUsableFailsWithProblem() {
    QVERIFY(importAndWait(*window_, good_));
    QVERIFY(!importAndWait(*window_, bad_));
    // The data loaded before survives a failed import.
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 5);
    QVERIFY(window_->data()->problems()->isVisible());
    QVERIFY(window_->data()->problems()->model()->errorCount() >= 1);
    QVERIFY(window_->statusBar()->currentMessage().contains("Import failed"));
}

void MainWindowTest::projectSavesAndLoads() {
    QVERIFY(importAndWait(*window_, good_));
    const QString file = temp_.filePath("first.sbproj");
    QVERIFY(window_->session()->saveProjectTo(file));
    QVERIFY(QFile::exists(file));
    QVERIFY(!window_->session()->isModified());
    QVERIFY(window_->windowTitle().startsWith("first.sbproj"));

    window_->session()->newProject();
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 0);
    QVERIFY(window_->session()->projectFile().isEmpty());

    QSignalSpy spy(window_->data(), &sb::DataController::importFinished);
    QVERIFY(window_->session()->openProject(file));
    QVERIFY(spy.wait(kImportTimeoutMs));
    QCOMPARE(spy.first().first().toBool(), true);
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 5);
    QCOMPARE(window_->session()->projectFile(), QFileInfo(file).absoluteFilePath());
    QVERIFY(!window_->session()->isModified());  // opening is not a change
    QVERIFY(QSettings()
                .value("recent/projects")
                .toStringList()
                .contains(QFileInfo(file).absoluteFilePath()));

    // A corrupt project is reported, not thrown.
    writeText(temp_.filePath("corrupt.sbproj"), "{ not json");
    QVERIFY(!window_->session()->openProject(temp_.filePath("corrupt.sbproj")));
    QVERIFY(window_->data()->problems()->isVisible());
    QCOMPARE(window_->session()->projectFile(), QFileInfo(file).absoluteFilePath());
}

// The project's folder vanished (a USB stick pulled): the save fails with the path and the
// cause, the window keeps the changes and says so, and Save As puts them somewhere else.
void MainWindowTest::aFailedSaveKeepsTheChangesAndOffersSaveAs() {
    QVERIFY(importAndWait(*window_, good_));
    QDir(temp_.path()).mkdir("stick");
    const QString file = temp_.filePath("stick/kitchen.sbproj");
    QVERIFY(window_->session()->saveProjectTo(file));
    window_->session()->changeProject([](sb::Project& p) { p.labels.push_back({{"skill", 0}}); });
    QVERIFY(window_->session()->isModified());
    QVERIFY(QDir(temp_.filePath("stick")).removeRecursively());

    QStringList errors;
    bool wantSaveAs = false;
    window_->session()->setSaveFailedPrompt([&](const QString& error) {
        errors << error;
        return wantSaveAs;
    });
    QVERIFY(!window_->session()->save());
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors[0].contains(file) && errors[0].contains("No such file or directory"),
             qPrintable(errors[0]));
    QVERIFY(window_->session()->isModified());
    QVERIFY(window_->isWindowModified());
    QVERIFY(window_->statusBar()->currentMessage().contains("Not saved"));

    wantSaveAs = true;
    const QString elsewhere = temp_.filePath("kitchen-rescued.sbproj");
    window_->session()->setSaveAsChooser([&](const QString&) { return elsewhere; });
    QVERIFY(window_->session()->save());
    QCOMPARE(errors.size(), 2);
    QVERIFY(!window_->session()->isModified());
    QCOMPARE(window_->session()->projectFile(), elsewhere);
    QCOMPARE(sb::loadProject(elsewhere.toStdString()).labels.size(), size_t(1));
    window_->session()->setSaveAsChooser({});
}

void MainWindowTest::unsavedChangesAreAsked() {
    int asked = 0;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    window_->session()->setUnsavedChangesPrompt([&] {
        ++asked;
        return answer;
    });
    QVERIFY(window_->close());  // nothing changed: no question
    QCOMPARE(asked, 0);
    window_->show();

    QVERIFY(importAndWait(*window_, good_));
    QVERIFY(window_->session()->isModified());
    QVERIFY(window_->isWindowModified());
    QVERIFY(!window_->close());  // Cancel keeps the window
    QCOMPARE(asked, 1);
    QVERIFY(window_->isVisible());

    const QString file = temp_.filePath("second.sbproj");
    QVERIFY(window_->session()->saveProjectTo(file));
    QVERIFY(window_->close());  // saved: no question
    QCOMPARE(asked, 1);
    window_->show();

    QVERIFY(importAndWait(*window_, mixed_));
    answer = QMessageBox::Save;  // has a file: saves there, then closes
    QVERIFY(window_->close());
    QCOMPARE(asked, 2);
    QVERIFY(!window_->session()->isModified());
    QVERIFY(QFileInfo(file).size() > 0);
}

// With a project holding data, File > Open data asks: Cancel changes nothing, New Project leaves
// the saved project as it was, Replace Data keeps the project but drops all that came from the
// old data (skills, labels, proposals, plans, the replay in the 3D view).
void MainWindowTest::openingDataAsksWhereItGoes() {
    using Target = sb::ProjectHost::DataTarget;
    sb::ProjectSession* session = window_->session();
    QVERIFY(importAndWait(*window_, good_));
    session->changeProject([](sb::Project& p) {
        p.skills = nlohmann::json::array({{{"id", 0}}});
        p.labels = nlohmann::json::array({{{"skill", 0}, {"text", "pick(tomato, pot)"}}});
        sb::LabelProposal proposal;
        proposal.text = "pick(tomato, left of stove)";
        proposal.provider = "offline";
        proposal.time = "2026-12-18T09:00:00Z";
        p.proposals.push_back(proposal);
    });
    window_->planning()->panel()->goalEdit()->setText("at(tomato, pot)");
    QVERIFY(!session->project().plans.empty());
    const QString file = temp_.filePath("asked.sbproj");
    QVERIFY(session->saveProjectTo(file));

    int asked = 0;
    QString askedAbout;
    Target answer = Target::Cancel;
    session->setOpenDataPrompt([&](const QString& source) {
        ++asked;
        askedAbout = source;
        return answer;
    });
    window_->data()->importPath(mixed_);
    QCOMPARE(asked, 1);
    QCOMPARE(askedAbout, mixed_);
    QVERIFY(!window_->data()->isImporting());
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 5);
    QVERIFY(!session->isModified());

    answer = Target::NewProject;
    QVERIFY(importAndWait(*window_, mixed_));
    QCOMPARE(asked, 2);
    QVERIFY(session->projectFile().isEmpty());
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 3);
    QVERIFY(session->project().skills.empty() && session->project().plans.empty());
    QCOMPARE(sb::loadProject(sb::toPath(file)).skills.size(), 1u);  // the saved one untouched

    QSignalSpy opened(window_->data(), &sb::DataController::importFinished);
    QVERIFY(session->openProject(file));
    QVERIFY(opened.wait(kImportTimeoutMs));
    QCOMPARE(window_->planning()->panel()->planCombo()->count(), 1);
    answer = Target::ReplaceData;
    QVERIFY(importAndWait(*window_, mixed_));
    QCOMPARE(asked, 3);
    QCOMPARE(session->projectFile(), QFileInfo(file).absoluteFilePath());
    QVERIFY(session->isModified());
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 3);
    const sb::Project& p = session->project();
    QVERIFY(p.skills.empty() && p.labels.empty() && p.plans.empty() && p.proposals.empty());
    QVERIFY(p.discoveryDir.empty());
    QCOMPARE(sb::toQString(p.datasetSource), QFileInfo(mixed_).absoluteFilePath());
    QVERIFY(window_->planning()->panel()->goalEdit()->text().isEmpty());
    QVERIFY(window_->skills()->panel()->model()->rowCount() == 0);
}

// Dock sizes come back as saved (the window restores them once shown), and View > Reset layout
// brings back every dock at the default sizes.
void MainWindowTest::layoutIsRestoredAndReset() {
    QVERIFY(importAndWait(*window_, good_));
    window_->resize(1500, 950);
    auto* demos = window_->findChild<QDockWidget*>("demonstrationsDock");
    auto* skills = window_->findChild<QDockWidget*>("skillsDock");
    QVERIFY(demos && skills);
    QTRY_COMPARE(window_->width(), 1500);
    window_->resizeDocks({demos, skills}, {540, 340}, Qt::Horizontal);
    QTRY_VERIFY(std::abs(demos->width() - 540) < 12);
    const int savedDemos = demos->width(), savedSkills = skills->width();
    QVERIFY(window_->close());

    sb::MainWindow reopened;
    sb::test::quietPrompts(reopened);
    reopened.show();
    QVERIFY(QTest::qWaitForWindowExposed(&reopened));
    auto* demos2 = reopened.findChild<QDockWidget*>("demonstrationsDock");
    auto* skills2 = reopened.findChild<QDockWidget*>("skillsDock");
    QTRY_VERIFY2(std::abs(demos2->width() - savedDemos) <= 4,
                 qPrintable(QString("%1 vs %2").arg(demos2->width()).arg(savedDemos)));
    QVERIFY2(std::abs(skills2->width() - savedSkills) <= 4,
             qPrintable(QString("%1 vs %2").arg(skills2->width()).arg(savedSkills)));

    skills2->hide();
    auto* reset = reopened.findChild<QAction*>("resetLayoutAction");
    QVERIFY(reset);
    reset->trigger();
    QTRY_VERIFY(skills2->isVisible());
    QTRY_VERIFY2(std::abs(demos2->width() - 460) <= 12,
                 qPrintable(QString::number(demos2->width())));
    reopened.close();
}

// The window fits a 1024 x 640 screen; screenshots at three screen sizes.
void MainWindowTest::fitsSmallScreens() {
    QVERIFY(importAndWait(*window_, good_));
    const QSize least = window_->minimumSizeHint().expandedTo(window_->minimumSize());

    QVERIFY2(least.width() <= 1024 && least.height() <= 640,
             qPrintable(QString("%1 x %2").arg(least.width()).arg(least.height())));
    const QByteArray dir = qgetenv("SKILLBENCH_SCREENSHOT_DIR");
    auto* skills = window_->findChild<QDockWidget*>("skillsDock");
    int lastWidth = 0;
    for (const QSize size : {QSize(1024, 640), QSize(1366, 768), QSize(1920, 1080)}) {
        window_->resize(size);
        QTRY_COMPARE(window_->size(), size);
        // Docks keep their share of a growing window.
        QTest::qWait(100);  // the docks follow the window in the next layout pass
        QTRY_VERIFY2(skills->width() > lastWidth, qPrintable(QString::number(skills->width())));
        lastWidth = skills->width();
        if (!dir.isEmpty()) {
            QTest::qWait(100);
            QVERIFY(window_->grab().save(
                QString::fromLocal8Bit(dir) +
                QString("/window-%1x%2.png").arg(size.width()).arg(size.height())));
        }
    }
}

// Help > Keyboard shortcuts lists what the menus hold, read from them, and the panels' keys.
void MainWindowTest::shortcutsAreListed() {
    QVERIFY(window_->findChild<QAction*>("shortcutsAction"));
    const QString table = sb::shortcutTable(*window_->menuBar());
    for (const char* expected : {"File › Open data folder", "Ctrl+Shift+O", "Edit › Undo",
                                 "Ctrl+Shift+Z", "Space", "Enter"}) {
        QVERIFY2(table.contains(QString::fromUtf8(expected)), expected);
    }
}

void MainWindowTest::importDoesNotBlockTheWindow() {
    QDir root(temp_.path());
    QVERIFY(root.mkpath("large"));
    for (int i = 0; i < 200; ++i) writeKitchenDemo(root.filePath("large"), i, 1000);

    QSignalSpy spy(window_->data(), &sb::DataController::importFinished);
    QElapsedTimer clock;
    clock.start();
    window_->data()->importPath(root.filePath("large"));
    const qint64 returnedAfter = clock.elapsed();
    QCOMPARE(spy.count(), 0);  // it returned before the import finished
    // The busy indicator is hidden only by the finished signal, which needs the event loop.
    auto* busy = window_->findChild<QWidget*>("busyIndicator");
    QVERIFY(busy && busy->isVisible());
    QVERIFY(!window_->findChild<QAction*>("openDataFolderAction")->isEnabled());

    // The event loop runs while the import does; its longest wait is reported, not bounded
    // (speed lives in bench/).
    qint64 last = clock.elapsed(), worstGap = 0;
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, this, [&] {
        ++ticks;
        worstGap = std::max(worstGap, clock.elapsed() - last);
        last = clock.elapsed();
    });
    tick.start(5);
    QVERIFY(spy.wait(kImportTimeoutMs));
    QVERIFY(spy.first().first().toBool());
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 200);
    qInfo(
        "import of 200 demos x 1000 samples: importPath returned after %lld ms, took %lld ms, "
        "longest event-loop gap %lld ms",
        returnedAfter, clock.elapsed(), worstGap);
    QVERIFY2(ticks > 1, qPrintable(QString::number(ticks)));
    QVERIFY(!busy->isVisible());
    QVERIFY(window_->findChild<QAction*>("openDataFolderAction")->isEnabled());
}

// Cancel in the status bar ends an import between two files and keeps the data shown. The first
// file is a named pipe, so the import waits in it until the test has pressed Cancel.
void MainWindowTest::importCanBeCancelled() {
    QVERIFY(importAndWait(*window_, good_));
    const bool modified = window_->session()->isModified();
    QDir root(temp_.path());
    QVERIFY(root.mkpath("piped"));
    const QString pipe = root.filePath("piped/a.csv");
    QCOMPARE(::mkfifo(pipe.toLocal8Bit().constData(), 0600), 0);
    writeDemo(root.filePath("piped/b.csv"), 20, 2.0, 0.0);

    QSignalSpy spy(window_->data(), &sb::DataController::importFinished);
    window_->data()->importPath(root.filePath("piped"));
    auto* cancel = window_->findChild<QToolButton*>("cancelImportButton");
    QVERIFY(cancel && cancel->isVisible());
    if (const QByteArray dir = qgetenv("SKILLBENCH_SCREENSHOT_DIR"); !dir.isEmpty()) {
        QVERIFY(window_->statusBar()->grab().save(QString::fromLocal8Bit(dir) + "/importing.png"));
    }
    QTest::mouseClick(cancel, Qt::LeftButton);
    // Lets the worker finish the first file once it opens it; a worker that saw the cancel
    // before opening it never will (a blocking open would then wait for ever).
    QElapsedTimer waited;
    waited.start();
    int writer = -1;
    while (writer < 0 && spy.count() == 0) {
        if (waited.elapsed() > kImportTimeoutMs) QFAIL("the import hangs");
        writer = ::open(pipe.toLocal8Bit().constData(), O_WRONLY | O_NONBLOCK);
        if (writer < 0) QTest::qWait(10);
    }
    if (writer >= 0) {
        const std::string text = "t,x,y,z,gripper\n0,0.1,0.2,0.3,1\n1,0.2,0.3,0.4,0\n";
        QCOMPARE(::write(writer, text.data(), text.size()), ssize_t(text.size()));
        ::close(writer);
    }
    QVERIFY(spy.count() > 0 || spy.wait(kImportTimeoutMs));
    QCOMPARE(spy.first().first().toBool(), false);
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 5);  // the good folder still
    QCOMPARE(window_->session()->isModified(), modified);
    QVERIFY(!cancel->isVisible());
    QCOMPARE(window_->statusBar()->currentMessage(), QString("Import cancelled."));
    const QString log = window_->logView()->toPlainText();
    QVERIFY2(log.contains("was cancelled; the data shown did not change"), qPrintable(log));
}

void MainWindowTest::turkishTranslationIsEmbedded() {
    QTranslator translator;
    QVERIFY(
        translator.load(QLocale(QLocale::Turkish, QLocale::Turkey), "skillbench", "_", ":/i18n"));
    QCOMPARE(translator.translate("sb::MainWindow", "&File"), "&Dosya");
    QVERIFY(!translator.translate("sb::ChannelPlot", "Normalized time").isEmpty());
}

// Not a check: with SKILLBENCH_SCREENSHOT_DIR set, saves what the window looks like with
// kitchen-like data (40 demos, position + quaternion + gripper), in English and in Turkish.
// File > New from built-in kitchen: one click gives a new user 40 demonstrations.
void MainWindowTest::newFromBuiltInKitchen() {
    const QString dir = QDir(temp_.path()).filePath("builtin-kitchen");
    QSignalSpy spy(window_->data(), &sb::DataController::importFinished);
    window_->session()->newFromKitchen(dir);
    QVERIFY(spy.wait(kImportTimeoutMs));
    QVERIFY(spy.first().first().toBool());
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 40);
    QCOMPARE(window_->session()->dataset()->channelCount(), 9 - 1);  // t is time, 8 channels remain
    QCOMPARE(window_->session()->project().groundTruth,
             std::filesystem::path(dir.toStdString()) / "labels.json");
    QVERIFY(QFileInfo::exists(dir + "/labels.json"));
    QVERIFY(window_->session()->isModified());

    // The selected demo is drawn in 3D and the robot plays it; two demos, two paths.
    QTRY_VERIFY(!window_->robotView()->isLoading());
    sb::RobotViewPanel* view = window_->robotView()->panel();
    QTRY_VERIFY(view && view->replay());
    const auto paths = [&] {
        int n = 0;
        for (const sb::Polyline& p : view->shownScene().polylines) n += p.id.rfind("demo/", 0) == 0;
        return n;
    };
    QCOMPARE(paths(), 1);
    window_->data()->panel()->selectDemos({1, 2});
    QTRY_COMPARE(paths(), 2);  // the arm's IK runs on a worker thread
    const sb::KitchenReplay& replay = *view->replay();
    QVERIFY(replay.hasRobot());
    QVERIFY(replay.unreachableSamples().empty());
    const auto wrist = [&]() -> Eigen::Vector3d {
        for (const sb::Drawable& d : view->shownScene().drawables)
            if (d.id.rfind("robot/wrist_3_link", 0) == 0) return d.pose.translation();
        return Eigen::Vector3d::Constant(-1.0);
    };
    const Eigen::Vector3d atStart = wrist();
    view->timeline()->setTime(0.5);  // normalized: halfway through the demo
    QVERIFY2((wrist() - atStart).norm() > 0.05, "Play moves the robot along the demo");

    // The default camera frames the workspace with the gripper in view; the presets are small
    // buttons over the view and Ctrl+digit shortcuts.
    const sb::Camera& camera = view->view()->camera();
    const auto pixel = sb::projectToPixel(camera, 800, 500, wrist());
    QVERIFY(pixel && pixel->x() > 40 && pixel->x() < 760 && pixel->y() > 25 && pixel->y() < 475);
    QVERIFY((camera.eye - camera.center).normalized().z() > 0.6);  // high: the arm hides less
    auto* bar = view->cameraBar();
    QVERIFY(bar && bar->isVisible());
    QStringList shortcuts;
    for (QAction* a : bar->actions())
        if (!a->shortcut().isEmpty()) shortcuts << a->shortcut().toString();
    QCOMPARE(shortcuts, (QStringList{"Ctrl+1", "Ctrl+2", "Ctrl+3", "Ctrl+4", "Ctrl+0"}));
    auto* top = qobject_cast<QToolButton*>(bar->widgetForAction(bar->actions()[2]));
    QVERIFY(top);
    QTest::mouseClick(top, Qt::LeftButton);
    QVERIFY((view->view()->camera().eye - view->view()->camera().center).normalized().z() > 0.9);
}

// The start page: a button for the built-in kitchen, and the recent projects that still exist,
// each opening with one click.
void MainWindowTest::startPageOffersTheKitchenAndRecentProjects() {
    QVERIFY(importAndWait(*window_, good_));
    const QString file = QFileInfo(temp_.filePath("recent.sbproj")).absoluteFilePath();
    QVERIFY(window_->session()->saveProjectTo(file));
    sb::RecentFiles(QStringLiteral("recent/projects")).add(temp_.filePath("gone.sbproj"));
    window_->session()->newProject();
    auto* start = window_->findChild<sb::StartView*>(QStringLiteral("startView"));
    QVERIFY(start && start->isVisible());
    QVERIFY(window_->findChild<QPushButton*>(QStringLiteral("startKitchen"))->isVisible());
    const QList<QPushButton*> recent = start->recentButtons();
    QVERIFY(!recent.isEmpty());
    QVERIFY2(recent.front()->text().startsWith("recent"), qPrintable(recent.front()->text()));
    for (QPushButton* b : recent) QVERIFY(!b->toolTip().contains("gone.sbproj"));  // not there
    QVERIFY(recent.front()->isVisible());
    QTRY_VERIFY(recent.front()->width() > 0);  // laid out at the next turn of the event loop
    const QString shot = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR");
    if (!shot.isEmpty()) window_->grab().save(shot + "/start_page.png");
    QSignalSpy imported(window_->data(), &sb::DataController::importFinished);
    QTest::mouseClick(recent.front(), Qt::LeftButton);
    QVERIFY(imported.wait(kImportTimeoutMs));
    QCOMPARE(window_->session()->projectFile(), file);
    QCOMPARE(window_->data()->panel()->model()->rowCount(), 5);
}

// Renders the main window the way a user sees it; SKILLBENCH_SCREENSHOT_DIR keeps the PNGs.
void MainWindowTest::screenshot() {
    QString dir = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = temp_.path();
    QDir root(temp_.path());
    window_->resize(1500, 950);
    QSignalSpy spy(window_->data(), &sb::DataController::importFinished);
    window_->session()->newFromKitchen(root.filePath("kitchen"));
    QVERIFY(spy.wait(kImportTimeoutMs));
    window_->data()->panel()->selectDemos({0, 1, 2});
    window_->data()->panel()->plot()->setChannelShown(7, true);
    QTest::qWait(300);
    QVERIFY(window_->grab().save(dir + "/main_window.png"));
    const QImage shot(dir + "/main_window.png");
    QCOMPARE(shot.width(), window_->width());
    window_->session()->newProject();
    QTest::qWait(100);
    QVERIFY(window_->grab().save(dir + "/main_window_empty.png"));

    QTranslator turkish;
    QVERIFY(turkish.load("skillbench_tr", ":/i18n"));
    QCoreApplication::installTranslator(&turkish);
    sb::MainWindow translated;
    translated.resize(1500, 950);
    translated.show();
    QVERIFY(QTest::qWaitForWindowExposed(&translated));
    QVERIFY(importAndWait(translated, root.filePath("kitchen")));
    QTest::qWait(300);
    QVERIFY(translated.grab().save(dir + "/main_window_tr.png"));
    sb::test::quietPrompts(translated);
    QCoreApplication::removeTranslator(&turkish);
}

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
