// The skillbench main window: assembles the docks of the feature controllers (Demonstrations,
// Skills, Training, Labeling, Plan), the Log and the 3D view, builds the menus, and holds the
// project the controllers work on (the ProjectHost they see).
#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <functional>
#include <memory>

#include "core/project/project.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/project_host.h"

class QLabel;
class QProgressBar;
class QUndoStack;

namespace sb {

class ChannelPlot;
class ChannelsDialog;
class DataController;
class DemoTableModel;
class DemonstrationsPanel;
class LabelingController;
class LabelingPanel;
class PlanningController;
class ProblemsDialog;
class RecentMenu;
class RobotViewController;
class RobotViewPanel;
class SkillsController;
class SkillsPanel;
class TrainingController;
class TrainingPanel;
struct RobotModel;

class MainWindow : public QMainWindow, private ProjectHost {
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
    // File > Load robot (URDF): see RobotViewController::loadRobot; robotLoaded(ok) follows.
    // `file` empty: the bundled UR10.
    void loadRobot(const QString& file);
    bool isLoadingRobot() const;
    std::shared_ptr<const RobotModel> robot() const;

    bool isProjectModified() const { return modified_; }
    QString projectFile() const override { return projectFile_; }
    const Project& project() const override { return project_; }
    const Dataset* dataset() const override;

    // The feature controllers, and their panels.
    DataController* data() const { return data_; }
    RobotViewController* robotView() const { return robotView_; }
    SkillsController* skills() const { return skills_; }
    TrainingController* training() const { return training_; }
    LabelingController* labeling() const { return labeling_; }
    PlanningController* planning() const { return planning_; }
    DemonstrationsPanel* demonstrationsPanel() const;
    DemoTableModel* demoModel() const;
    ChannelPlot* channelPlot() const;
    ProblemsDialog* problemsDialog() const;
    // File > Channels (null until first shown). It opens by itself after an import whose columns
    // are not the demonstrator's own.
    ChannelsDialog* channelsDialog() const;
    RobotViewPanel* robotPanel() const;  // null until data or a robot was shown
    TrainingPanel* trainingPanel() const;
    SkillsPanel* skillsPanel() const;
    LabelingPanel* labelingPanel() const;
    LogView* logView() const { return log_; }
    // Edit > Undo / Redo act on this stack; label, proposal and plan edits are its commands.
    QUndoStack* undoStack() const { return undoStack_; }

    // Tests answer the unsaved-changes question without a modal box.
    void setUnsavedChangesPrompt(SavePrompt prompt) { savePrompt_ = std::move(prompt); }
    void setStopDiscoveryPrompt(StopPrompt prompt);

signals:
    void importFinished(bool ok);
    void robotLoaded(bool ok);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // ProjectHost
    void changeProject(const std::function<void(Project&)>& edit) override;
    void log(LogView::Level level, const QString& text) override;
    void showStatus(const QString& text) override;

    void createControllers();
    QDockWidget* addDock(QWidget* panel, const QString& title, const char* name,
                         Qt::DockWidgetArea area);
    void createDocks();
    void createMenus();
    void createFileMenu();
    void createStatusBar();
    void restoreLayout();
    void saveLayout() const;

    void openPath(const QString& path, bool isProject);
    void openRecent(const QString& path, bool isProject);
    void openProjectWithDialog();
    bool save();
    bool saveAs();
    void showSettings();
    void showAbout();

    // New data (null: none) to every dock.
    void showDataset(std::shared_ptr<const Dataset> dataset);
    void dataImported(const std::filesystem::path& source, bool forProject);
    void setImporting(bool importing, const QString& what);
    void setModified(bool modified);
    void onRobotLoaded(bool ok);

    Project project_;
    QString projectFile_;
    bool modified_ = false;
    SavePrompt savePrompt_;
    QUndoStack* undoStack_;
    LogView* log_ = nullptr;
    RobotViewController* robotView_ = nullptr;
    DataController* data_ = nullptr;
    SkillsController* skills_ = nullptr;
    LabelingController* labeling_ = nullptr;
    TrainingController* training_ = nullptr;
    PlanningController* planning_ = nullptr;
    RecentMenu* recent_ = nullptr;
    QWidget* busy_ = nullptr;                 // label and bar in the status bar while importing
    QList<QAction*> blockedWhileImporting_;
};

}  // namespace sb
