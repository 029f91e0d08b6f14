// The open project: the project itself, its file, whether it changed since it was saved, and
// New, Open, Save and Save As with the question that guards unsaved changes; File > Recent. It is
// the ProjectHost the feature controllers see, and it restores them when a project comes.
#pragma once

#include <QMessageBox>
#include <QObject>
#include <filesystem>
#include <functional>

#include "widgets/shell/project_host.h"

class QAction;
class QMainWindow;
class QMenu;
class QMimeData;

namespace sb {

class DataController;
class LabelingController;
class LogView;
class PlanningController;
class RecentMenu;
class TrainingController;

class ProjectSession : public QObject, public ProjectHost {
    Q_OBJECT

public:
    // Asked when unsaved changes would be lost: Save, Discard or Cancel.
    using SavePrompt = std::function<QMessageBox::StandardButton()>;
    // Asked when data is opened while the project holds data (the argument names the data).
    using DataPrompt = std::function<DataTarget(const QString& source)>;
    // The controllers a new or opened project is handed to.
    struct Features {
        DataController* data = nullptr;
        TrainingController* training = nullptr;
        LabelingController* labeling = nullptr;
        PlanningController* planning = nullptr;
    };

    // The title and status bar of `window` tell the project's name and state.
    ProjectSession(QMainWindow* window, LogView* log);
    void setFeatures(const Features& features);

    // ProjectHost
    const Project& project() const override { return project_; }
    QString projectFile() const override { return file_; }
    void changeProject(const std::function<void(Project&)>& edit) override;
    const Dataset* dataset() const override;
    DataTarget prepareForData(const QString& source) override;
    void log(LogView::Level level, const QString& text) override;
    void showStatus(const QString& text) override;

    bool isModified() const { return modified_; }
    // Empties the window. Does not ask about unsaved changes.
    void newProject();
    // New project, then the built-in kitchen (10 skills x 4 demos written to dir) imported.
    void newFromKitchen(const QString& dir);
    // Reads a project file (errors go to the log and the problems dialog) and starts importing
    // its dataset. Does not ask about unsaved changes.
    bool openProject(const QString& file);
    // Writes the project atomically; on success it is no longer modified.
    bool saveProjectTo(const QString& file);
    bool save();  // Save As when it has no file yet
    bool saveAs();
    void openProjectWithDialog();
    // A dropped or recent path: data imports into the open project, a project replaces it.
    void openPath(const QString& path, bool isProject);
    // openPath, for a path that may have gone since it was listed (then it leaves the list).
    void openRecent(const QString& path, bool isProject);
    // Asks whether to stop a running discovery, then what to do with unsaved changes; true
    // means "go ahead".
    bool confirmDiscardChanges();
    // Tests answer the unsaved-changes question without a modal box.
    void setUnsavedChangesPrompt(SavePrompt prompt) { savePrompt_ = std::move(prompt); }
    // Tests answer the open-data question without a modal box.
    void setOpenDataPrompt(DataPrompt prompt) { dataPrompt_ = std::move(prompt); }
    // Asked when a save failed (the argument is the error): true means Save As.
    using SaveFailedPrompt = std::function<bool(const QString& error)>;
    void setSaveFailedPrompt(SaveFailedPrompt prompt) { saveFailedPrompt_ = std::move(prompt); }
    // Tests choose the Save As file (from the current one) without a file dialog.
    void setSaveAsChooser(std::function<QString(const QString&)> choose) {
        saveAsChooser_ = std::move(choose);
    }
    // File > New from built-in kitchen, New project, Open project, Save, Save as.
    QList<QAction*> createFileActions();
    // File > Recent, filled into `menu`.
    void createRecentMenu(QMenu* menu);
    // Whether a drag holds a local path that can be dropped (not while importing).
    bool canOpenDropped(const QMimeData& mime) const;
    // The first dropped path is opened (openPath); more are named in the log as left out.
    void openDropped(const QMimeData& mime);

signals:
    // The data goes away (New, Open): the window empties its docks.
    void dataClosed();

private:
    void dataImported(const std::filesystem::path& source, bool forProject);
    DataTarget askDataTarget(const QString& source);
    bool askSaveAsAfterFailure(const QString& error);
    // The project replaced: running work stopped, proposals and plans restored, data closed.
    void replaceProject(Project project, const QString& file);
    void setModified(bool modified);

    QMainWindow* window_;
    LogView* log_;
    Features features_;
    Project project_;
    QString file_;
    bool modified_ = false;
    SavePrompt savePrompt_;
    DataPrompt dataPrompt_;
    SaveFailedPrompt saveFailedPrompt_;
    std::function<QString(const QString&)> saveAsChooser_;
    RecentMenu* recent_ = nullptr;
};

// "skillbench projects (*.sbproj)" for file dialogs; whether a path names a project file.
QString projectFileFilter();
bool isProjectFile(const QString& path);

}  // namespace sb
