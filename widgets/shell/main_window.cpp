// The skillbench main window: the controllers and their docks, the project and its files.
#include "widgets/shell/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QUndoStack>

#include "core/util/diagnostic.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/data/problems_dialog.h"
#include "widgets/labeling/labeling_controller.h"
#include "widgets/labeling/labeling_panel.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/planning/planning_controller.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/qt_text.h"
#include "widgets/shell/recent_files.h"
#include "widgets/shell/start_view.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/training_controller.h"
#include "widgets/training/training_panel.h"

namespace sb {
namespace {
constexpr int kStatusTimeoutMs = 8000;
// The built-in dataset: the paper's ten kitchen skills, four demonstrations each.
constexpr int kKitchenDemosPerSkill = 4;
constexpr std::uint64_t kKitchenSeed = 1;
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), undoStack_(new QUndoStack(this)) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/skillbench.svg")));
    setAcceptDrops(true);
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    createControllers();
    createDocks();
    createMenus();
    createStatusBar();
    restoreLayout();
    setModified(false);
    // The robot of the last session, errors and all.
    robotView_->loadRobot(robotFileSetting(), false);
}

MainWindow::~MainWindow() = default;

// Each controller gets the ones whose panels it feeds; the window wires what crosses them.
void MainWindow::createControllers() {
    auto* center = new QStackedWidget(this);
    auto* startView = new StartView(center);
    center->addWidget(startView);
    setCentralWidget(center);
    log_ = new LogView(this);
    robotView_ = new RobotViewController(*this, center);
    data_ = new DataController(
        *this, *robotView_, [this] { return training_->isRunning(); }, this);
    skills_ = new SkillsController(*this, data_->panel(), *robotView_, undoStack_, this);
    labeling_ = new LabelingController(*this, *skills_, *robotView_, undoStack_, this);
    training_ = new TrainingController(*this, *skills_, *labeling_, this);
    planning_ = new PlanningController(*this, *skills_, *robotView_, undoStack_, this);

    connect(startView, &StartView::openFolderRequested, data_,
            &DataController::openFolderWithDialog);
    connect(startView, &StartView::openProjectRequested, this, &MainWindow::openProjectWithDialog);
    connect(data_, &DataController::importRunning, this, &MainWindow::setImporting);
    connect(data_, &DataController::datasetImported, this, &MainWindow::showDataset);
    connect(data_, &DataController::imported, this, &MainWindow::dataImported);
    connect(data_, &DataController::importFinished, this, &MainWindow::importFinished);
    connect(robotView_, &RobotViewController::robotLoaded, this, &MainWindow::onRobotLoaded);
}

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& title, const char* name,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(QString::fromLatin1(name));
    dock->setWidget(panel);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::createDocks() {
    addDock(data_->panel(), tr("Demonstrations"), "demonstrationsDock", Qt::LeftDockWidgetArea);
    QDockWidget* logDock = addDock(log_, tr("Log"), "logDock", Qt::BottomDockWidgetArea);
    addDock(skills_->panel(), tr("Skills"), "skillsDock", Qt::RightDockWidgetArea);
    QDockWidget* training =
        addDock(training_->panel(), tr("Training"), "trainingDock", Qt::BottomDockWidgetArea);
    tabifyDockWidget(training, logDock);
    tabifyDockWidget(training, addDock(labeling_->panel(), tr("Labeling"), "labelingDock",
                                       Qt::BottomDockWidgetArea));
    tabifyDockWidget(training,
                     addDock(planning_->panel(), tr("Plan"), "planDock", Qt::BottomDockWidgetArea));
    training->raise();
}

void MainWindow::createStatusBar() {
    busy_ = new QWidget(this);
    auto* layout = new QHBoxLayout(busy_);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* label = new QLabel(busy_);
    label->setObjectName(QStringLiteral("busyLabel"));
    auto* bar = new QProgressBar(busy_);
    bar->setObjectName(QStringLiteral("busyIndicator"));
    bar->setRange(0, 0);  // no total is known: an indeterminate "working" bar
    bar->setMaximumWidth(140);
    bar->setMaximumHeight(statusBar()->fontMetrics().height() + 4);
    layout->addWidget(label);
    layout->addWidget(bar);
    statusBar()->addPermanentWidget(busy_);
    setImporting(false, {});
    statusBar()->showMessage(tr("Ready. Open a data folder or drop one onto the window."));
}

void MainWindow::setImporting(bool importing, const QString& what) {
    busy_->findChild<QLabel*>()->setText(what);
    busy_->setVisible(importing);
    for (QAction* action : blockedWhileImporting_) action->setEnabled(!importing);
}

void MainWindow::changeProject(const std::function<void(Project&)>& edit) {
    edit(project_);
    setModified(true);
}

void MainWindow::log(LogView::Level level, const QString& text) { log_->addMessage(level, text); }

void MainWindow::showStatus(const QString& text) {
    statusBar()->showMessage(text, kStatusTimeoutMs);
}

const Dataset* MainWindow::dataset() const { return data_->dataset().get(); }

void MainWindow::importPath(const QString& path) {
    data_->beginImport(std::filesystem::absolute(toPath(path)), {}, false);
}

void MainWindow::newFromKitchen(const QString& dir) {
    const std::filesystem::path target = std::filesystem::absolute(toPath(dir));
    newProject();
    data_->beginImport(target, {}, false,
                       startKitchenImport(target, kKitchenDemosPerSkill, kKitchenSeed));
}

bool MainWindow::isImporting() const { return data_->isImporting(); }

void MainWindow::showDataset(std::shared_ptr<const Dataset> dataset) {
    labeling_->stop();  // its skills are going away
    data_->setDataset(dataset);
    training_->setDataset(dataset);
    skills_->clear();
    if (dataset) {
        robotView_->show();
    } else {
        auto* center = static_cast<QStackedWidget*>(centralWidget());
        center->setCurrentIndex(0);  // the start view
    }
}

void MainWindow::dataImported(const std::filesystem::path& source, bool forProject) {
    if (!forProject) recent_->add(toQString(source), false);
    training_->dataImported(forProject);
}

void MainWindow::newProject() {
    training_->stopForNewProject();
    project_ = Project{};
    labeling_->restoreProposals();
    planning_->restorePlans();
    projectFile_.clear();
    showDataset(nullptr);
    data_->problems()->setProblems({}, 0, {});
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
        data_->reportProblems(failed, 0);
        showStatus(tr("Could not open the project: see the problem list."));
        return false;
    }
    training_->stopForNewProject();
    project_ = std::move(loaded);
    labeling_->restoreProposals();
    projectFile_ = QFileInfo(file).absoluteFilePath();
    planning_->restorePlans();
    showDataset(nullptr);
    setModified(false);
    recent_->add(projectFile_, true);
    log(LogView::Level::Info, tr("Opened project %1.").arg(projectFile_));
    if (!project_.datasetSource.empty()) {
        data_->beginImport(project_.datasetSource, project_.importOptions, true);
    }
    return true;
}

bool MainWindow::saveProjectTo(const QString& file) {
    if (dataset()) project_.datasetSource = dataset()->source;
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
    recent_->add(projectFile_, true);
    log(LogView::Level::Info, tr("Saved project %1.").arg(projectFile_));
    showStatus(tr("Saved %1").arg(QFileInfo(file).fileName()));
    return true;
}

bool MainWindow::confirmDiscardChanges() {
    if (!training_->confirmStop()) return false;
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
    const QString name =
        projectFile_.isEmpty() ? tr("Untitled project") : QFileInfo(projectFile_).fileName();
    setWindowTitle(tr("%1[*] — skillbench").arg(name));
    setWindowModified(modified_);
}

void MainWindow::loadRobot(const QString& file) { robotView_->loadRobot(file, true); }

bool MainWindow::isLoadingRobot() const { return robotView_->isLoading(); }

std::shared_ptr<const RobotModel> MainWindow::robot() const { return robotView_->robot(); }

void MainWindow::onRobotLoaded(bool ok) {
    if (ok && robotView_->panel()) skills_->panel()->selectSkill(-1);  // its replay had the old
    planning_->setRobot(robotView_->robot());
    emit robotLoaded(ok);
}

void MainWindow::setStopDiscoveryPrompt(StopPrompt prompt) {
    training_->setStopPrompt(std::move(prompt));
}

DemonstrationsPanel* MainWindow::demonstrationsPanel() const { return data_->panel(); }
DemoTableModel* MainWindow::demoModel() const { return data_->panel()->model(); }
ChannelPlot* MainWindow::channelPlot() const { return data_->panel()->plot(); }
ProblemsDialog* MainWindow::problemsDialog() const { return data_->problems(); }
ChannelsDialog* MainWindow::channelsDialog() const { return data_->channels(); }
RobotViewPanel* MainWindow::robotPanel() const { return robotView_->panel(); }
TrainingPanel* MainWindow::trainingPanel() const { return training_->panel(); }
SkillsPanel* MainWindow::skillsPanel() const { return skills_->panel(); }
LabelingPanel* MainWindow::labelingPanel() const { return labeling_->panel(); }

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!confirmDiscardChanges()) {
        event->ignore();
        return;
    }
    saveLayout();
    planning_->stopAndWait();
    data_->problems()->close();
    event->accept();
}

}  // namespace sb
