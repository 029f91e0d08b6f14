// The skillbench main window: the controllers and their docks, the project and its files.
#include "widgets/shell/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QUndoStack>

#include "widgets/data/data_controller.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/data/problems_dialog.h"
#include "widgets/labeling/labeling_controller.h"
#include "widgets/labeling/labeling_panel.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/planning/planning_controller.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/project_session.h"
#include "widgets/shell/start_view.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/training_controller.h"
#include "widgets/training/training_panel.h"

namespace sb {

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
    session_ = new ProjectSession(this, log_);
    ProjectSession& host = *session_;
    robotView_ = new RobotViewController(host, center);
    data_ = new DataController(host, *robotView_, [this] { return training_->isRunning(); }, this);
    skills_ = new SkillsController(host, data_->panel(), *robotView_, undoStack_, this);
    labeling_ = new LabelingController(host, *skills_, *robotView_, undoStack_, this);
    training_ = new TrainingController(host, *skills_, *labeling_, this);
    planning_ = new PlanningController(host, *skills_, *robotView_, undoStack_, this);
    session_->setFeatures({data_, training_, labeling_, planning_});

    connect(startView, &StartView::openFolderRequested, data_,
            &DataController::openFolderWithDialog);
    connect(startView, &StartView::openProjectRequested, session_,
            &ProjectSession::openProjectWithDialog);
    connect(session_, &ProjectSession::dataClosed, this, [this] { showDataset(nullptr); });
    connect(data_, &DataController::importRunning, this, &MainWindow::setImporting);
    connect(data_, &DataController::datasetImported, this, &MainWindow::showDataset);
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

void MainWindow::onRobotLoaded(bool ok) {
    if (ok && robotView_->panel()) skills_->panel()->selectSkill(-1);  // its replay had the old
    planning_->setRobot(robotView_->robot());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!session_->confirmDiscardChanges()) {
        event->ignore();
        return;
    }
    saveLayout();
    planning_->stopAndWait();
    data_->problems()->close();
    event->accept();
}

}  // namespace sb
