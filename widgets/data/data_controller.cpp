// The Demonstrations dock's controller: import on a worker thread, its problems, and the
// Channels step (after a lab's own logs are opened it shows the detected pose map; Apply imports
// again with the corrected map).
#include "widgets/data/data_controller.h"

#include <QFileDialog>
#include <algorithm>

#include "core/render/skill_replay.h"
#include "core/sim/demonstrator.h"
#include "core/util/diagnostic.h"
#include "widgets/data/channels_dialog.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/data/problem_table_model.h"
#include "widgets/data/problems_dialog.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/shell/named_action.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"

namespace sb {

namespace {

constexpr std::size_t kPreviewSamples = 200;  // IK runs for each on the GUI thread

bool needsChannelsStep(const PoseMap& map) {
    // The kitchen demonstrator's own columns need no correcting; a lab's logs are shown.
    return sourceColumns(map) != convertedChannels(map) || map.positionUnit != LengthUnit::Metre ||
           !map.frameTranslation.isZero();
}

}  // namespace

DataController::DataController(ProjectHost& host, RobotViewController& view,
                               std::function<bool()> discoveryRunning, QWidget* parent)
    : QObject(parent),
      host_(host),
      view_(view),
      discoveryRunning_(std::move(discoveryRunning)),
      panel_(new DemonstrationsPanel(parent)),
      problems_(new ProblemsDialog(parent)) {}

void DataController::setDataset(std::shared_ptr<const Dataset> dataset) {
    dataset_ = std::move(dataset);
    panel_->setDataset(dataset_);
}

void DataController::beginImport(const std::filesystem::path& source, const ImportOptions& options,
                                 bool forProject, ImportJob job) {
    if (isImporting()) {
        host_.showStatus(tr("An import is already running; wait for it to finish."));
        return;
    }
    // The discovery would finish for data the window no longer shows.
    if (discoveryRunning_()) {
        host_.showStatus(tr("A discovery is running; cancel it before loading other data."));
        return;
    }
    pendingOptions_ = options;
    pendingForProject_ = forProject;
    const QString name = toQString(source.filename());
    host_.log(LogView::Level::Info, tr("Importing %1 …").arg(toQString(source)));
    emit importRunning(true, tr("Importing %1 …").arg(name));
    if (!job)
        job = [source, options](const ImportProgressFn& progress, std::stop_token stop) {
            return runImport(source, options, progress, stop);
        };
    work_.start(
        [this, job = std::move(job)](std::stop_token stop, const BackgroundWork::Post& post) {
            const auto progress = [&post, this](std::size_t read, std::size_t files) {
                post([this, read, files] { emit importProgress(int(read), int(files)); });
            };
            ImportOutcome outcome = job(progress, stop);
            post.last([this, outcome = std::move(outcome)] { finishImport(outcome); });
        });
}

void DataController::finishImport(const ImportOutcome& outcome) {
    emit importRunning(false, {});
    if (outcome.cancelled) {
        host_.log(LogView::Level::Info,
                  tr("The import of %1 was cancelled; the data shown did not change.")
                      .arg(toQString(outcome.source)));
        host_.showStatus(tr("Import cancelled."));
        emit importFinished(false);
        return;
    }
    const int loaded = outcome.ok() ? static_cast<int>(outcome.dataset->demos.size()) : 0;
    reportProblems(outcome, loaded);
    if (!outcome.ok()) {
        host_.log(LogView::Level::Error,
                  tr("Nothing was imported from %1.").arg(toQString(outcome.source)));
        host_.showStatus(tr("Import failed: see the problem list."));
        emit importFinished(false);
        return;
    }
    emit datasetImported(outcome.dataset);
    const int channels = outcome.dataset->channelCount();
    const QString done = tr("Imported %n demonstration(s)", nullptr, loaded) +
                         QStringLiteral(", ") + tr("%n channel(s)", nullptr, channels);
    host_.log(LogView::Level::Info, tr("%1 from %2 in %3 s.")
                                        .arg(done, toQString(outcome.source))
                                        .arg(outcome.seconds, 0, 'f', 2));
    host_.showStatus(done);
    host_.log(LogView::Level::Info, toQString(describePoseMap(outcome.dataset->poseMap)));
    if (!outcome.problems.empty() && !problems_->isVisible()) {
        host_.log(LogView::Level::Info, tr("See View › Import problems for the full list."));
    }
    if (!pendingForProject_) {
        host_.changeProject([&](Project& p) {
            p.datasetSource = outcome.source;
            p.importOptions = pendingOptions_;
            // The map as decided, so reopening the project reads the columns alike.
            p.importOptions.pose = poseMapSpecOf(outcome.dataset->poseMap);
            p.groundTruth = outcome.groundTruth;
            // Skills found in other data do not describe these demonstrations, nor do the
            // models, labels, proposals and plans made from them.
            p.discoveryDir.clear();
            p.models = p.skills = p.labels = p.plans = nlohmann::json::array();
            p.proposals.clear();
        });
    }
    emit imported(outcome.source, pendingForProject_);
    if ((channels_ && channels_->isVisible()) ||
        (!pendingForProject_ && needsChannelsStep(dataset_->poseMap)))
        showChannels();
    emit importFinished(true);
}

void DataController::reportProblems(const ImportOutcome& outcome, int loaded) {
    int errors = 0;
    for (const Diagnostic& problem : outcome.problems) {
        const bool error = problem.severity == Severity::Error;
        errors += error ? 1 : 0;
        // The level prefix says error/warning; Diagnostic::text() would say it twice.
        host_.log(error ? LogView::Level::Error : LogView::Level::Warning,
                  ProblemTableModel::lineText(problem));
    }
    problems_->setProblems(outcome.source, loaded, outcome.problems);
    // Skipped files interrupt: the user must know data is missing. Warnings alone only inform,
    // and stay one click away (View > Import problems).
    if (errors > 0) {
        problems_->show();
        problems_->raise();
    }
}

void DataController::clearProblems() { problems_->setProblems({}, 0, {}); }

void DataController::importPath(const QString& path) {
    // While busy, beginImport says why it cannot start; no question first.
    const bool busy = isImporting() || discoveryRunning_();
    if (!busy && host_.prepareForData(path) == ProjectHost::DataTarget::Cancel) return;
    beginImport(std::filesystem::absolute(toPath(path)), {}, false);
}

void DataController::openFolderWithDialog() {
    const QString folder =
        QFileDialog::getExistingDirectory(panel_->window(), tr("Open data folder"));
    if (!folder.isEmpty()) importPath(folder);
}

void DataController::openFileWithDialog() {
    const QString file = QFileDialog::getOpenFileName(
        panel_->window(), tr("Open data file"), {},
        tr("Demonstrations (*.csv *.tsv *.txt *.json *.npy);;All files (*)"));
    if (!file.isEmpty()) importPath(file);
}

QList<QAction*> DataController::createFileActions() {
    return {namedAction(
                this, tr("Open data &folder…"), "openDataFolderAction",
                [this] { openFolderWithDialog(); }, Qt::CTRL | Qt::SHIFT | Qt::Key_O),
            namedAction(
                this, tr("Open data f&ile…"), "openDataFileAction",
                [this] { openFileWithDialog(); }, Qt::CTRL | Qt::SHIFT | Qt::Key_I),
            namedAction(this, tr("&Channels (pose map)…"), "channelsAction",
                        [this] { showChannels(); })};
}

void DataController::showChannels() {
    if (!dataset_) return;
    if (!channels_) {
        channels_ = new ChannelsDialog(problems_->parentWidget());
        connect(channels_, &ChannelsDialog::applyRequested, this, [this](const PoseMapSpec& spec) {
            if (!dataset_) return;
            ImportOptions options = host_.project().importOptions;
            options.pose = spec;
            beginImport(dataset_->source, options, false);
        });
    }
    channels_->setMap(dataset_->poseMap);
    channels_->setPreview(previewFirstDemo());
    channels_->show();
    channels_->raise();
}

QString DataController::previewFirstDemo() {
    const QString id = toQString(dataset_->demos.front().id);
    const KitchenScene& scene = view_.scene();
    std::shared_ptr<const KitchenReplay> replay;
    try {
        replay = demoReplay(scene, *dataset_, {0}, kPreviewSamples, view_.robot());
    } catch (const Error&) {
        return tr("No position is mapped, so %1 cannot be shown on the robot.").arg(id);
    }
    const EeTrajectory& path = replay->played();
    const std::vector<int> unreachable = replay->unreachableSamples();
    view_.show()->setReplay(replay);
    // Outside the robot's workspace box is nonsense even where IK finds an arm pose for it.
    const RobotSpec& robot = scene.robot;
    std::vector<int> outside;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const Eigen::Vector3d& p = path.samples[i].position;
        if ((p.array() < robot.workspaceMin.array()).any() ||
            (p.array() > robot.workspaceMax.array()).any())
            outside.push_back(int(i));
    }
    const int samples = static_cast<int>(path.size());
    auto firstTime = [&](const std::vector<int>& at) {
        return QString::number(path.samples[std::size_t(at.front())].t, 'f', 2);
    };
    if (!outside.empty())
        return tr("Preview: %1 of %2 samples of %3 lie outside the robot's workspace (the first "
                  "at %4 s). Check the position unit and the frame.")
            .arg(outside.size())
            .arg(samples)
            .arg(id, firstTime(outside));
    if (unreachable.empty())
        return tr("Preview: %1 on the robot in the 3D view; it reaches all %2 samples.")
            .arg(id)
            .arg(samples);
    const QString why = toQString(replay->unreachableReason(std::size_t(unreachable.front())));
    // Reached, but only through the furniture: the map is right, the motion too close.
    if (replay->collisionSamples() == int(unreachable.size()))
        return tr("Preview: %1 on the robot in the 3D view. At %2 of %3 samples (the first at "
                  "%4 s) the arm would have to go through the furniture (%5); they are drawn "
                  "in red.")
            .arg(id)
            .arg(unreachable.size())
            .arg(samples)
            .arg(firstTime(unreachable), why);
    return tr("Preview: the robot cannot follow %1 of %2 samples of %3 (the first at %4 s: "
              "%5). Check the position unit and the frame.")
        .arg(unreachable.size())
        .arg(samples)
        .arg(id, firstTime(unreachable), why);
}

}  // namespace sb
