// The center of the main window: the robot's status strip, the 3D view with the timeline under
// it, replaying a trajectory in the kitchen (the grasped object follows the gripper).
#pragma once

#include <QList>
#include <QWidget>
#include <memory>

#include "core/render/kitchen_replay.h"

class QAction;
class QToolBar;

namespace sb {

class RobotStatusStrip;
class RobotView;
class Timeline;

class RobotViewPanel : public QWidget {
    Q_OBJECT

public:
    explicit RobotViewPanel(QWidget* parent = nullptr);
    ~RobotViewPanel() override;

    // The robot drawn in the kitchen at rest (null: the bundled UR10). Replays are built with it
    // by the caller; this does not redraw what is shown.
    void setRobot(std::shared_ptr<const RobotModel> robot) { robot_ = std::move(robot); }
    // The kitchen at rest with the robot in its home posture (at zero joints when it has no
    // chain to move), nothing to play.
    void showKitchen(const KitchenScene& scene, const WorldState& state);
    // A still picture instead of a replay (the authoring view): nothing to play.
    void showDescription(SceneDescription description);
    // Replaces what is shown by this replay, from its start. The camera is framed on the kitchen
    // the first time only, so a user's camera survives switching skills.
    void setReplay(std::shared_ptr<const KitchenReplay> replay);
    // The camera presets as small buttons beside the robot's status, over the view.
    void addCameraButtons(const QList<QAction*>& actions);
    QToolBar* cameraBar() const { return cameraBar_; }

    RobotView* view() const { return view_; }
    RobotStatusStrip* robotStatus() const { return status_; }
    // What the view was last given.
    const SceneDescription& shownScene() const { return shown_; }
    const KitchenReplay* replay() const { return replay_.get(); }
    Timeline* timeline() const { return timeline_; }

private:
    void showTime(double t);
    void frameOnce(const SceneDescription& scene);
    void display(SceneDescription scene);

    RobotStatusStrip* status_;
    QToolBar* cameraBar_;
    RobotView* view_;
    Timeline* timeline_;
    std::shared_ptr<const KitchenReplay> replay_;
    std::shared_ptr<const RobotModel> robot_;
    SceneDescription shown_;
    bool framed_ = false;
};

}  // namespace sb
