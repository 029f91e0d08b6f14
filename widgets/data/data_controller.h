// The Demonstrations dock and everything that brings data in: import on a worker thread, the
// problems it met, and the Channels step that corrects the pose map of a lab's own logs.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <filesystem>
#include <functional>
#include <memory>

#include "widgets/data/import_task.h"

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

    // Imports on a worker thread; importFinished(ok) follows. `forProject`: the data of a
    // project being opened, which keeps the project's import options and discovery. `future`
    // set: that import runs instead of one of `source`.
    void beginImport(const std::filesystem::path& source, const ImportOptions& options,
                     bool forProject, QFuture<ImportOutcome> future = {});
    bool isImporting() const { return watcher_->isRunning(); }
    // A folder or a file (relative to the working directory), into the open project.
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
    // A successful import's data, before the rest of the window hears of it.
    void datasetImported(std::shared_ptr<const sb::Dataset> dataset);
    // After the project took the data: `source` was imported (for a project being opened or
    // not).
    void imported(const std::filesystem::path& source, bool forProject);
    void importFinished(bool ok);

private:
    void finishImport();
    // Shows the first demonstration on the robot; says what IK made of it.
    QString previewFirstDemo();

    ProjectHost& host_;
    RobotViewController& view_;
    std::function<bool()> discoveryRunning_;
    DemonstrationsPanel* panel_;
    ProblemsDialog* problems_;
    ChannelsDialog* channels_ = nullptr;
    QFutureWatcher<ImportOutcome>* watcher_;
    std::shared_ptr<const Dataset> dataset_;
    ImportOptions pendingOptions_;
    bool pendingForProject_ = false;
};

}  // namespace sb
