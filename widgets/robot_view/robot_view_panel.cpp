// RobotViewPanel: the timeline drives the replay, the replay's descriptions feed the view; the
// status strip above them tells about the robot.
#include "widgets/robot_view/robot_view_panel.h"

#include <QAction>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/render/robot_visuals.h"
#include "widgets/robot_view/robot_status.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/timeline.h"

namespace sb {

RobotViewPanel::RobotViewPanel(QWidget* parent)
    : QWidget(parent),
      status_(new RobotStatusStrip(this)),
      view_(new RobotView(this)),
      timeline_(new Timeline(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* top = new QHBoxLayout;
    top->setContentsMargins(0, 0, 4, 0);
    top->addWidget(status_, 1);
    cameraBar_ = new QToolBar(tr("Camera"), this);
    cameraBar_->setObjectName(QStringLiteral("cameraBar"));
    cameraBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    cameraBar_->hide();  // until it has the presets
    top->addWidget(cameraBar_);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addWidget(timeline_);
    connect(timeline_, &Timeline::timeChanged, this, &RobotViewPanel::showTime);
    // Space and the arrows work wherever the focus is inside the panel; the 3D window, a
    // separate QWindow that shortcuts do not reach, hands them over itself.
    auto key = [this](QKeySequence sequence, auto slot) {
        auto* action = new QAction(this);
        action->setShortcut(sequence);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(action, &QAction::triggered, timeline_, slot);
        addAction(action);
    };
    key(QKeySequence(Qt::Key_Space), &Timeline::togglePlay);
    key(QKeySequence(Qt::Key_Right), &Timeline::stepForward);
    key(QKeySequence(Qt::Key_Left), &Timeline::stepBack);
    connect(view_, &RobotView::timelineKey, timeline_,
            [this](QKeyEvent* event) { QCoreApplication::sendEvent(timeline_, event); });
}

RobotViewPanel::~RobotViewPanel() = default;

void RobotViewPanel::addCameraButtons(const QList<QAction*>& actions) {
    if (!cameraBar_->actions().isEmpty()) return;
    cameraBar_->addWidget(new QLabel(tr("Camera:"), cameraBar_));
    cameraBar_->addActions(actions);
    cameraBar_->show();
}

void RobotViewPanel::showKitchen(const KitchenScene& scene, const WorldState& state) {
    timeline_->pause();
    timeline_->setMarks({}, {});
    replay_.reset();
    // A replay of nothing draws the robot at home, posed as every replay's first frame is.
    const KitchenReplay rest(scene, state, EeTrajectory{}, {}, robot_);
    SceneDescription description = rest.describe(0.0);
    if (!rest.hasRobot() && robot_) {
        addRobotLinks(description, robotLinkVisuals(*robot_, {}, scene.baseToWorld()));
    }
    display(std::move(description));
    frameOnce(shown_);
}

void RobotViewPanel::showDescription(SceneDescription description) {
    if (replay_) {
        timeline_->pause();
        timeline_->setMarks({}, {});
        replay_.reset();
    }
    display(std::move(description));
    frameOnce(shown_);
}

void RobotViewPanel::setReplay(std::shared_ptr<const KitchenReplay> replay) {
    timeline_->pause();
    replay_ = std::move(replay);
    if (!replay_) return;
    timeline_->setLength(replay_->duration(), static_cast<int>(replay_->samples()));
    // A plan's replay: one mark per step, numbered as the step list is.
    std::vector<double> starts = replay_->segmentStarts();
    QStringList labels;
    for (std::size_t i = 0; i < starts.size(); ++i) labels << QString::number(i + 1);
    timeline_->setMarks(std::move(starts), labels);
    timeline_->setTime(0.0);
    display(replay_->describe(0.0));
    frameOnce(shown_);
}

void RobotViewPanel::showTime(double t) {
    if (replay_) display(replay_->describe(t));
}

void RobotViewPanel::display(SceneDescription scene) {
    view_->setScene(scene);
    shown_ = std::move(scene);
}

void RobotViewPanel::frameOnce(const SceneDescription& scene) {
    if (framed_) return;
    view_->setCamera(scene.camera);
    framed_ = true;
}

}  // namespace sb
