// The Training dock's progress column: an overall bar with run count and ETA, and one bar per
// job (worker thread) naming the run it trains.
#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <vector>

#include "core/discovery/fold.h"
#include "core/discovery/slurm.h"

class QLabel;
class QProgressBar;

namespace sb {

class TrainingProgress : public QWidget {
    Q_OBJECT

public:
    explicit TrainingProgress(QWidget* parent = nullptr);

    // A fold of `keys` runs of `iterations` each, `finished` of them done before this start
    // (resumed from disk), trained by `jobs` workers, or by cluster tasks when `jobs` is 0; the
    // self-supervised retraining follows.
    void begin(const std::vector<RunKey>& keys, int iterations, int finished, int jobs);
    // A look at the cluster's queue: the one row says what runs and waits there.
    void clusterProgress(const SlurmProgress& progress);
    void runProgress(int run, const TrainProgress& progress);
    void runFinished(int run);
    void retrainProgress(const TrainProgress& progress);
    // Idle again: the job rows go, the overall bar says `text` (full when `done`).
    void end(const QString& text, bool done);

    int finishedRuns() const { return finishedRuns_; }
    double elapsedSeconds() const { return clock_.elapsed() / 1000.0; }
    QProgressBar* overallBar() const { return overall_; }
    const std::vector<QProgressBar*>& jobBars() const { return jobBars_; }

    // "1:20", or "1:02:03" past an hour.
    static QString clockText(double seconds);

signals:
    // A job row took up a run: the loss chart colours that run's curves like the row.
    void jobStarted(int run, int job);

private:
    int jobFor(int run);
    void clearJobs();
    void updateOverall();

    std::vector<RunKey> keys_;
    int iterationsPerRun_ = 0;
    std::vector<int> runIteration_;
    std::vector<int> jobOfRun_;  // job row showing each run, -1 when none
    std::vector<int> runOfJob_;  // run shown in each job row, -1 when idle
    int finishedRuns_ = 0;
    int retrainIteration_ = 0;
    int retrainBudget_ = 0;
    bool retraining_ = false;
    bool cluster_ = false;
    long long doneAtStart_ = 0;  // iterations of the runs resumed from disk
    QElapsedTimer clock_;

    QProgressBar* overall_;
    QWidget* jobsBox_;
    std::vector<QLabel*> jobLabels_;
    std::vector<QProgressBar*> jobBars_;
};

}  // namespace sb
