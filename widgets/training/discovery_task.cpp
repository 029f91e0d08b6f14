// Runs sb::runDiscovery on a worker thread; the discovery folder.
#include "widgets/training/discovery_task.h"

#include <chrono>
#include <exception>

#include "core/data/channel_selection.h"
#include "core/model/checkpoint.h"
#include "core/util/diagnostic.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<std::string> demoIds(const Dataset& dataset) {
    std::vector<std::string> ids;
    ids.reserve(dataset.demos.size());
    for (const Demonstration& demo : dataset.demos) ids.push_back(demo.id);
    return ids;
}

// A report that cannot be read is not resumed, and not overwritten either.
// Whether the report is of this fold (its finished runs counted); `why` says why not.
bool resumable(const fs::path& report, const Dataset& dataset, const FoldSettings& settings,
               int& finishedRuns, std::string& why) {
    try {
        const DiscoveryReport old = loadReport(report);
        finishedRuns = static_cast<int>(old.runs.size());
        DiscoveryReport now;
        now.demoIds = demoIds(dataset);
        now.channels = dataset.channels;
        now.settings = settings;
        const std::optional<JsonDifference> d = foldDifference(old, now);
        if (!d) return true;
        why = report.parent_path().string() + " holds a discovery of other data or settings (" +
              d->path + ": " + d->was + " there, " + d->now + " now)";
    } catch (const std::exception& e) {
        why = report.parent_path().string() + " holds a report that cannot be read (" + e.what() +
              ")";
    }
    return false;
}

// Only worth a report when it says something new: the first and last report of a run always
// pass, the rest at most kMaxUpdatesPerSecond times a second.
bool due(Clock::time_point& last, const TrainProgress& progress) {
    const auto now = Clock::now();
    const auto gap = std::chrono::milliseconds(1000 / DiscoveryTask::kMaxUpdatesPerSecond);
    const bool edge = progress.iteration >= progress.iterations || last == Clock::time_point{};
    if (!edge && now - last < gap) return false;
    last = now;
    return true;
}

}  // namespace

DiscoveryFolder chooseDiscoveryFolder(const fs::path& base, const Dataset& dataset,
                                      const FoldSettings& settings) {
    std::vector<std::string> skipped;
    for (int n = 1;; ++n) {
        const fs::path dir = n == 1 ? base : fs::path(base.string() + "-" + std::to_string(n));
        const DiscoveryFiles files{dir};
        if (!fs::exists(files.report())) return {dir, false, 0, std::move(skipped)};
        int finished = 0;
        std::string why;
        if (resumable(files.report(), dataset, settings, finished, why))
            return {dir, true, finished, std::move(skipped)};
        skipped.push_back(std::move(why));
    }
}

DiscoveryFolder chooseClusterFolder(const fs::path& base, const Dataset& dataset,
                                    const FoldSettings& settings) {
    std::vector<std::string> skipped;
    const FoldSpec now = foldSpecOf(dataset, settings);
    for (int n = 1;; ++n) {
        const fs::path dir = n == 1 ? base : fs::path(base.string() + "-" + std::to_string(n));
        const FoldFolder fold{dir};
        const bool submitted = fs::exists(slurmFoldFile(dir));
        if (!submitted && !fs::exists(fold.spec()) && !fs::exists(DiscoveryFiles{dir}.report()))
            return {dir, false, 0, std::move(skipped)};
        try {
            if (!submitted) {
                skipped.push_back(dir.string() + " holds a discovery trained on this computer");
                continue;
            }
            const std::optional<JsonDifference> d = foldSpecDifference(loadFoldSpec(dir), now);
            if (!d)
                return {dir, true, fold.resultsOnDisk(int(foldRuns(settings).size())),
                        std::move(skipped)};
            skipped.push_back(dir.string() + " holds a cluster fold of other data or settings (" +
                              d->path + ": " + d->was + " there, " + d->now + " now)");
        } catch (const std::exception& e) {
            skipped.push_back(dir.string() + " holds a cluster fold that cannot be read (" +
                              e.what() + ")");
        }
    }
}

DiscoveryReport loadDiscoveryFolder(const fs::path& dir, const Dataset& dataset) {
    const DiscoveryFiles files{dir};
    DiscoveryReport report = loadReport(files.report());
    const int selected = report.selection.run;
    if (selected < 0 || selected >= static_cast<int>(report.runs.size())) {
        failAt(files.report(), 0, 0, "no run was selected (the discovery did not finish)",
               "selection");
    }
    if (report.demoIds != demoIds(dataset)) {
        failAt(files.report(), 0, 0,
               "was made from other demonstrations than " + dataset.source.string(), "demoIds");
    }
    const VqCnmp model = loadModel(files.selected());
    Dataset narrowed = selectChannels(dataset, report.channels);
    report.skills = discoveredSkills(model, narrowed, report.runs[size_t(selected)].assignment);
    return report;
}

DiscoveryTask::DiscoveryTask(QObject* parent) : QObject(parent) {}

DiscoveryTask::~DiscoveryTask() { stopAndWait(); }

void DiscoveryTask::start(DiscoveryRequest request) {
    const size_t runs = foldRuns(request.settings).size();
    work_.start([this, runs, request = std::move(request)](std::stop_token stop,
                                                           const BackgroundWork::Post& post) {
        // One slot per run: calls for one run never overlap, so no lock is needed.
        std::vector<Clock::time_point> lastReport(runs);
        Clock::time_point lastRetrain;
        DiscoveryCallbacks callbacks;
        callbacks.fold.progress = [&](int run, const TrainProgress& p) {
            if (!due(lastReport[size_t(run)], p)) return;
            post([this, run, p] { emit runProgress(run, p); });
        };
        callbacks.fold.finished = [&](int run, const RunResult& result, const VqCnmp*) {
            post([this, run, result] { emit runFinished(run, result); });
        };
        callbacks.retrainProgress = [&](const TrainProgress& p) {
            if (!due(lastRetrain, p)) return;
            post([this, p] { emit retrainProgress(p); });
        };
        callbacks.log = [&](const std::string& text) {
            post([this, text = QString::fromStdString(text)] { emit message(text); });
        };

        DiscoveryOutcome outcome;
        outcome.dir = request.dir;
        try {
            const GroundTruth* truth = request.truth ? &*request.truth : nullptr;
            if (request.cluster) {
                runOnCluster(request, callbacks, stop, post, outcome);
                post.last([this, outcome = std::move(outcome)] { emit finished(outcome); });
                return;
            }
            outcome.report = runDiscovery(*request.dataset, request.settings, request.dir,
                                          request.resume, truth, callbacks, stop);
            // A finished discovery always ends retrained; anything short of it was stopped.
            outcome.stopped = !outcome.report.retrained;
        } catch (const std::exception& e) {
            outcome.error = QString::fromStdString(e.what());
        }
        post.last([this, outcome = std::move(outcome)] { emit finished(outcome); });
    });
}

void DiscoveryTask::runOnCluster(const DiscoveryRequest& request,
                                 const DiscoveryCallbacks& callbacks, std::stop_token stop,
                                 const BackgroundWork::Post& post, DiscoveryOutcome& outcome) {
    const Dataset& dataset = *request.dataset;
    FoldSpec spec;
    SlurmFold fold;
    if (request.resume) {
        spec = loadFoldSpec(request.dir);
        checkFoldData(spec, dataset, request.dir);
        fold = loadSlurmFold(request.dir);
    } else {
        spec = foldSpecOf(dataset, request.settings);
        fold = submitSlurmFold(spec, request.cluster->options, request.dir, request.cluster->cli);
        post([this, job = QString::fromStdString(fold.jobs().back())] {
            emit clusterSubmitted(job);
        });
    }
    const std::optional<DiscoveryReport> report = finishSlurmFold(
        dataset, spec, request.dir, fold, request.truth ? &*request.truth : nullptr, callbacks,
        [&](const SlurmProgress& p) {
            for (int run : p.finished) {
                if (std::optional<RunResult> r = loadRunResult(spec, request.dir, run))
                    post([this, run, r = std::move(*r)] { emit runFinished(run, r); });
            }
            post([this, p] { emit clusterProgress(p); });
        },
        stop);
    for (const std::string& job : fold.jobs())
        outcome.jobs += (outcome.jobs.isEmpty() ? "" : " ") + QString::fromStdString(job);
    outcome.stopped = !report;
    if (report) outcome.report = *report;
}

void DiscoveryTask::requestStop() { work_.requestStop(); }

void DiscoveryTask::stopAndWait() { work_.stopAndWait(); }

}  // namespace sb
