// Runs sb::runDiscovery on a worker thread and hands its progress to the GUI thread (throttled);
// plus the small pieces around it: choosing the folder, reading it back.
#pragma once

#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/data/ground_truth.h"
#include "core/discovery/discovery.h"
#include "core/discovery/slurm.h"
#include "widgets/shell/background_work.h"

namespace sb {

// Where a discovery with these settings goes, given the folder it would normally use.
struct DiscoveryFolder {
    std::filesystem::path dir;
    bool resume = false;   // dir holds a report of the same data and settings: continue it
    int finishedRuns = 0;  // runs already in that report
    // The folders passed over, each with why (another fold's results, or a report that cannot
    // be read); they are left as they are.
    std::vector<std::string> skipped;
};

// `base` when it holds no report (fresh) or a report of the same demos, channels and fold
// settings (resume); otherwise a new sibling folder "<base>-2", "-3", ... (fresh), so results
// of other settings are never overwritten.
DiscoveryFolder chooseDiscoveryFolder(const std::filesystem::path& base, const Dataset& dataset,
                                      const FoldSettings& settings);

// Reads a finished discovery back without training: report.json, then selected.model, and
// decodes the skills again for `dataset` (narrowed to the report's channels). Throws
// InputError/CheckpointError/std::invalid_argument whose message names the file at fault.
DiscoveryReport loadDiscoveryFolder(const std::filesystem::path& dir, const Dataset& dataset);

// `base` when it holds nothing yet (fresh) or a fold already submitted to Slurm with the same
// demos, channels and settings (resume: watch it); otherwise a new sibling, like
// chooseDiscoveryFolder. A folder of a local discovery is passed over: its runs are not tasks.
DiscoveryFolder chooseClusterFolder(const std::filesystem::path& base, const Dataset& dataset,
                                    const FoldSettings& settings);

// A discovery whose runs are Slurm tasks (slurm.h) rather than worker threads.
struct ClusterRequest {
    SlurmOptions options;       // of a new submission
    std::filesystem::path cli;  // the skillbench-cli the tasks run
};

struct DiscoveryRequest {
    std::shared_ptr<const Dataset> dataset;  // already narrowed to the chosen channels
    FoldSettings settings;
    std::filesystem::path dir;
    bool resume = false;
    std::optional<GroundTruth> truth;  // feeds the metrics only
    // Set: the fold runs on the cluster; with `resume`, the one already submitted in `dir`.
    std::optional<ClusterRequest> cluster;
};

struct DiscoveryOutcome {
    std::filesystem::path dir;
    DiscoveryReport report;
    bool stopped = false;  // ended by a stop request: the report holds the finished runs only
    QString error;         // non-empty when the discovery failed
    QString jobs;          // a cluster fold's Slurm job ids ("12 15"); empty for a local one
};

class DiscoveryTask : public QObject {
    Q_OBJECT

public:
    // Progress reports per run and second that reach the GUI thread at most; the trainer
    // reports far more often, and a flooded event loop would freeze the window.
    static constexpr int kMaxUpdatesPerSecond = 20;

    explicit DiscoveryTask(QObject* parent = nullptr);
    ~DiscoveryTask() override;  // stops and joins

    // Does nothing while a discovery is running.
    void start(DiscoveryRequest request);
    // Returns at once; finished(outcome with stopped set) follows within an iteration per run.
    void requestStop();
    // Stops and joins (trainers check the stop token every iteration, so this is short).
    // Nothing the worker had not yet delivered is emitted afterwards, not even finished.
    void stopAndWait();
    bool isRunning() const { return work_.isRunning(); }

signals:
    void runProgress(int run, const sb::TrainProgress& progress);
    void runFinished(int run, const sb::RunResult& result);
    void retrainProgress(const sb::TrainProgress& progress);
    void message(const QString& text);
    // A cluster fold: submitted (its first job id), and each look at the queue.
    void clusterSubmitted(const QString& job);
    void clusterProgress(const sb::SlurmProgress& progress);
    void finished(const sb::DiscoveryOutcome& outcome);

private:
    // The worker's part of a cluster fold: submit (or pick up), watch, merge.
    void runOnCluster(const DiscoveryRequest& request, const DiscoveryCallbacks& callbacks,
                      std::stop_token stop, const BackgroundWork::Post& post,
                      DiscoveryOutcome& outcome);

    BackgroundWork work_{this};
};

}  // namespace sb
