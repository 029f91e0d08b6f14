// AuthoringController, the authored demo put to use: Preview in the kitchen simulator, Save as
// demonstration into the data folder, and variations on a worker thread (the editing is in
// authoring_controller.cpp).
#include "widgets/authoring/authoring_controller.h"

#include <QFileDialog>
#include <QStringList>
#include <algorithm>

#include "core/render/kitchen_replay.h"
#include "core/sim/demonstrator.h"
#include "widgets/authoring/author_panel.h"
#include "widgets/data/data_controller.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"

namespace sb {

std::optional<AuthoredRun> AuthoringController::run(const QString& what) {
    ensureStarted();
    if (state_.keys.size() < 2) {
        panel_->showResult(tr("%1 needs two keys or more.").arg(what), false);
        return std::nullopt;
    }
    AuthoredDemo demo{state_.keys, state_.label, 20.0};
    CollisionWorld world(state_.scene);
    return runAuthored(state_.scene, world, demo);
}

void AuthoringController::preview() {
    const std::optional<AuthoredRun> r = run(tr("Preview"));
    if (!r) return;
    auto replay =
        std::make_shared<KitchenReplay>(state_.scene, initialState(state_.scene), r->trajectory,
                                        ReplayPaths{{r->trajectory}, {}, {}}, robot_);
    RobotViewPanel* panel = view_.show();
    panel->setReplay(replay);
    // The keys (numbered as in the list) and the run's events, in time order.
    const double duration = std::max(replay->duration(), 1e-9);
    std::vector<std::pair<double, QString>> marks;
    for (std::size_t i = 0; i < state_.keys.size(); ++i)
        marks.emplace_back(state_.keys[i].time / duration, QString::number(i + 1));
    QStringList events;
    for (const ExecutionEvent& e : r->trace.events) {
        marks.emplace_back(e.time / duration, QString::fromLatin1(eventKindName(e.kind)));
        events << tr("%1 at %2 s").arg(toQString(e.text)).arg(e.time, 0, 'f', 2);
    }
    std::stable_sort(marks.begin(), marks.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<double> times;
    QStringList labels;
    for (const auto& [t, label] : marks) {
        times.push_back(t);
        labels << label;
    }
    panel->timeline()->setMarks(std::move(times), labels);
    panel->timeline()->play();
    const QString list = events.isEmpty() ? tr("no events") : events.join(QStringLiteral("; "));
    if (r->trace.success) {
        panel_->showResult(tr("Preview: it works (%1).").arg(list), true);
    } else {
        panel_->showResult(
            tr("Preview: it fails at %1 (%2).").arg(toQString(r->trace.failure), list), false);
    }
}

std::filesystem::path AuthoringController::folder() {
    if (!folder_.empty()) return folder_;
    const std::filesystem::path data = host_.project().datasetSource;
    std::error_code ec;
    if (!data.empty() && std::filesystem::is_directory(data, ec)) return data;
    const QString dir =
        QFileDialog::getExistingDirectory(panel_, tr("Save demonstrations in"),
                                          data.empty() ? QString() : toQString(data.parent_path()));
    return dir.isEmpty() ? std::filesystem::path() : std::filesystem::path(dir.toStdString());
}

void AuthoringController::addToData(const std::vector<SceneDemo>& demos, const QString& what) {
    const std::filesystem::path dir = folder();
    if (dir.empty()) return;
    std::vector<std::string> names;
    try {
        names = addDemosToDataset(dir, demos, state_.label);
    } catch (const std::exception& e) {
        panel_->showResult(tr("%1 not saved: %2").arg(what, QString::fromUtf8(e.what())), false);
        return;
    }
    QStringList list;
    for (const std::string& n : names) list << toQString(n);
    host_.log(LogView::Level::Info,
              tr("%1: %2 added to %3").arg(what, list.join(QStringLiteral(", ")), toQString(dir)));
    // The data shown follows at once; the project keeps its discovery.
    if (host_.project().datasetSource == dir) {
        data_.beginImport(dir, host_.project().importOptions, true);
    } else {
        data_.importPath(toQString(dir));
    }
    emit saved(toQString(dir), list);
}

void AuthoringController::save() {
    const std::optional<AuthoredRun> r = run(tr("Saving"));
    if (!r) return;
    if (!r->trace.success) {
        panel_->showResult(
            tr("Not saved: the demonstration fails at %1.").arg(toQString(r->trace.failure)),
            false);
        return;
    }
    addToData({{state_.scene, r->trajectory}}, tr("Demonstration"));
    savedKeys_ = state_.keys;
    panel_->showResult(tr("Saved as a demonstration."), true);
}

void AuthoringController::makeVariations(int count) {
    const std::optional<AuthoredRun> r = run(tr("Variations"));
    if (!r) return;
    AuthoredDemo demo{state_.keys, state_.label, 20.0};
    VariationOptions options;
    options.count = count;
    options.seed = ++variationRuns_;  // each run tries new spots
    const KitchenScene scene = state_.scene;
    panel_->setRunning(true, tr("Making %n variation(s) …", nullptr, count));
    work_.start([this, scene = state_.scene, demo, trace = r->trace, options](
                    std::stop_token stop, BackgroundWork::Post post) {
        VariationReport report;
        std::string error;
        try {
            report = sb::makeVariations(
                scene, demo, trace, options,
                [this, &post, count = options.count](int tries, int kept) {
                    post([this, tries, kept, count] {
                        panel_->setRunning(true, tr("Variations: %1 of %2 kept after %3 tries …")
                                                     .arg(kept)
                                                     .arg(count)
                                                     .arg(tries));
                    });
                },
                stop);
        } catch (const std::exception& e) {
            error = e.what();
        }
        post.last([this, report = std::move(report), error] { finishVariations(report, error); });
    });
}

void AuthoringController::finishVariations(const VariationReport& report,
                                           const std::string& error) {
    panel_->setRunning(false);
    if (!error.empty()) {
        panel_->showResult(tr("No variations: %1").arg(toQString(error)), false);
        return;
    }
    const QString summary = toQString(report.summary());
    if (!report.kept.empty()) addToData(report.kept, tr("Variations"));
    panel_->showResult(report.kept.empty() ? tr("No variation kept: %1.").arg(summary)
                                           : tr("Variations: %1.").arg(summary),
                       !report.kept.empty());
    emit variationsFinished(summary);
}

}  // namespace sb
