// The Plan dock: goals planned and run with the project's labeled skills; the plans are kept in
// the project, and their kitchens and replays are shown in the 3D view.
#pragma once

#include <QObject>
#include <memory>

class QUndoStack;
class QWidget;

namespace sb {

class KitchenReplay;
class PlanPanel;
class ProjectHost;
struct RobotModel;
class RobotViewController;
class SkillsController;

class PlanningController : public QObject {
    Q_OBJECT

public:
    PlanningController(ProjectHost& host, SkillsController& skills, RobotViewController& view,
                       QUndoStack* undo, QWidget* parent);

    PlanPanel* panel() const { return panel_; }
    // The project's plans into the panel (not an edit), then updateSkills.
    void restorePlans();
    // The discovery's skill model, the labels and the robot into the panel.
    void updateSkills();
    void setRobot(std::shared_ptr<const RobotModel> robot);
    void stopAndWait();

private:
    // Shows a run's replay and plays it at once, the step being played highlighted.
    void playRun(std::shared_ptr<const KitchenReplay> replay);
    void followReplay(double t);  // the timeline moved

    ProjectHost& host_;
    SkillsController& skills_;
    RobotViewController& view_;
    PlanPanel* panel_;
    bool restoring_ = false;  // restored plans are not edits
};

}  // namespace sb
