// The center of the main window: the 3D view with the timeline under it, replaying a trajectory
// in the kitchen (the grasped object follows the gripper).
#pragma once

#include <QWidget>
#include <memory>

#include "core/render/kitchen_replay.h"

namespace sb {

class RobotView;
class Timeline;

class RobotViewPanel : public QWidget {
    Q_OBJECT

public:
    explicit RobotViewPanel(QWidget* parent = nullptr);
    ~RobotViewPanel() override;

    // The kitchen at rest, nothing to play.
    void showKitchen(const KitchenScene& scene, const WorldState& state);
    // Replaces what is shown by this replay, from its start. The camera is framed on the kitchen
    // the first time only, so a user's camera survives switching skills.
    void setReplay(std::shared_ptr<const KitchenReplay> replay);

    RobotView* view() const { return view_; }
    const KitchenReplay* replay() const { return replay_.get(); }
    Timeline* timeline() const { return timeline_; }

private:
    void showTime(double t);
    void frameOnce(const SceneDescription& scene);

    RobotView* view_;
    Timeline* timeline_;
    std::shared_ptr<const KitchenReplay> replay_;
    bool framed_ = false;
};

}  // namespace sb
