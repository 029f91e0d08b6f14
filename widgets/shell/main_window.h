// The skillbench main window: the Demonstrations, Skills, Training, Labeling, Plan and Log
// docks, menus, import, skill discovery, machine labeling and project handling.
#pragma once

#include <QFutureWatcher>
#include <QMainWindow>
#include <QMessageBox>
#include <functional>
#include <memory>

#include "core/project/project.h"
#include "core/sim/scene.h"
#include "widgets/data/import_task.h"
#include "widgets/labeling/labeling_task.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/recent_files.h"
#include "widgets/robot_view/robot_load_task.h"

class QDockWidget;
class QLabel;
class QStackedWidget;
class QProgressBar;
class QUndoStack;

namespace sb {

class ChannelPlot;
class ChannelsDialog;
class DemoTableModel;
class DemonstrationsPanel;
class KitchenReplay;
class LabelingPanel;
class PlanPanel;
class StartView;
class RobotViewPanel;
class ProblemsDialog;
class SkillsPanel;
class TrainingPanel;
struct DiscoveryOutcome;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    // Asked when unsaved changes would be lost: Save, Discard or Cancel.
    using SavePrompt = std::function<QMessageBox::StandardButton()>;
    // Asked when a running discovery would be stopped: true means "stop it".
    using StopPrompt = std::function<bool()>;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Imports a folder or a file on a worker thread; importFinished(ok) follows. The data
    // becomes the project's dataset.
    void importPath(const QString& path);
    // File > New from built-in kitchen: writes 10 skills x 4 demos to dir and imports them.
    void newFromKitchen(const QString& dir);
    bool isImporting() const;
    // Reads a project file (errors go to the log and the problems dialog) and starts importing
    // its dataset; importFinished follows when it has one. Does not ask about unsaved changes.
    bool openProject(const QString& file);
    // Writes the project atomically; on success the window is no longer modified.
    bool saveProjectTo(const QString& file);
    // Empties the window. Does not ask about unsaved changes.
    void newProject();
    // Asks (through the prompts) whether to stop a running discovery, then what to do with
    // unsaved changes; true means "go ahead".
    bool confirmDiscardChanges();

    // File > Load robot (URDF): reads the robot and its meshes on a worker thread with the
    // package search paths of the settings; robotLoaded(ok) follows. On success it is drawn in
    // the kitchen (the 3D view opens), used for every replay, and remembered for the next start;
    // on failure the robot drawn stays. `file` empty: the bundled UR10.
    void loadRobot(const QString& file);
    // From loadRobot until robotLoaded is emitted.
    bool isLoadingRobot() const;
    // The robot replays use; null until the first load finished (replays then use the bundled).
    std::shared_ptr<const RobotModel> robot() const { return robot_; }

    // File > Export labels: the skills' labels as JSON, written atomically; false (logged and
    // shown) when the disk refuses.
    bool exportLabelsTo(const QString& file);

    // Label with… (main_window_labeling.cpp): proposals for the selected skill or all skills
    // from the offline labeler or the VLM of the settings, on a worker thread; false (with a
    // status message) when nothing can be labeled or a run is going on. labelingFinished follows.
    bool labelSkills(bool all, bool useVlm);
    bool isLabeling() const { return labelingTask_->isRunning(); }
    void cancelLabeling() { labelingTask_->requestStop(); }
    // Accept / Reject proposal `row` of the Labeling panel, and Accept all at or above a
    // confidence: undoable commands. False when there is nothing to do.
    bool acceptProposal(int row);
    bool rejectProposal(int row);
    int acceptProposalsAbove(double threshold);
    LabelingPanel* labelingPanel() const { return labeling_; }

    bool isProjectModified() const { return modified_; }
    QString projectFile() const { return projectFile_; }
    const Project& project() const { return project_; }
    const Dataset* dataset() const { return dataset_.get(); }

    DemonstrationsPanel* demonstrationsPanel() const { return demos_; }
    DemoTableModel* demoModel() const;
    ChannelPlot* channelPlot() const;
    ProblemsDialog* problemsDialog() const { return problems_; }
    LogView* logView() const { return log_; }
    RobotViewPanel* robotPanel() const { return robotPanel_; }
    // File > Channels: the pose map of the loaded data as a form (null until first shown). It
    // opens by itself after an import whose columns are not the demonstrator's own.
    ChannelsDialog* channelsDialog() const { return channels_; }
    void showChannels();
    TrainingPanel* trainingPanel() const { return training_; }
    SkillsPanel* skillsPanel() const { return skills_; }
    // Edit > Undo / Redo act on this stack; label edits are its commands.
    QUndoStack* undoStack() const { return undoStack_; }

    // Tests answer the unsaved-changes question without a modal box.
    void setUnsavedChangesPrompt(SavePrompt prompt) { savePrompt_ = std::move(prompt); }
    void setStopDiscoveryPrompt(StopPrompt prompt) { stopPrompt_ = std::move(prompt); }

signals:
    void importFinished(bool ok);
    void robotLoaded(bool ok);
    void labelingFinished(const sb::LabelingOutcome& outcome);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createDocks();
    void createMenus();
    void createFileMenu();
    void createStatusBar();
    void rebuildRecentMenu();
    void restoreLayout();
    void saveLayout() const;

    void openProjectWithDialog();
    void openDataFolderWithDialog();
    void openDataFileWithDialog();
    void openRecent(const QString& path, bool isProject);
    bool save();
    bool saveAs();
    void showSettings();
    void showAbout();

    void beginImport(const std::filesystem::path& source, const ImportOptions& options,
                     bool forProject, QFuture<ImportOutcome> future = {});
    void finishImport();
    void reportProblems(const ImportOutcome& outcome, int loaded);
    void showDataset(std::shared_ptr<const Dataset> dataset);
    void setImporting(bool importing, const QString& what = {});
    void setModified(bool modified);
    void updateTitle();
    void log(LogView::Level level, const QString& text);

    // The Channels step (main_window_channels.cpp).
    static bool needsChannelsStep(const PoseMap& map);
    // Shows the first demonstration on the robot; says what IK made of it.
    QString previewFirstDemo();

    // Skill discovery (main_window_discovery.cpp).
    void createDiscoveryDocks(QDockWidget* logDock);
    std::filesystem::path discoveryBase() const;
    bool confirmStopDiscovery();
    void stopDiscoveryForNewProject();
    void finishDiscovery(const DiscoveryOutcome& outcome);
    void loadDiscovery();
    void showSkill(int row);
    void showKitchenView();  // the 3D kitchen at rest, created on first use
    void onDemoSelectionChanged(const std::vector<int>& demos);

    // The robot in the 3D view (main_window_discovery.cpp).
    void beginRobotLoad(const QString& file, bool show);
    void finishRobotLoad();
    void loadRobotWithDialog();
    void reloadRobotForNewPackagePaths();
    void updateRobotStatus();

    // Skill labels (main_window_labels.cpp).
    void createEditMenu();
    void exportLabelsWithDialog();
    // Gives the skills the project's labels that belong to them (same discovery folder, skill
    // id and members); the others are dropped with a log line.
    void restoreLabels();
    void onLabelsChanged();
    std::string discoveryName() const;

    // Machine labeling (main_window_labeling.cpp).
    void createLabelingDock(QDockWidget* tabWith);
    QMenu* createLabelMenu();
    void updateLabelActions();
    void onProposed(const LabelProposal& proposal);
    void finishLabeling(const LabelingOutcome& outcome);
    void onProposalsChanged();
    // The project's proposals into the panel (not an edit); the skills table shows them too.
    void restoreProposals();
    // Ends a run whose skills are going away; nothing it had not delivered arrives later.
    void stopLabeling();
    void applyLabelingSettings();
    std::shared_ptr<const KitchenReplay> replayOfSkill(int skillId) const;

    // Plans (main_window_plan.cpp).
    void createPlanDock(QDockWidget* tabWith);
    // The discovery's skill model, the labels and the robot into the Plan panel.
    void updatePlanSkills();
    // The project's plan into the panel (not an edit), then updatePlanSkills.
    void restorePlans();

    Project project_;
    QString projectFile_;
    bool modified_ = false;
    std::shared_ptr<const Dataset> dataset_;
    ImportOptions pendingOptions_;
    bool pendingForProject_ = false;
    SavePrompt savePrompt_;
    StopPrompt stopPrompt_;
    RecentFiles recentProjects_{QStringLiteral("recent/projects")};
    RecentFiles recentData_{QStringLiteral("recent/data")};

    QFutureWatcher<ImportOutcome>* watcher_;
    QUndoStack* undoStack_;
    bool restoringLabels_ = false;  // restored labels are not edits: the project stays unmodified
    DemonstrationsPanel* demos_ = nullptr;
    StartView* startView_ = nullptr;
    QStackedWidget* center_ = nullptr;      // the start view until data is loaded, then 3D
    RobotViewPanel* robotPanel_ = nullptr;  // created with the first dataset (Qt3D is costly)
    ChannelsDialog* channels_ = nullptr;
    std::unique_ptr<KitchenScene> scene_;  // the default kitchen the 3D view shows
    QFutureWatcher<RobotLoadOutcome>* robotWatcher_;
    std::shared_ptr<const RobotModel> robot_;
    bool robotBundled_ = true;
    bool showLoadedRobot_ = false;  // a load the user asked for opens the 3D view when done
    QString robotFailure_;          // why the last load failed, shown until one succeeds
    bool robotFallback_ = false;    // the bundled robot is loading because the asked one failed
    QString loadingRobot_;          // the file being loaded, for the status strip
    bool robotLoading_ = false;     // until finishRobotLoad ran, not only the worker
    TrainingPanel* training_ = nullptr;
    SkillsPanel* skills_ = nullptr;
    LabelingPanel* labeling_ = nullptr;
    LabelingTask* labelingTask_ = nullptr;
    bool restoringProposals_ = false;  // like restoringLabels_
    PlanPanel* plan_ = nullptr;
    bool restoringPlans_ = false;  // like restoringLabels_
    QAction* labelSelectedOffline_ = nullptr;
    QAction* labelSelectedVlm_ = nullptr;
    QAction* labelAllOffline_ = nullptr;
    QAction* labelAllVlm_ = nullptr;
    QAction* cancelLabeling_ = nullptr;
    QMenu* labelMenu_ = nullptr;
    std::vector<int> skillDemos_;  // the demos selected for the skill whose band is shown
    LogView* log_ = nullptr;
    ProblemsDialog* problems_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QLabel* busyLabel_ = nullptr;
    QProgressBar* busyBar_ = nullptr;
    QList<QAction*> blockedWhileImporting_;
    QList<QAction*> cameraActions_;  // enabled once the 3D view exists
};

}  // namespace sb
