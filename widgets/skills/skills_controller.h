// The Skills dock: the discovered skills with their labels, kept in the project and restored with
// the skills; a selected skill is drawn over its demonstrations and performed in 3D; File >
// Export labels.
#pragma once

#include <QObject>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/render/kitchen_replay.h"
#include "widgets/shell/background_work.h"

class QAction;
class QUndoStack;
class QWidget;

namespace sb {

class DemonstrationsPanel;
class KitchenReplay;
class ProjectHost;
class RobotViewController;
class SkillsPanel;
struct DiscoveryReport;

class SkillsController : public QObject {
    Q_OBJECT

public:
    SkillsController(ProjectHost& host, DemonstrationsPanel* demos, RobotViewController& view,
                     QUndoStack* undo, QWidget* parent);

    SkillsPanel* panel() const { return panel_; }
    // New skills (the band of an old one leaves the plot), then the project's labels that
    // belong to them.
    void setReport(const DiscoveryReport& report);
    void clear();
    // The selected demos in the 3D view again (after the robot changed).
    void showSelectedDemos();
    // Gives the skills the project's labels that belong to them (same discovery folder, skill id
    // and members); the others are dropped with a log line. skillsChanged follows.
    void restoreLabels();
    // The labels as JSON, written atomically; false (logged and shown) when the disk refuses.
    bool exportLabelsTo(const QString& file);
    void exportLabelsWithDialog();
    // File > Export labels.
    QAction* createExportAction();

signals:
    // New skills or restored labels: what plans are made with changed.
    void skillsChanged();
    // The user edited a label.
    void labelsEdited();

private:
    void showSkill(int row);
    // A skill's band goes when the user picks other demos; the demos picked are shown in 3D.
    void onDemoSelectionChanged(const std::vector<int>& demos);
    // The demos as coloured paths in the 3D view, the robot playing the first. The arm's IK runs
    // on a worker thread; demos picked while it runs wait for it, and only the newest are shown,
    // so scrolling through thousands of demos never stalls the window.
    void showDemos(const std::vector<int>& demos);
    void startDemoReplay();
    // Shows `replay` (of what the plot shows) in the 3D view; the plot's cursor follows its
    // timeline while it is the one shown. A demo replay still being computed is then dropped.
    void play(std::shared_ptr<const KitchenReplay> replay);
    void followTimeline(double t);
    void onLabelsChanged();
    std::string discoveryName() const;

    ProjectHost& host_;
    DemonstrationsPanel* demos_;
    RobotViewController& view_;
    SkillsPanel* panel_;
    bool restoring_ = false;         // restored labels are not edits: the project stays unmodified
    std::vector<int> skillDemos_;    // the demos selected for the skill whose band is shown
    bool selectingMembers_ = false;  // showSkill is selecting the skill's demos
    std::weak_ptr<const KitchenReplay> played_;  // the last replay play() showed
    std::optional<ReplayPaths> pendingDemos_;    // the newest demos asked for, not yet started
    int replayRequests_ = 0;           // a demo replay is shown only if nothing was asked for since
    BackgroundWork replayWork_{this};  // last: joined before the members above go
};

}  // namespace sb
