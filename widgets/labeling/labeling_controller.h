// Machine labeling: the Label with… menu, runs of the offline labeler or a VLM on a worker
// thread, the Labeling dock, and Accept / Reject of its proposals on the undo stack.
#pragma once

#include <QObject>
#include <memory>

#include "widgets/labeling/labeling_task.h"

class QAction;
class QMenu;
class QUndoStack;
class QWidget;

namespace sb {

class KitchenReplay;
class LabelingPanel;
class ProjectHost;
class RobotViewController;
class SkillsController;

class LabelingController : public QObject {
    Q_OBJECT

public:
    LabelingController(ProjectHost& host, SkillsController& skills, RobotViewController& view,
                       QUndoStack* undo, QWidget* parent);

    LabelingPanel* panel() const { return panel_; }
    // Tools > Label with (also the Skills dock's Label button).
    QMenu* menu() const { return menu_; }

    // Proposals for the selected skill or all skills from the offline labeler or the VLM of
    // the settings; false (with a status message) when nothing can be labeled or a run is going
    // on. finished follows.
    bool labelSkills(bool all, bool useVlm);
    bool isLabeling() const { return task_->isRunning(); }
    void cancel() { task_->requestStop(); }
    // Ends a run whose skills are going away; nothing it had not delivered arrives later.
    void stop();
    // Accept / Reject proposal `row`, and Accept all at or above a confidence: undoable
    // commands. False when there is nothing to do.
    bool acceptProposal(int row);
    bool rejectProposal(int row);
    int acceptProposalsAbove(double threshold);
    // The project's proposals into the panel (not an edit); the skills table shows them too.
    void restoreProposals();
    // The grid options of the settings, after Tools > Settings.
    void applySettings();

signals:
    void finished(const sb::LabelingOutcome& outcome);

private:
    void createMenu();
    void updateActions();
    void onProposed(const LabelProposal& proposal);
    void finish(const LabelingOutcome& outcome);
    void onProposalsChanged();
    // How many proposals wait for an answer, as the panel's status says it.
    QString pendingText() const;
    std::shared_ptr<const KitchenReplay> replayOfSkill(int skillId) const;

    ProjectHost& host_;
    SkillsController& skills_;
    RobotViewController& view_;
    QUndoStack* undo_;
    LabelingTask* task_;
    LabelingPanel* panel_;
    bool restoring_ = false;  // restored proposals are not edits
    QMenu* menu_ = nullptr;
    QAction* selectedOffline_ = nullptr;
    QAction* selectedVlm_ = nullptr;
    QAction* allOffline_ = nullptr;
    QAction* allVlm_ = nullptr;
    QAction* cancel_ = nullptr;
};

}  // namespace sb
