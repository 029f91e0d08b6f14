// The main window's skill discovery: Training and Skills docks, the discovery folder, stopping
// a running discovery, showing a skill over its demonstrations, and the robot that performs it.
#include <QDateTime>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <exception>

#include "core/project/labels.h"
#include "core/render/skill_replay.h"
#include "widgets/shell/app_settings.h"
#include "widgets/data/channel_plot.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/training/discovery_task.h"
#include "widgets/shell/main_window.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/shell/qt_text.h"
#include "widgets/robot_view/robot_status.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/training_panel.h"

namespace sb {

void MainWindow::createDiscoveryDocks(QDockWidget* logDock) {
    skills_ = new SkillsPanel(this);
    skills_->setUndoStack(undoStack_);
    connect(skills_->model(), &SkillTableModel::labelsChanged, this, &MainWindow::onLabelsChanged);
    auto* skillsDock = new QDockWidget(tr("Skills"), this);
    skillsDock->setObjectName(QStringLiteral("skillsDock"));
    skillsDock->setWidget(skills_);
    addDockWidget(Qt::RightDockWidgetArea, skillsDock);

    training_ = new TrainingPanel(this);
    auto* trainingDock = new QDockWidget(tr("Training"), this);
    trainingDock->setObjectName(QStringLiteral("trainingDock"));
    trainingDock->setWidget(training_);
    addDockWidget(Qt::BottomDockWidgetArea, trainingDock);
    tabifyDockWidget(trainingDock, logDock);
    trainingDock->raise();

    training_->setFolderProvider([this] { return discoveryBase(); });
    connect(training_, &TrainingPanel::logMessage, this, &MainWindow::log);
    connect(training_, &TrainingPanel::discoveryFinished, this, &MainWindow::finishDiscovery);
    connect(skills_, &SkillsPanel::skillSelected, this, &MainWindow::showSkill);
    connect(demos_, &DemonstrationsPanel::selectionChanged, this,
            &MainWindow::onDemoSelectionChanged);
}

std::filesystem::path MainWindow::discoveryBase() const {
    if (!project_.discoveryDir.empty()) return project_.discoveryDir;
    if (!projectFile_.isEmpty()) {
        const QFileInfo file(projectFile_);
        return toPath(file.absolutePath()) / toPath(file.completeBaseName() + ".discovery");
    }
    // Not saved yet: a folder of its own, so two unsaved sessions never share one.
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return toPath(data) / "discovery" /
           toPath(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-hhmmss")));
}

bool MainWindow::confirmStopDiscovery() {
    if (!training_->isRunning()) return true;
    const bool stop =
        stopPrompt_ ? stopPrompt_()
                    : QMessageBox::question(this, tr("Discovery is running"),
                                            tr("Discovery is running — stop it?\nFinished runs "
                                               "are kept; Start continues from them."),
                                            QMessageBox::Yes | QMessageBox::No,
                                            QMessageBox::No) == QMessageBox::Yes;
    if (!stop) return false;
    QElapsedTimer clock;
    clock.start();
    training_->stopAndWait();
    log(LogView::Level::Info, tr("Discovery stopped after %1 ms; %2 finished runs are kept in %3.")
                                  .arg(clock.elapsed())
                                  .arg(training_->finishedRuns())
                                  .arg(toQString(training_->folder())));
    return true;
}

void MainWindow::stopDiscoveryForNewProject() {
    training_->stopAndWait();
    training_->forgetFolder();
}

void MainWindow::finishDiscovery(const DiscoveryOutcome& outcome) {
    if (!outcome.error.isEmpty() || outcome.stopped) return;
    channelPlot()->setBand(std::nullopt);  // it shows a skill of the old table
    stopLabeling();
    project_.discoveryDir = outcome.dir;
    skills_->setReport(outcome.report);
    // Proposals name skill ids only, which the new skills reuse for other things.
    if (!project_.proposals.empty()) {
        log(LogView::Level::Info, tr("Dropped %n label proposal(s) of the previous skills.",
                                     nullptr, static_cast<int>(project_.proposals.size())));
        project_.proposals.clear();
    }
    restoreProposals();
    restoreLabels();  // labels of skills the new discovery found again are kept
    project_.labels = labelsToJson(skills_->model()->labels());
    setModified(true);
    if (!outcome.report.metrics.empty()) {
        log(LogView::Level::Info,
            tr("Clustering against %1:\n%2")
                .arg(toQString(outcome.report.truth),
                     toQString(formatMetricsTable(outcome.report.metrics)).trimmed()));
    }
    statusBar()->showMessage(skills_->summary(), 8000);
}

void MainWindow::loadDiscovery() {
    if (project_.discoveryDir.empty() || !dataset_) return;
    try {
        const DiscoveryReport report = loadDiscoveryFolder(project_.discoveryDir, *dataset_);
        skills_->setReport(report);
        log(LogView::Level::Info, tr("Loaded %n discovered skill(s) from %1.", nullptr,
                                     static_cast<int>(report.skills.size()))
                                      .arg(toQString(project_.discoveryDir)));
        restoreLabels();
        restoreProposals();
    } catch (const std::exception& e) {
        // The project is still usable: its demos are there, only the skills are missing.
        log(LogView::Level::Warning,
            tr("The discovered skills were not loaded: %1").arg(toQString(std::string(e.what()))));
    }
}

void MainWindow::showSkill(int row) {
    ChannelPlot* plot = channelPlot();
    const std::vector<DiscoveredSkill>& skills = skills_->skills();
    // Cleared first, so selecting the members below is not taken for the user leaving the skill.
    plot->setBand(std::nullopt);
    if (row < 0 || row >= static_cast<int>(skills.size()) || !dataset_) return;
    const DiscoveredSkill& skill = skills[static_cast<size_t>(row)];
    std::vector<int> members;
    for (const std::string& id : skill.members) {
        if (const Demonstration* demo = dataset_->find(id))
            members.push_back(static_cast<int>(demo - dataset_->demos.data()));
    }
    demos_->selectDemos(members);
    skillDemos_ = demos_->selectedDemos();
    plot->setBand(PlotBand{tr("Skill %1").arg(skill.id), skills_->channels(), skill.decoded});
    showKitchenView();
    std::string why;
    if (auto replay = skillReplay(*scene_, *dataset_, skill, skills_->channels(), why, robot_))
        robotPanel_->setReplay(std::move(replay));
    else
        statusBar()->showMessage(
            tr("Skill %1 cannot be replayed: %2").arg(skill.id).arg(toQString(why)), 8000);
}

void MainWindow::showKitchenView() {
    if (!robotPanel_) {
        scene_ = std::make_unique<KitchenScene>(loadDefaultScene());
        robotPanel_ = new RobotViewPanel(center_);
        center_->addWidget(robotPanel_);
        robotPanel_->setRobot(robot_);
        robotPanel_->showKitchen(*scene_, initialState(*scene_));
        updateRobotStatus();
        for (QAction* action : cameraActions_) action->setEnabled(true);
    }
    center_->setCurrentWidget(robotPanel_);
}

void MainWindow::loadRobot(const QString& file) { beginRobotLoad(file, true); }

bool MainWindow::isLoadingRobot() const { return robotLoading_; }

void MainWindow::beginRobotLoad(const QString& file, bool show) {
    if (isLoadingRobot()) {
        statusBar()->showMessage(tr("A robot is being loaded; wait for it to finish."), 8000);
        return;
    }
    showLoadedRobot_ = show;
    loadingRobot_ = file.isEmpty() ? tr("the bundled UR10") : file;
    robotLoading_ = true;
    robotWatcher_->setFuture(startRobotLoad(toPath(file), packagePathsSetting()));
    updateRobotStatus();
}

void MainWindow::finishRobotLoad() {
    const RobotLoadOutcome outcome = robotWatcher_->result();
    robotLoading_ = false;
    if (!outcome.ok()) {
        robotFailure_ = outcome.error;
        log(LogView::Level::Error, tr("The robot was not loaded: %1").arg(outcome.error));
        statusBar()->showMessage(tr("The robot was not loaded; see the Log."), 8000);
    } else {
        // A fallback after a failure keeps telling about the failure.
        if (!robotFallback_) robotFailure_.clear();
        robot_ = outcome.robot;
        robotBundled_ = outcome.bundled;
        if (!robotFallback_)
            setRobotFileSetting(outcome.bundled ? QString() : toQString(outcome.file));
        const std::vector<std::string> errors = robot_->loadErrors();
        log(errors.empty() ? LogView::Level::Info : LogView::Level::Warning,
            tr("Robot %1 loaded from %2 in %3 s; %n link error(s).", nullptr,
               static_cast<int>(errors.size()))
                .arg(toQString(robot_->name), toQString(outcome.file))
                .arg(outcome.seconds, 0, 'f', 2));
        for (const std::string& e : errors) log(LogView::Level::Warning, toQString(e));
    }
    robotFallback_ = false;
    if (!outcome.ok() && !robot_ && !outcome.bundled) {
        // Something must be drawn, and the status must say what: the bundled robot stands in.
        robotFallback_ = true;
        loadingRobot_ = tr("the bundled UR10");
        robotLoading_ = true;
        robotWatcher_->setFuture(startRobotLoad({}, packagePathsSetting()));
    }
    const bool hadView = robotPanel_ != nullptr;
    if (showLoadedRobot_ && !isLoadingRobot()) showKitchenView();
    if (hadView && outcome.ok()) {
        robotPanel_->setRobot(robot_);
        robotPanel_->showKitchen(*scene_, initialState(*scene_));
        skills_->selectSkill(-1);  // its replay showed the robot before
    }
    plan_->setRobot(robot_);
    updateRobotStatus();
    emit robotLoaded(outcome.ok());
}

void MainWindow::loadRobotWithDialog() {
    const QString start = robot_ && !robotBundled_ ? toQString(robot_->source) : QString();
    const QString file = QFileDialog::getOpenFileName(this, tr("Load robot"), start,
                                                      tr("Robots (*.urdf *.xml);;All files (*)"));
    if (!file.isEmpty()) loadRobot(file);
}

void MainWindow::reloadRobotForNewPackagePaths() {
    if (robot_ && !robotBundled_) beginRobotLoad(toQString(robot_->source), false);
}

void MainWindow::updateRobotStatus() {
    if (!robotPanel_) return;
    if (isLoadingRobot()) {
        robotPanel_->robotStatus()->showLoading(loadingRobot_);
    } else {
        robotPanel_->robotStatus()->showRobot(robot_, robotBundled_, robotFailure_);
    }
}

void MainWindow::onDemoSelectionChanged(const std::vector<int>& demos) {
    // The user picked other demos: the band no longer belongs to what is shown.
    if (!channelPlot()->band() || demos == skillDemos_) return;
    channelPlot()->setBand(std::nullopt);
    skills_->selectSkill(-1);
}

}  // namespace sb
