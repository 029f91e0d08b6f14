// The Demonstrations dock and everything that brings data in: import on a worker thread, the
// problems it met, and the Channels step that corrects the pose map of a lab's own logs.
#pragma once

#include <QObject>
#include <filesystem>
#include <functional>
#include <memory>

#include "widgets/data/import_task.h"
#include "widgets/shell/background_work.h"

class QAction;
class QWidget;

namespace sb {

class ChannelsDialog;
class DemonstrationsPanel;
class ProblemsDialog;
class ProjectHost;
class RobotViewController;

class DataController : public QObject {
    Q_OBJECT

public:
    // `discoveryRunning` says whether new data would pull the data from under a discovery.
    DataController(ProjectHost& host, RobotViewController& view,
                   std::function<bool()> discoveryRunning, QWidget* parent);

    DemonstrationsPanel* panel() const { return panel_; }
    ProblemsDialog* problems() const { return problems_; }
    ChannelsDialog* channels() const { return channels_; }  // null until first shown
    std::shared_ptr<const Dataset> dataset() const { return dataset_; }
    void setDataset(std::shared_ptr<const Dataset> dataset);

    // What runs on the worker thread instead of reading `source` (the built-in kitchen).
    using ImportJob = std::function<ImportOutcome(const ImportProgressFn&, std::stop_token)>;
    // Imports on a worker thread, with importProgress per file; importFinished(ok) follows.
    // `forProject`: the data of a project being opened, which keeps the project's import
    // options and discovery.
    void beginImport(const std::filesystem::path& source, const ImportOptions& options,
                     bool forProject, ImportJob job = {});
    bool isImporting() const { return work_.isRunning(); }
    // Ends the import after the file being read; importFinished(false) follows, and the data
    // shown stays.
    void cancelImport() { work_.requestStop(); }
    // A folder or a file (relative to the working directory). When the project holds data,
    // asks first whether to open it in a new project or to replace the project's data
    // (ProjectHost::prepareForData). Either way the project keeps nothing derived from other
    // data: skills, models, labels, proposals and plans go when the import succeeds.
    void importPath(const QString& path);
    void openFolderWithDialog();
    void openFileWithDialog();
    // File > Open data folder, Open data file, Channels.
    QList<QAction*> createFileActions();
    // The problems of an import (or of a file that failed to open) into the log and the
    // problems dialog, which opens when one is an error.
    void reportProblems(const ImportOutcome& outcome, int loaded);
    void clearProblems();
    // File > Channels: the pose map of the loaded data as a form, with a preview on the robot.
    void showChannels();

signals:
    void importRunning(bool running, const QString& what);
    void importProgress(int read, int files);
    // A successful import's data, before the rest of the window hears of it.
    void datasetImported(std::shared_ptr<const sb::Dataset> dataset);
    // After the project took the data: `source` was imported (for a project being opened or
    // not).
    void imported(const std::filesystem::path& source, bool forProject);
    void importFinished(bool ok);

private:
    void finishImport(const ImportOutcome& outcome);
    // Shows the first demonstration on the robot; says what IK made of it.
    QString previewFirstDemo();

    ProjectHost& host_;
    RobotViewController& view_;
    std::function<bool()> discoveryRunning_;
    DemonstrationsPanel* panel_;
    ProblemsDialog* problems_;
    ChannelsDialog* channels_ = nullptr;
    std::shared_ptr<const Dataset> dataset_;
    ImportOptions pendingOptions_;
    bool pendingForProject_ = false;
    BackgroundWork work_{this};  // last: stopped first when the controller goes
};

}  // namespace sb
