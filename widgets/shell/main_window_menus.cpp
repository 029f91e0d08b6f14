// The main window's menus, settings and about boxes, drag-and-drop and saved layout.
#include <QApplication>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>

#include "widgets/data/data_controller.h"
#include "widgets/data/problems_dialog.h"
#include "widgets/labeling/labeling_controller.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"
#include "widgets/shell/settings_dialog.h"
#include "widgets/skills/skills_controller.h"

namespace sb {
namespace {

constexpr char kGeometryKey[] = "window/geometry";
constexpr char kStateKey[] = "window/state";
// Bump when docks are added or renamed, so an old saved layout does not hide new docks.
constexpr int kStateVersion = 3;

}  // namespace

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
    robotView_->addCameraMenu(view);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addMenu(labeling_->menu());
    tools->addSeparator();
    QAction* settings = tools->addAction(tr("&Settings…"), this, &MainWindow::showSettings);
    settings->setObjectName(QStringLiteral("settingsAction"));
    settings->setMenuRole(QAction::PreferencesRole);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About skillbench"), this, &MainWindow::showAbout);
    about->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("fileMenu"));
    const auto add = [&](const QString& text, const char* name, QKeySequence keys, auto slot) {
        QAction* action = file->addAction(text, this, slot);
        action->setObjectName(QString::fromLatin1(name));
        action->setShortcut(keys);
        blockedWhileImporting_ << action;
        return action;
    };
    add(tr("Open data &folder…"), "openDataFolderAction",
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), [this] { data_->openFolderWithDialog(); });
    add(tr("Open data f&ile…"), "openDataFileAction",
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I), [this] { data_->openFileWithDialog(); });
    add(tr("&Channels (pose map)…"), "channelsAction", QKeySequence(),
        [this] { data_->showChannels(); });
    add(tr("New from built-in &kitchen"), "newFromKitchenAction", QKeySequence(), [this] {
        if (!session_->confirmDiscardChanges()) return;
        const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        session_->newFromKitchen(base + QStringLiteral("/kitchen-demos"));
    });
    file->addSeparator();
    add(tr("&New project"), "newProjectAction", QKeySequence::New, [this] {
        if (session_->confirmDiscardChanges()) session_->newProject();
    });
    add(tr("&Open project…"), "openProjectAction", QKeySequence::Open,
        [this] { session_->openProjectWithDialog(); });
    add(tr("&Save project"), "saveProjectAction", QKeySequence::Save, [this] { session_->save(); });
    add(tr("Save project &as…"), "saveProjectAsAction", QKeySequence::SaveAs,
        [this] { session_->saveAs(); });
    add(tr("&Export labels…"), "exportLabelsAction", QKeySequence(),
        [this] { skills_->exportLabelsWithDialog(); });
    file->addSeparator();
    // Not blocked while importing: the robot is independent of the data.
    file->addAction(tr("&Load robot (URDF)…"), this,
                    [this] { robotView_->loadRobotWithDialog(this); })
        ->setObjectName(QStringLiteral("loadRobotAction"));
    file->addAction(tr("Use bundled &UR10"), this, [this] { robotView_->loadRobot({}, true); })
        ->setObjectName(QStringLiteral("useBundledRobotAction"));
    file->addSeparator();
    QMenu* recent = file->addMenu(tr("&Recent"));
    recent->setObjectName(QStringLiteral("recentMenu"));
    blockedWhileImporting_ << recent->menuAction();  // its entries come and go
    session_->createRecentMenu(recent);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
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

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About skillbench"),
        tr("<h3>skillbench %1</h3><p>A workbench for robot learning from demonstration: discover "
           "the skills in unlabeled demonstrations with VQ-CNMP models, label them, and plan "
           "with them.</p><p>Built with Qt %2.</p>")
            .arg(QStringLiteral(SKILLBENCH_VERSION), QLatin1String(qVersion())));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile() && !data_->isImporting()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.first().isLocalFile()) return;
    const QString path = urls.first().toLocalFile();
    event->acceptProposedAction();
    if (urls.size() > 1) {
        session_->log(LogView::Level::Warning,
                      tr("Several items were dropped; only %1 is imported.").arg(path));
    }
    session_->openPath(path, isProjectFile(path));
}

void MainWindow::restoreLayout() {
    const QSettings settings;
    if (!restoreGeometry(settings.value(kGeometryKey).toByteArray())) resize(1400, 900);
    if (!restoreState(settings.value(kStateKey).toByteArray(), kStateVersion)) {
        const auto docks = findChildren<QDockWidget*>();
        for (QDockWidget* dock : docks) {
            if (dock->objectName() == QLatin1String("demonstrationsDock")) {
                resizeDocks({dock}, {460}, Qt::Horizontal);
            } else if (dock->objectName() == QLatin1String("trainingDock")) {
                resizeDocks({dock}, {300}, Qt::Vertical);  // tabbed with the Log
            } else if (dock->objectName() == QLatin1String("skillsDock")) {
                resizeDocks({dock}, {420}, Qt::Horizontal);  // room for a label column
            }
        }
    }
}

void MainWindow::saveLayout() const {
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState(kStateVersion));
}

}  // namespace sb
