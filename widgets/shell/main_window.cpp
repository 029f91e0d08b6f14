// The skillbench main window: docks, import on a worker thread, project open/save.
#include "widgets/shell/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QUndoStack>

#include "core/util/diagnostic.h"
#include "widgets/shell/app_settings.h"
#include "widgets/data/channel_plot.h"
#include "widgets/data/channels_dialog.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/shell/problem_table_model.h"
#include "widgets/shell/problems_dialog.h"
#include "widgets/shell/qt_text.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/shell/start_view.h"
#include "widgets/training/training_panel.h"

namespace sb {
namespace {
constexpr int kStatusTimeoutMs = 8000;
// The built-in dataset: the paper's ten kitchen skills, four demonstrations each.
constexpr int kKitchenDemosPerSkill = 4;
constexpr std::uint64_t kKitchenSeed = 1;
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      watcher_(new QFutureWatcher<ImportOutcome>(this)),
      undoStack_(new QUndoStack(this)),
      robotWatcher_(new QFutureWatcher<RobotLoadOutcome>(this)) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/skillbench.svg")));
    setAcceptDrops(true);
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);

    startView_ = new StartView(this);
    center_ = new QStackedWidget(this);
    center_->addWidget(startView_);
    setCentralWidget(center_);
    connect(startView_, &StartView::openFolderRequested, this,
            &MainWindow::openDataFolderWithDialog);
    connect(startView_, &StartView::openProjectRequested, this, &MainWindow::openProjectWithDialog);
    problems_ = new ProblemsDialog(this);
    connect(watcher_, &QFutureWatcher<ImportOutcome>::finished, this, &MainWindow::finishImport);
    connect(robotWatcher_, &QFutureWatcher<RobotLoadOutcome>::finished, this,
            &MainWindow::finishRobotLoad);

    createDocks();
    createMenus();
    createStatusBar();
    restoreLayout();
    updateTitle();
    beginRobotLoad(robotFileSetting(), false);  // the robot of the last session, errors and all
}

MainWindow::~MainWindow() = default;

DemoTableModel* MainWindow::demoModel() const { return demos_->model(); }

ChannelPlot* MainWindow::channelPlot() const { return demos_->plot(); }

void MainWindow::createDocks() {
    demos_ = new DemonstrationsPanel(this);
    auto* demoDock = new QDockWidget(tr("Demonstrations"), this);
    demoDock->setObjectName(QStringLiteral("demonstrationsDock"));
    demoDock->setWidget(demos_);
    addDockWidget(Qt::LeftDockWidgetArea, demoDock);

    log_ = new LogView(this);
    auto* logDock = new QDockWidget(tr("Log"), this);
    logDock->setObjectName(QStringLiteral("logDock"));
    logDock->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, logDock);
    createDiscoveryDocks(logDock);
    auto* trainingDock = findChild<QDockWidget*>(QStringLiteral("trainingDock"));
    createLabelingDock(trainingDock);
    createPlanDock(trainingDock);
    trainingDock->raise();
}

void MainWindow::createStatusBar() {
    busyLabel_ = new QLabel(this);
    busyLabel_->setObjectName(QStringLiteral("busyLabel"));
    busyBar_ = new QProgressBar(this);
    busyBar_->setObjectName(QStringLiteral("busyIndicator"));
    busyBar_->setRange(0, 0);  // no total is known: an indeterminate "working" bar
    busyBar_->setMaximumWidth(140);
    busyBar_->setMaximumHeight(statusBar()->fontMetrics().height() + 4);
    statusBar()->addPermanentWidget(busyLabel_);
    statusBar()->addPermanentWidget(busyBar_);
    setImporting(false);
    statusBar()->showMessage(tr("Ready. Open a data folder or drop one onto the window."));
}

void MainWindow::log(LogView::Level level, const QString& text) { log_->addMessage(level, text); }

void MainWindow::importPath(const QString& path) {
    beginImport(std::filesystem::absolute(toPath(path)), {}, false);
}

void MainWindow::newFromKitchen(const QString& dir) {
    const std::filesystem::path target = std::filesystem::absolute(toPath(dir));
    newProject();
    beginImport(target, {}, false, startKitchenImport(target, kKitchenDemosPerSkill, kKitchenSeed));
}

bool MainWindow::isImporting() const { return watcher_->isRunning(); }

void MainWindow::beginImport(const std::filesystem::path& source, const ImportOptions& options,
                             bool forProject, QFuture<ImportOutcome> future) {
    if (isImporting()) {
        statusBar()->showMessage(tr("An import is already running; wait for it to finish."),
                                 kStatusTimeoutMs);
        return;
    }
    // The discovery would finish for data the window no longer shows.
    if (training_->isRunning()) {
        statusBar()->showMessage(tr("A discovery is running; cancel it before loading other data."),
                                 kStatusTimeoutMs);
        return;
    }
    pendingOptions_ = options;
    pendingForProject_ = forProject;
    const QString name = toQString(source.filename());
    log(LogView::Level::Info, tr("Importing %1 …").arg(toQString(source)));
    setImporting(true, tr("Importing %1 …").arg(name));
    watcher_->setFuture(future.isValid() ? future : sb::startImport(source, options));
}

void MainWindow::setImporting(bool importing, const QString& what) {
    busyLabel_->setText(what);
    busyLabel_->setVisible(importing);
    busyBar_->setVisible(importing);
    for (QAction* action : blockedWhileImporting_) action->setEnabled(!importing);
}

void MainWindow::finishImport() {
    const ImportOutcome outcome = watcher_->result();
    setImporting(false);
    const int loaded = outcome.ok() ? static_cast<int>(outcome.dataset->demos.size()) : 0;
    reportProblems(outcome, loaded);
    if (!outcome.ok()) {
        log(LogView::Level::Error,
            tr("Nothing was imported from %1.").arg(toQString(outcome.source)));
        statusBar()->showMessage(tr("Import failed: see the problem list."), kStatusTimeoutMs);
        emit importFinished(false);
        return;
    }
    showDataset(outcome.dataset);
    const int channels = outcome.dataset->channelCount();
    const QString done = tr("Imported %n demonstration(s)", nullptr, loaded) +
                         QStringLiteral(", ") + tr("%n channel(s)", nullptr, channels);
    log(LogView::Level::Info, tr("%1 from %2 in %3 s.")
                                  .arg(done, toQString(outcome.source))
                                  .arg(outcome.seconds, 0, 'f', 2));
    statusBar()->showMessage(done, kStatusTimeoutMs);
    log(LogView::Level::Info, toQString(describePoseMap(outcome.dataset->poseMap)));
    if (!outcome.problems.empty() && !problems_->isVisible()) {
        log(LogView::Level::Info, tr("See View › Import problems for the full list."));
    }
    if (!pendingForProject_) {
        recentData_.add(toQString(outcome.source));
        project_.datasetSource = outcome.source;
        project_.importOptions = pendingOptions_;
        // The map as decided, so reopening the project reads the columns alike.
        project_.importOptions.pose = poseMapSpecOf(outcome.dataset->poseMap);
        project_.groundTruth = outcome.groundTruth;
        // Skills found in other data do not describe these demonstrations.
        project_.discoveryDir.clear();
        training_->forgetFolder();
        setModified(true);
    }
    training_->setGroundTruth(project_.groundTruth);
    if (pendingForProject_) loadDiscovery();
    if ((channels_ && channels_->isVisible()) ||
        (!pendingForProject_ && needsChannelsStep(dataset_->poseMap)))
        showChannels();
    rebuildRecentMenu();
    emit importFinished(true);
}

void MainWindow::reportProblems(const ImportOutcome& outcome, int loaded) {
    int errors = 0;
    for (const Diagnostic& problem : outcome.problems) {
        const bool error = problem.severity == Severity::Error;
        errors += error ? 1 : 0;
        // The level prefix says error/warning; Diagnostic::text() would say it twice.
        log(error ? LogView::Level::Error : LogView::Level::Warning,
            ProblemTableModel::lineText(problem));
    }
    problems_->setProblems(outcome.source, loaded, outcome.problems);
    // Skipped files interrupt: the user must know data is missing. Warnings alone only inform,
    // and stay one click away (View > Import problems).
    if (errors > 0) {
        problems_->show();
        problems_->raise();
    }
}

void MainWindow::showDataset(std::shared_ptr<const Dataset> dataset) {
    stopLabeling();  // its skills are going away
    dataset_ = std::move(dataset);
    demos_->setDataset(dataset_);
    training_->setDataset(dataset_);
    skills_->clear();
    if (!dataset_) {
        center_->setCurrentWidget(startView_);
        return;
    }
    showKitchenView();
}

void MainWindow::newProject() {
    stopDiscoveryForNewProject();
    project_ = Project{};
    restoreProposals();
    restorePlans();
    projectFile_.clear();
    showDataset(nullptr);
    problems_->setProblems({}, 0, {});
    setModified(false);
    statusBar()->clearMessage();
    log(LogView::Level::Info, tr("New project."));
}

bool MainWindow::openProject(const QString& file) {
    Project loaded;
    try {
        loaded = loadProject(toPath(file));
    } catch (const InputError& e) {
        ImportOutcome failed;
        failed.source = toPath(file);
        failed.problems.push_back(e.diagnostic());
        reportProblems(failed, 0);
        statusBar()->showMessage(tr("Could not open the project: see the problem list."),
                                 kStatusTimeoutMs);
        return false;
    }
    stopDiscoveryForNewProject();
    project_ = std::move(loaded);
    restoreProposals();
    projectFile_ = QFileInfo(file).absoluteFilePath();
    restorePlans();
    showDataset(nullptr);
    setModified(false);
    recentProjects_.add(projectFile_);
    rebuildRecentMenu();
    log(LogView::Level::Info, tr("Opened project %1.").arg(projectFile_));
    if (!project_.datasetSource.empty()) {
        beginImport(project_.datasetSource, project_.importOptions, true);
    }
    return true;
}

bool MainWindow::saveProjectTo(const QString& file) {
    if (dataset_) project_.datasetSource = dataset_->source;
    try {
        saveProject(project_, toPath(file));
    } catch (const std::exception& e) {
        log(LogView::Level::Error, toQString(std::string(e.what())));
        QMessageBox::warning(this, tr("Save project"),
                             tr("The project could not be saved:\n%1").arg(e.what()));
        return false;
    }
    projectFile_ = QFileInfo(file).absoluteFilePath();
    setModified(false);
    recentProjects_.add(projectFile_);
    rebuildRecentMenu();
    log(LogView::Level::Info, tr("Saved project %1.").arg(projectFile_));
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(file).fileName()), kStatusTimeoutMs);
    return true;
}

bool MainWindow::confirmDiscardChanges() {
    if (!confirmStopDiscovery()) return false;
    if (!modified_) return true;
    const QMessageBox::StandardButton answer =
        savePrompt_ ? savePrompt_()
                    : QMessageBox::question(
                          this, tr("Unsaved changes"),
                          tr("The project has changed since it was last saved. Save it first?"),
                          QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                          QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::setModified(bool modified) {
    modified_ = modified;
    updateTitle();
}

void MainWindow::updateTitle() {
    const QString name =
        projectFile_.isEmpty() ? tr("Untitled project") : QFileInfo(projectFile_).fileName();
    setWindowTitle(tr("%1[*] — skillbench").arg(name));
    setWindowModified(modified_);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!confirmDiscardChanges()) {
        event->ignore();
        return;
    }
    saveLayout();
    plan_->stopAndWait();
    problems_->close();
    event->accept();
}

}  // namespace sb
