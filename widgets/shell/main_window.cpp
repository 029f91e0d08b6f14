// The skillbench main window: the controllers, their docks and the menus.
#include "widgets/shell/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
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
#include "widgets/authoring/author_panel.h"
#include "widgets/authoring/authoring_controller.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/busy_indicator.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/project_session.h"
#include "widgets/shell/settings_dialog.h"
#include "widgets/shell/shortcuts_dialog.h"
#include "widgets/shell/start_view.h"
#include "widgets/shell/window_layout.h"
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
    busy_ = new BusyIndicator(this);
    statusBar()->addPermanentWidget(busy_);
    createControllers();
    createDocks();
    layout_ = new WindowLayout(*this);  // the docks as createDocks placed them: the default
    createMenus();
    statusBar()->showMessage(tr("Ready. Open a data folder or drop one onto the window."));
    layout_->restore();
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
    data_ = new DataController(
        host, *robotView_, [this] { return training_->isRunning(); }, this);
    skills_ = new SkillsController(host, data_->panel(), *robotView_, undoStack_, this);
    labeling_ = new LabelingController(host, *skills_, *robotView_, undoStack_, this);
    training_ = new TrainingController(host, *skills_, *labeling_, this);
    planning_ = new PlanningController(host, *skills_, *robotView_, undoStack_, this);
    authoring_ = new AuthoringController(host, *robotView_, *data_, undoStack_, this);
    session_->setFeatures({data_, training_, labeling_, planning_});

    connect(startView, &StartView::openFolderRequested, data_,
            &DataController::openFolderWithDialog);
    connect(startView, &StartView::openProjectRequested, session_,
            &ProjectSession::openProjectWithDialog);
    connect(startView, &StartView::kitchenRequested, this,
            [this] { findChild<QAction*>(QStringLiteral("newFromKitchenAction"))->trigger(); });
    connect(startView, &StartView::openRecentRequested, session_,
            [this](const QString& file) { session_->openRecent(file, true); });
    connect(session_, &ProjectSession::dataClosed, this, [this] { showDataset(nullptr); });
    connect(data_, &DataController::importRunning, this,
            [this](bool importing, const QString& what) {
                busy_->setBusy(importing, what);
                for (QAction* action : blockedWhileImporting_) action->setEnabled(!importing);
            });
    connect(data_, &DataController::importProgress, busy_, &BusyIndicator::setProgress);
    connect(busy_, &BusyIndicator::cancelRequested, data_, &DataController::cancelImport);
    connect(data_, &DataController::datasetImported, this, &MainWindow::showDataset);
    connect(robotView_, &RobotViewController::robotLoaded, this, [this](bool ok) {
        if (ok && robotView_->panel()) {
            skills_->panel()->selectSkill(-1);  // showed the old one
            skills_->showSelectedDemos();       // with the new robot
        }
        planning_->setRobot(robotView_->robot());
        authoring_->setRobot(robotView_->robot());
    });
}

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& title, const char* name,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(QString::fromLatin1(name));
    // A dock smaller than its panel scrolls rather than squeezing its text to "…", so the
    // window fits a laptop screen.
    auto* scroll = new QScrollArea(dock);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    dock->setWidget(scroll);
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
    tabifyDockWidget(training, addDock(authoring_->panel(), tr("Author"), "authorDock",
                                       Qt::BottomDockWidgetArea));
    training->raise();
}

void MainWindow::showDataset(std::shared_ptr<const Dataset> dataset) {
    labeling_->stop();  // its skills are going away
    skills_->clear();
    // A replay of the old data would show skills now gone; the new data's first demo follows.
    if (dataset)
        robotView_->showAtRest();
    else
        static_cast<QStackedWidget*>(centralWidget())->setCurrentIndex(0);  // the start view
    data_->setDataset(dataset);
    training_->setDataset(dataset);
}

void MainWindow::createMenus() {
    createFileMenu();
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("editMenu"));
    // Spelled out rather than QKeySequence::Redo, which is Ctrl+Y on some platforms.
    QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("redoAction"));
    redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());
    view->addSeparator();
    QAction* problems = view->addAction(tr("Import &problems…"));
    problems->setObjectName(QStringLiteral("showProblemsAction"));
    connect(problems, &QAction::triggered, this, [this] {
        data_->problems()->show();
        data_->problems()->raise();
    });
    QAction* reset = view->addAction(tr("&Reset layout"), layout_, &WindowLayout::reset);
    reset->setObjectName(QStringLiteral("resetLayoutAction"));
    robotView_->addCameraMenu(view);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addMenu(labeling_->menu());
    tools->addSeparator();
    QAction* settings = tools->addAction(tr("&Settings…"), this, &MainWindow::showSettings);
    settings->setObjectName(QStringLiteral("settingsAction"));
    settings->setMenuRole(QAction::PreferencesRole);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this,
                                    [this] { showShortcuts(this, *menuBar()); });
    keys->setObjectName(QStringLiteral("shortcutsAction"));
    QAction* about = help->addAction(tr("&About skillbench"), this, [this] {
        QMessageBox::about(
            this, tr("About skillbench"),
            tr("<h3>skillbench %1</h3><p>A workbench for robot learning from demonstration: "
               "discover the skills in unlabeled demonstrations with VQ-CNMP models, label them, "
               "and plan with them.</p><p>Built with Qt %2.</p>")
                .arg(QStringLiteral(SKILLBENCH_VERSION), QLatin1String(qVersion())));
    });
    about->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("fileMenu"));
    const QList<QAction*> data = data_->createFileActions();
    const QList<QAction*> project = session_->createFileActions();
    file->addActions(data);
    file->addAction(project.front());  // New from built-in kitchen
    file->addSeparator();
    file->addActions(project.mid(1));
    QAction* exportLabels = skills_->createExportAction();
    file->addAction(exportLabels);
    file->addSeparator();
    file->addActions(robotView_->createFileActions());  // the robot is independent of the data
    file->addSeparator();
    QMenu* recent = file->addMenu(tr("&Recent"));
    recent->setObjectName(QStringLiteral("recentMenu"));
    session_->createRecentMenu(recent);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
    blockedWhileImporting_ = data + project;
    blockedWhileImporting_ << exportLabels << recent->menuAction();
}

void MainWindow::showSettings() {
    SettingsDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted) return;
    const bool newPaths = dialog.packagePathsChanged();
    if (dialog.apply()) {
        statusBar()->showMessage(tr("The new language will be used after a restart."), 10000);
    }
    if (newPaths) robotView_->reloadForNewPackagePaths();
    labeling_->applySettings();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (session_->canOpenDropped(*event->mimeData())) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    event->acceptProposedAction();
    session_->openDropped(*event->mimeData());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!authoring_->confirmDiscard() || !session_->confirmDiscardChanges()) {
        event->ignore();
        return;
    }
    layout_->save();
    planning_->stopAndWait();
    data_->problems()->close();
    event->accept();
}

}  // namespace sb
