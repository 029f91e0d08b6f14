// The 3D view's controller: the kitchen view, the robot load and the camera presets.
#include "widgets/robot_view/robot_view_controller.h"

#include <QAction>
#include <QFileDialog>
#include <QMenu>
#include <QStackedWidget>

#include "widgets/robot_view/robot_status.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/named_action.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"

namespace sb {

RobotViewController::RobotViewController(ProjectHost& host, QStackedWidget* center)
    : QObject(center), host_(host), center_(center) {}

const KitchenScene& RobotViewController::scene() const {
    if (!scene_) scene_ = loadDefaultScene();
    return *scene_;
}

RobotViewPanel* RobotViewController::show() {
    if (!panel_) {
        panel_ = new RobotViewPanel(center_);
        center_->addWidget(panel_);
        panel_->setRobot(robot_);
        panel_->showKitchen(scene(), initialState(scene()));
        updateStatus();
        for (QAction* action : cameraActions_) action->setEnabled(true);
        panel_->addCameraButtons(cameraActions_);
    }
    center_->setCurrentWidget(panel_);
    return panel_;
}

void RobotViewController::showAtRest() {
    const bool created = panel_ == nullptr;
    show();
    if (!created) panel_->showKitchen(scene(), initialState(scene()));
}

void RobotViewController::loadRobot(const QString& file, bool show) {
    if (isLoading()) {
        host_.showStatus(tr("A robot is being loaded; wait for it to finish."));
        return;
    }
    showWhenLoaded_ = show;
    startLoad(file);
}

void RobotViewController::startLoad(const QString& file) {
    loadingFile_ = file.isEmpty() ? tr("the bundled UR10") : file;
    work_.start([this, file = toPath(file), paths = packagePathsSetting()](
                    std::stop_token, const BackgroundWork::Post& post) {
        RobotLoadOutcome outcome = runRobotLoad(file, paths);  // loadUrdf cannot be stopped
        post.last([this, outcome = std::move(outcome)] { finishLoad(outcome); });
    });
    updateStatus();
}

void RobotViewController::finishLoad(const RobotLoadOutcome& outcome) {
    if (!outcome.ok()) {
        failure_ = outcome.error;
        host_.log(LogView::Level::Error, tr("The robot was not loaded: %1").arg(outcome.error));
        host_.showStatus(tr("The robot was not loaded; see the Log."));
    } else {
        // A fallback after a failure keeps telling about the failure.
        if (!fallback_) failure_.clear();
        robot_ = outcome.robot;
        bundled_ = outcome.bundled;
        if (!fallback_) setRobotFileSetting(outcome.bundled ? QString() : toQString(outcome.file));
        const std::vector<std::string> errors = robot_->loadErrors();
        host_.log(errors.empty() ? LogView::Level::Info : LogView::Level::Warning,
                  tr("Robot %1 loaded from %2 in %3 s; %n link error(s).", nullptr,
                     static_cast<int>(errors.size()))
                      .arg(toQString(robot_->name), toQString(outcome.file))
                      .arg(outcome.seconds, 0, 'f', 2));
        for (const std::string& e : errors) host_.log(LogView::Level::Warning, toQString(e));
    }
    fallback_ = false;
    if (!outcome.ok() && !robot_ && !outcome.bundled) {
        // Something must be drawn, and the status must say what: the bundled robot stands in.
        fallback_ = true;
        startLoad({});
    }
    const bool hadView = panel_ != nullptr;
    if (showWhenLoaded_ && !isLoading()) show();
    if (hadView && outcome.ok()) {
        panel_->setRobot(robot_);
        panel_->showKitchen(scene(), initialState(scene()));
    }
    updateStatus();
    emit robotLoaded(outcome.ok());
}

void RobotViewController::loadRobotWithDialog(QWidget* parent) {
    const QString start = robot_ && !bundled_ ? toQString(robot_->source) : QString();
    const QString file = QFileDialog::getOpenFileName(parent, tr("Load robot"), start,
                                                      tr("Robots (*.urdf *.xml);;All files (*)"));
    if (!file.isEmpty()) loadRobot(file, true);
}

void RobotViewController::reloadForNewPackagePaths() {
    if (robot_ && !bundled_) loadRobot(toQString(robot_->source), false);
}

void RobotViewController::updateStatus() {
    if (!panel_) return;
    if (isLoading()) {
        panel_->robotStatus()->showLoading(loadingFile_);
    } else {
        panel_->robotStatus()->showRobot(robot_, bundled_, failure_);
    }
}

QList<QAction*> RobotViewController::createFileActions() {
    return {namedAction(this, tr("&Load robot (URDF)…"), "loadRobotAction",
                        [this] { loadRobotWithDialog(center_->window()); }),
            namedAction(this, tr("Use bundled &UR10"), "useBundledRobotAction",
                        [this] { loadRobot({}, true); })};
}

void RobotViewController::addCameraMenu(QMenu* view) {
    QMenu* camera = view->addMenu(tr("&Camera"));
    struct Preset {
        CameraPreset preset;
        QString name;
        Qt::Key key;  // with Ctrl
    };
    const Preset presets[] = {{CameraPreset::Front, tr("&Front"), Qt::Key_1},
                              {CameraPreset::Top, tr("&Top"), Qt::Key_2},
                              {CameraPreset::Left, tr("&Left"), Qt::Key_3},
                              {CameraPreset::Right, tr("&Right"), Qt::Key_4},
                              {CameraPreset::Reset, tr("R&eset"), Qt::Key_0}};
    for (const Preset& p : presets) {
        QAction* action = camera->addAction(p.name, this, [this, preset = p.preset] {
            if (panel_) panel_->view()->showPreset(preset);
        });
        action->setShortcut(QKeySequence(Qt::CTRL | p.key));
        action->setToolTip(tr("Camera: %1 (%2)")
                               .arg(QString(p.name).remove('&'))
                               .arg(action->shortcut().toString(QKeySequence::NativeText)));
        action->setObjectName(QStringLiteral("cameraPreset%1").arg(cameraActions_.size()));
        action->setEnabled(panel_ != nullptr);
        cameraActions_.append(action);
    }
}

}  // namespace sb
