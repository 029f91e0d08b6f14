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

void DiscoveryTask::requestStop() { work_.requestStop(); }

void DiscoveryTask::stopAndWait() { work_.stopAndWait(); }

}  // namespace sb
