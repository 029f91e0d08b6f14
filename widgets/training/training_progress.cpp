// The Training dock's progress column.
#include "widgets/training/training_progress.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/discovery/discovery.h"
#include "widgets/training/loss_chart.h"

namespace sb {

QString TrainingProgress::clockText(double seconds) {
    const long long s = std::llround(std::max(0.0, seconds));
    if (s >= 3600) {
        return QStringLiteral("%1:%2:%3")
            .arg(s / 3600)
            .arg(s / 60 % 60, 2, 10, QLatin1Char('0'))
            .arg(s % 60, 2, 10, QLatin1Char('0'));
    }
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

TrainingProgress::TrainingProgress(QWidget* parent)
    : QWidget(parent), overall_(new QProgressBar(this)), jobsBox_(new QWidget(this)) {
    setObjectName(QStringLiteral("trainingProgress"));
    overall_->setObjectName(QStringLiteral("overallProgress"));
    overall_->setRange(0, 1000);
    overall_->setValue(0);
    overall_->setFormat(tr("Idle"));
    auto* jobs = new QGridLayout(jobsBox_);
    jobs->setContentsMargins(0, 0, 0, 0);
    jobs->setVerticalSpacing(2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(new QLabel(tr("Progress:"), this));
    layout->addWidget(overall_);
    layout->addSpacing(4);
    layout->addWidget(jobsBox_);
}

void TrainingProgress::begin(const std::vector<RunKey>& keys, int iterations, int finished,
                             int jobs) {
    keys_ = keys;
    const int runs = static_cast<int>(keys_.size());
    iterationsPerRun_ = iterations;
    runIteration_.assign(size_t(runs), 0);
    jobOfRun_.assign(size_t(runs), -1);
    finishedRuns_ = std::min(finished, runs);
    retrainIteration_ = 0;
    retrainBudget_ = retrainIterations(iterations);
    retraining_ = false;
    cluster_ = jobs == 0;
    doneAtStart_ = static_cast<long long>(finishedRuns_) * iterationsPerRun_;
    clock_.start();

    clearJobs();
    const int rows = std::max(1, std::min(jobs, runs - finishedRuns_));
    runOfJob_.assign(size_t(rows), -1);
    auto* grid = static_cast<QGridLayout*>(jobsBox_->layout());
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    for (int j = 0; j < rows; ++j) {
        auto* label = new QLabel(cluster_ ? tr("Cluster: submitting …") : tr("Job %1: waiting").arg(j + 1), jobsBox_);
        auto* bar = new QProgressBar(jobsBox_);
        bar->setObjectName(QStringLiteral("jobProgress%1").arg(j));
        bar->setRange(0, std::max(1, iterationsPerRun_));
        bar->setValue(0);
        bar->setFormat(QStringLiteral("%v / %m"));
        bar->setFont(small);
        bar->setMaximumHeight(fontMetrics().height() + 4);
        grid->addWidget(label, 2 * j, 0);
        grid->addWidget(bar, 2 * j + 1, 0);
        jobLabels_.push_back(label);
        jobBars_.push_back(bar);
    }
    updateOverall();
}

void TrainingProgress::clearJobs() {
    for (QLabel* label : jobLabels_) delete label;
    for (QProgressBar* bar : jobBars_) delete bar;
    jobLabels_.clear();
    jobBars_.clear();
    runOfJob_.clear();
}

int TrainingProgress::jobFor(int run) {
    int& job = jobOfRun_[size_t(run)];
    if (job >= 0) return job;
    const auto free = std::find(runOfJob_.begin(), runOfJob_.end(), -1);
    if (free == runOfJob_.end()) return -1;
    job = static_cast<int>(free - runOfJob_.begin());
    runOfJob_[size_t(job)] = run;
    const RunKey& key = keys_[size_t(run)];
    jobLabels_[size_t(job)]->setText(
        QStringLiteral("<span style=\"color:%1\">■</span> ").arg(LossChart::slotColor(job).name()) +
        tr("Job %1: K = %2, seed %3").arg(job + 1).arg(key.size).arg(key.seed).toHtmlEscaped());
    emit jobStarted(run, job);
    return job;
}

void TrainingProgress::runProgress(int run, const TrainProgress& progress) {
    if (run < 0 || run >= static_cast<int>(keys_.size())) return;
    runIteration_[size_t(run)] = std::min(progress.iteration, iterationsPerRun_);
    if (const int job = jobFor(run); job >= 0) {
        jobBars_[size_t(job)]->setMaximum(std::max(1, progress.iterations));
        jobBars_[size_t(job)]->setValue(progress.iteration);
    }
    updateOverall();
}

void TrainingProgress::runFinished(int run) {
    if (run < 0 || run >= static_cast<int>(keys_.size())) return;
    ++finishedRuns_;
    runIteration_[size_t(run)] = iterationsPerRun_;
    const int job = jobOfRun_[size_t(run)];
    if (!cluster_ && job >= 0 && job < static_cast<int>(runOfJob_.size())) {
        runOfJob_[size_t(job)] = -1;
        jobLabels_[size_t(job)]->setText(tr("Job %1: waiting").arg(job + 1));
        jobBars_[size_t(job)]->setValue(0);
    }
    updateOverall();
}

void TrainingProgress::clusterProgress(const SlurmProgress& p) {
    if (jobLabels_.empty() || retraining_) return;
    QString text = tr("Cluster: %1 running, %2 waiting").arg(p.running).arg(p.pending);
    if (p.retrying > 0) text += tr(", %n resubmitted", nullptr, p.retrying);
    if (p.failed > 0) text += tr(", %n failed", nullptr, p.failed);
    jobLabels_.front()->setText(text);
    jobBars_.front()->setRange(0, std::max(1, p.total));
    jobBars_.front()->setValue(p.running);
    jobBars_.front()->setFormat(tr("%v of %m running"));
}

void TrainingProgress::retrainProgress(const TrainProgress& progress) {
    if (jobBars_.empty()) return;
    if (!retraining_) {
        retraining_ = true;
        for (size_t j = 0; j < jobLabels_.size(); ++j) {
            jobLabels_[j]->setText(j == 0 ? tr("Self-supervised model")
                                          : tr("Job %1: done").arg(j + 1));
            jobBars_[j]->setValue(0);
            jobBars_[j]->setFormat(QStringLiteral("%v / %m"));
        }
    }
    retrainIteration_ = progress.iteration;
    retrainBudget_ = std::max(1, progress.iterations);
    jobBars_.front()->setMaximum(retrainBudget_);
    jobBars_.front()->setValue(progress.iteration);
    updateOverall();
}

void TrainingProgress::updateOverall() {
    const int runs = static_cast<int>(keys_.size());
    long long done = retrainIteration_ + doneAtStart_;
    for (int i : runIteration_) done += i;
    const long long total = static_cast<long long>(runs) * iterationsPerRun_ + retrainBudget_;
    const double fraction = total > 0 ? std::min(1.0, double(done) / double(total)) : 0.0;
    overall_->setValue(static_cast<int>(std::lround(fraction * overall_->maximum())));

    // The ETA extrapolates this start only: resumed runs took no time now.
    const double now = double(done - doneAtStart_) / double(std::max(1LL, total - doneAtStart_));
    const double elapsed = elapsedSeconds();
    const QString eta = now > 0.01 && elapsed > 0.5 ? clockText(elapsed * (1.0 - now) / now)
                                                    : QStringLiteral("–:––");
    overall_->setFormat(
        retraining_
            ? tr("Self-supervised retraining · ETA %1").arg(eta)
        : cluster_ ? tr("%1/%2 runs done · ETA %3").arg(finishedRuns_).arg(runs).arg(eta)
                   : tr("Run %1/%2 · ETA %3").arg(std::min(finishedRuns_ + 1, runs)).arg(runs).arg(eta));
}

void TrainingProgress::end(const QString& text, bool done) {
    clearJobs();  // only worth their space while jobs run
    if (done) overall_->setValue(overall_->maximum());
    overall_->setFormat(text);
}

}  // namespace sb
