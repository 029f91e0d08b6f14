// The skillbench main window: the docks of the feature controllers, the Log, the 3D view and
// the menus. The project lives in the ProjectSession.
#pragma once

#include <QMainWindow>

class QUndoStack;

namespace sb {

class AuthoringController;
class BusyIndicator;
class WindowLayout;
class DataController;
class LabelingController;
class LogView;
class PlanningController;
class ProjectSession;
class RobotViewController;
class SkillsController;
class TrainingController;
struct Dataset;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    ProjectSession* session() const { return session_; }
    DataController* data() const { return data_; }
    RobotViewController* robotView() const { return robotView_; }
    SkillsController* skills() const { return skills_; }
    TrainingController* training() const { return training_; }
    LabelingController* labeling() const { return labeling_; }
    PlanningController* planning() const { return planning_; }
    AuthoringController* authoring() const { return authoring_; }
    LogView* logView() const { return log_; }
    // Edit > Undo / Redo act on this stack; label, proposal and plan edits are its commands.
    QUndoStack* undoStack() const { return undoStack_; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createControllers();
    QDockWidget* addDock(QWidget* panel, const QString& title, const char* name,
                         Qt::DockWidgetArea area);
    void createDocks();
    void createMenus();
    void createFileMenu();
    void showSettings();

    // New data (null: none) to every dock.
    void showDataset(std::shared_ptr<const Dataset> dataset);

    QUndoStack* undoStack_;
    LogView* log_ = nullptr;
    ProjectSession* session_ = nullptr;
    RobotViewController* robotView_ = nullptr;
    DataController* data_ = nullptr;
    SkillsController* skills_ = nullptr;
    LabelingController* labeling_ = nullptr;
    TrainingController* training_ = nullptr;
    PlanningController* planning_ = nullptr;
    AuthoringController* authoring_ = nullptr;
    BusyIndicator* busy_ = nullptr;
    WindowLayout* layout_ = nullptr;
    QList<QAction*> blockedWhileImporting_;
};

}  // namespace sb
