// The Training dock: skill-discovery settings, Start/Cancel, progress per run and job, live losses.
#pragma once

#include <QWidget>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/data/demonstration.h"
#include "core/data/ground_truth.h"
#include "core/discovery/fold.h"
#include "core/discovery/slurm.h"
#include "widgets/shell/log_view.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLayout;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace sb {

class DiscoveryTask;
class LossChart;
class TrainingProgress;
struct DiscoveryFolder;
struct DiscoveryOutcome;
struct DiscoveryReport;
struct DiscoveryRequest;

class TrainingPanel : public QWidget {
    Q_OBJECT

public:
    // Where a discovery goes when this panel has not started one yet (asked at Start).
    using FolderFn = std::function<std::filesystem::path()>;

    explicit TrainingPanel(QWidget* parent = nullptr);
    ~TrainingPanel() override;

    // New data: every channel ticked; a running discovery keeps its own copy of the old data.
    void setDataset(std::shared_ptr<const Dataset> dataset);
    void setFolderProvider(FolderFn folder) { folderFn_ = std::move(folder); }
    // Labels file for the metrics in the log (evaluation only); empty = none.
    void setGroundTruth(const std::filesystem::path& file) { truth_ = file; }
    // A new project: the next Start asks the folder provider again.
    void forgetFolder() { dir_.clear(); }

    // A discovery saved in `dir` (a reopened project): its settings into the fields, the loss
    // curves of its runs (the selected one highlighted) and a summary in the status. Ignored
    // while a discovery runs.
    void showReport(const DiscoveryReport& report, const std::filesystem::path& dir);
    // A fold submitted to the cluster and not merged yet (a reopened project): its settings into
    // the fields, and watching it again (it merges once every run is done). False, with the
    // reason in the status, when `dir` holds no such fold of this data.
    bool watchCluster(const std::filesystem::path& dir);
    // The skillbench-cli the cluster tasks run (default: the one next to this program).
    void setClusterProgram(const std::filesystem::path& cli) { clusterProgram_ = cli; }

    // Validates the fields and starts on a worker thread; false (with the reason shown) if not.
    bool start();
    // Asks the running discovery to stop; the panel is idle once the workers noticed (< 1 s).
    void cancel();
    // Stops and joins at once (closing the window, another project); finished runs stay on disk.
    void stopAndWait();
    bool isRunning() const;

    // The fold the fields describe; on a bad field, `error` names it and the result is unusable.
    FoldSettings foldSettings(QString* error) const;
    // The folder of the running or last discovery.
    const std::filesystem::path& folder() const { return dir_; }
    int finishedRuns() const;
    QString statusText() const;

    QListWidget* channelList() const { return channels_; }
    QLineEdit* sizesEdit() const { return sizes_; }
    QSpinBox* seedsSpin() const { return seeds_; }
    QSpinBox* iterationsSpin() const { return iterations_; }
    QSpinBox* jobsSpin() const { return jobs_; }
    QSpinBox* latentSpin() const { return latent_; }
    QComboBox* runOnBox() const { return runOn_; }
    QLineEdit* partitionEdit() const { return partition_; }
    QSpinBox* arrayParallelismSpin() const { return arrayParallelism_; }
    QLineEdit* sharedFolderEdit() const { return sharedFolder_; }
    QProgressBar* overallBar() const;
    const std::vector<QProgressBar*>& jobBars() const;
    LossChart* lossChart() const { return chart_; }

signals:
    void logMessage(sb::LogView::Level level, const QString& text);
    // After every start: finished, stopped (report with the finished runs only) or failed.
    void discoveryFinished(const sb::DiscoveryOutcome& outcome);
    // The fold in `dir` was submitted to the cluster: the project remembers it till it merges.
    void clusterSubmitted(const std::filesystem::path& dir);

private:
    QWidget* createSettings();
    void createAdvanced();
    QWidget* createCluster();  // the Run on choice and the Slurm fields it shows
    bool onCluster() const;
    SlurmOptions slurmOptions() const;
    // Where and how the next start trains: a folder, and the cluster part of the request.
    bool prepareCluster(DiscoveryRequest& request, QString& error) const;
    QLayout* createButtons();
    QWidget* createProgress();
    void fillChannels();
    std::vector<std::string> checkedChannels() const;
    void checkSizes();
    // What to say of sizes larger than the number of demonstrations; empty when none is.
    QString sizesWarning(const FoldSettings& settings) const;
    void setRunning(bool running);
    void showStatus(const QString& text, bool error = false);
    std::optional<GroundTruth> groundTruth();  // of truth_; a warning in the log when unreadable
    void onRunProgress(int run, const TrainProgress& progress);
    void onRunFinished(int run, const RunResult& result);
    void onFinished(const DiscoveryOutcome& outcome);
    QString stoppedText(int finished) const;
    void showSettings(const FoldSettings& settings, const std::vector<std::string>& channels);
    void begin(DiscoveryRequest request, const DiscoveryFolder& folder);
    void markSelected(const DiscoveryReport& report);

    std::shared_ptr<const Dataset> dataset_;
    FolderFn folderFn_;
    std::filesystem::path truth_;
    std::filesystem::path dir_;

    std::vector<RunKey> keys_;  // the runs of the fold in progress (or the last one)

    DiscoveryTask* task_;
    TrainingProgress* progress_;
    LossChart* chart_;
    QListWidget* channels_ = nullptr;
    QLineEdit* sizes_ = nullptr;
    QSpinBox* seeds_ = nullptr;
    QSpinBox* iterations_ = nullptr;
    QToolButton* advancedToggle_ = nullptr;
    QWidget* advanced_ = nullptr;
    QSpinBox* jobs_ = nullptr;
    QSpinBox* batch_ = nullptr;
    QDoubleSpinBox* learningRate_ = nullptr;
    QSpinBox* latent_ = nullptr;
    QSpinBox* firstSeed_ = nullptr;
    QComboBox* runOn_ = nullptr;
    QWidget* cluster_ = nullptr;
    QLineEdit* partition_ = nullptr;
    QSpinBox* arrayParallelism_ = nullptr;
    QLineEdit* timeLimit_ = nullptr;
    QLineEdit* memory_ = nullptr;
    QLineEdit* sbatchArgs_ = nullptr;
    QLineEdit* sharedFolder_ = nullptr;
    std::filesystem::path clusterProgram_;
    bool clusterRun_ = false;  // the running (or last) discovery is a cluster fold
    QPushButton* start_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace sb
