// The main window's menus, file dialogs, recent lists, drag-and-drop and saved layout.
#include <QApplication>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>

#include "widgets/shell/main_window.h"
#include "widgets/shell/problems_dialog.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/shell/settings_dialog.h"

namespace sb {
namespace {

constexpr char kGeometryKey[] = "window/geometry";
constexpr char kStateKey[] = "window/state";
// Bump when docks are added or renamed, so an old saved layout does not hide new docks.
constexpr int kStateVersion = 3;

QString projectFilter() {
    return MainWindow::tr("skillbench projects (*.%1);;All files (*)")
        .arg(QLatin1String(kProjectSuffix));
}

bool isProjectFile(const QString& path) {
    return QFileInfo(path).suffix().compare(QLatin1String(kProjectSuffix), Qt::CaseInsensitive) ==
           0;
}

}  // namespace

void MainWindow::createMenus() {
    createFileMenu();
    createEditMenu();

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());
    view->addSeparator();
    QAction* problems = view->addAction(tr("Import &problems…"));
    problems->setObjectName(QStringLiteral("showProblemsAction"));
    connect(problems, &QAction::triggered, this, [this] {
        problems_->show();
        problems_->raise();
    });
    // Camera presets of the 3D view (there is a view once data is loaded).
    QMenu* camera = view->addMenu(tr("&Camera"));
    const std::pair<CameraPreset, QString> presets[] = {{CameraPreset::Front, tr("&Front")},
                                                        {CameraPreset::Top, tr("&Top")},
                                                        {CameraPreset::Left, tr("&Left")},
                                                        {CameraPreset::Right, tr("&Right")},
                                                        {CameraPreset::Reset, tr("R&eset")}};
    for (const auto& [preset, name] : presets) {
        QAction* action = camera->addAction(name, this, [this, preset = preset] {
            if (robotPanel_) robotPanel_->view()->showPreset(preset);
        });
        action->setObjectName(QStringLiteral("cameraPreset%1").arg(cameraActions_.size()));
        action->setEnabled(false);
        cameraActions_.append(action);
    }

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addMenu(labelMenu_);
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
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), &MainWindow::openDataFolderWithDialog);
    add(tr("Open data f&ile…"), "openDataFileAction",
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I), &MainWindow::openDataFileWithDialog);
    add(tr("&Channels (pose map)…"), "channelsAction", QKeySequence(), [this] { showChannels(); });
    add(tr("New from built-in &kitchen"), "newFromKitchenAction", QKeySequence(), [this] {
        if (!confirmDiscardChanges()) return;
        const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        newFromKitchen(base + QStringLiteral("/kitchen-demos"));
    });
    file->addSeparator();
    add(tr("&New project"), "newProjectAction", QKeySequence::New, [this] {
        if (confirmDiscardChanges()) newProject();
    });
    add(tr("&Open project…"), "openProjectAction", QKeySequence::Open,
        &MainWindow::openProjectWithDialog);
    add(tr("&Save project"), "saveProjectAction", QKeySequence::Save, &MainWindow::save);
    add(tr("Save project &as…"), "saveProjectAsAction", QKeySequence::SaveAs, &MainWindow::saveAs);
    add(tr("&Export labels…"), "exportLabelsAction", QKeySequence(),
        &MainWindow::exportLabelsWithDialog);
    file->addSeparator();
    // Not blocked while importing: the robot is independent of the data.
    file->addAction(tr("&Load robot (URDF)…"), this, &MainWindow::loadRobotWithDialog)
        ->setObjectName(QStringLiteral("loadRobotAction"));
    file->addAction(tr("Use bundled &UR10"), this, [this] { loadRobot({}); })
        ->setObjectName(QStringLiteral("useBundledRobotAction"));
    file->addSeparator();
    recentMenu_ = file->addMenu(tr("&Recent"));
    recentMenu_->setObjectName(QStringLiteral("recentMenu"));
    blockedWhileImporting_ << recentMenu_->menuAction();  // its entries come and go
    rebuildRecentMenu();
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
}

void MainWindow::rebuildRecentMenu() {
    if (!recentMenu_) return;
    recentMenu_->clear();
    const auto addSection = [this](const QString& title, const QStringList& paths, bool project) {
        recentMenu_->addSection(title);
        if (paths.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
        for (const QString& path : paths) {
            QAction* action = recentMenu_->addAction(QFileInfo(path).fileName());
            action->setToolTip(path);
            action->setStatusTip(path);
            connect(action, &QAction::triggered, this,
                    [this, path, project] { openRecent(path, project); });
        }
    };
    addSection(tr("Projects"), recentProjects_.entries(), true);
    addSection(tr("Data"), recentData_.entries(), false);
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear recent"), this, [this] {
        recentProjects_.clear();
        recentData_.clear();
        rebuildRecentMenu();
    });
}

void MainWindow::openRecent(const QString& path, bool isProject) {
    if (!QFileInfo::exists(path)) {
        log(LogView::Level::Error,
            tr("%1 no longer exists; removed from the recent list.").arg(path));
        (isProject ? recentProjects_ : recentData_).remove(path);
        rebuildRecentMenu();
        return;
    }
    if (!isProject) {
        importPath(path);
    } else if (confirmDiscardChanges()) {
        openProject(path);
    }
}

void MainWindow::openProjectWithDialog() {
    if (!confirmDiscardChanges()) return;
    const QString file =
        QFileDialog::getOpenFileName(this, tr("Open project"), {}, projectFilter());
    if (!file.isEmpty()) openProject(file);
}

void MainWindow::openDataFolderWithDialog() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open data folder"));
    if (!folder.isEmpty()) importPath(folder);
}

void MainWindow::openDataFileWithDialog() {
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Open data file"), {},
        tr("Demonstrations (*.csv *.tsv *.txt *.json *.npy);;All files (*)"));
    if (!file.isEmpty()) importPath(file);
}

bool MainWindow::save() { return projectFile_.isEmpty() ? saveAs() : saveProjectTo(projectFile_); }

bool MainWindow::saveAs() {
    QString file =
        QFileDialog::getSaveFileName(this, tr("Save project as"), projectFile_, projectFilter());
    if (file.isEmpty()) return false;
    if (QFileInfo(file).suffix().isEmpty())
        file += QLatin1Char('.') + QLatin1String(kProjectSuffix);
    return saveProjectTo(file);
}

void MainWindow::showSettings() {
    SettingsDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted) return;
    const bool newPaths = dialog.packagePathsChanged();
    if (dialog.apply()) {
        statusBar()->showMessage(tr("The new language will be used after a restart."), 10000);
    }
    if (newPaths) reloadRobotForNewPackagePaths();
    applyLabelingSettings();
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
    if (!urls.isEmpty() && urls.first().isLocalFile() && !isImporting()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.first().isLocalFile()) return;
    const QString path = urls.first().toLocalFile();
    event->acceptProposedAction();
    if (urls.size() > 1) {
        log(LogView::Level::Warning,
            tr("Several items were dropped; only %1 is imported.").arg(path));
    }
    if (!isProjectFile(path)) {
        importPath(path);
    } else if (confirmDiscardChanges()) {
        openProject(path);
    }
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
