// RobotViewPanel: the timeline drives the replay, the replay's descriptions feed the view.
#include "widgets/robot_view_panel.h"

#include <QAction>
#include <QVBoxLayout>

#include "widgets/robot_view.h"
#include "widgets/timeline.h"

namespace sb {

RobotViewPanel::RobotViewPanel(QWidget* parent)
    : QWidget(parent), view_(new RobotView(this)), timeline_(new Timeline(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(view_, 1);
    layout->addWidget(timeline_);
    connect(timeline_, &Timeline::timeChanged, this, &RobotViewPanel::showTime);
    // Space and the arrows work wherever the focus is inside the panel (not inside the 3D
    // window itself, whose keys move the camera).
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
}

RobotViewPanel::~RobotViewPanel() = default;

void RobotViewPanel::showKitchen(const KitchenScene& scene, const WorldState& state) {
    timeline_->pause();
    replay_.reset();
    const SceneDescription description = describeKitchen(scene, state);
    view_->setScene(description);
    frameOnce(description);
}

void RobotViewPanel::setReplay(std::shared_ptr<const KitchenReplay> replay) {
    timeline_->pause();
    replay_ = std::move(replay);
    if (!replay_) return;
    timeline_->setLength(replay_->duration(), static_cast<int>(replay_->samples()));
    timeline_->setTime(0.0);
    const SceneDescription description = replay_->describe(0.0);
    view_->setScene(description);
    frameOnce(description);
}

void RobotViewPanel::showTime(double t) {
    if (replay_) view_->setScene(replay_->describe(t));
}

void RobotViewPanel::frameOnce(const SceneDescription& scene) {
    if (framed_) return;
    view_->setCamera(scene.camera);
    framed_ = true;
}

}  // namespace sb
