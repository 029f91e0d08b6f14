// The Channels step (widgets/channels_dialog.h) wired to the import and the 3D view: after a lab's
// own logs are opened it shows the detected pose map; Apply imports again with the corrected map.
#include <QStatusBar>
#include <algorithm>
#include <stdexcept>

#include "core/render/kitchen_replay.h"
#include "core/sim/demonstrator.h"
#include "widgets/data/channels_dialog.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/qt_text.h"
#include "widgets/robot_view/robot_view_panel.h"

namespace sb {

namespace {

constexpr std::size_t kPreviewSamples = 200;  // IK runs for each on the GUI thread

// Every k-th sample, so at most kPreviewSamples remain (the last one kept).
EeTrajectory thinned(const EeTrajectory& path) {
    if (path.size() <= kPreviewSamples) return path;
    EeTrajectory out;
    out.hasGripper = path.hasGripper;
    const double step = double(path.size() - 1) / double(kPreviewSamples - 1);
    for (std::size_t i = 0; i < kPreviewSamples; ++i)
        out.samples.push_back(path.samples[std::size_t(std::lround(double(i) * step))]);
    return out;
}

}  // namespace

bool MainWindow::needsChannelsStep(const PoseMap& map) {
    // The kitchen demonstrator's own columns need no correcting; a lab's logs are shown.
    return sourceColumns(map) != convertedChannels(map) || map.positionUnit != LengthUnit::Metre ||
           !map.frameTranslation.isZero();
}

void MainWindow::showChannels() {
    if (!dataset_) return;
    if (!channels_) {
        channels_ = new ChannelsDialog(this);
        connect(channels_, &ChannelsDialog::applyRequested, this, [this](const PoseMapSpec& spec) {
            if (!dataset_) return;
            ImportOptions options = project_.importOptions;
            options.pose = spec;
            beginImport(dataset_->source, options, false);
        });
    }
    channels_->setMap(dataset_->poseMap);
    channels_->setPreview(previewFirstDemo());
    channels_->show();
    channels_->raise();
}

QString MainWindow::previewFirstDemo() {
    const Demonstration& demo = dataset_->demos.front();
    const QString id = toQString(demo.id);
    EeTrajectory path;
    try {
        path = thinned(trajectoryFromMatrix(demo.time * std::max(demo.duration, 1e-9), demo.values,
                                            dataset_->channels, &dataset_->poseMap));
    } catch (const Error&) {
        return tr("No position is mapped, so %1 cannot be shown on the robot.").arg(id);
    }
    showKitchenView();
    ReplayPaths paths;
    paths.demos.push_back(path);
    auto replay = std::make_shared<const KitchenReplay>(*scene_, replayStart(*scene_, path), path,
                                                        std::move(paths), robot_);
    const std::vector<int>& unreachable = replay->unreachableSamples();
    robotPanel_->setReplay(std::move(replay));
    // Outside the robot's workspace box is nonsense even where IK finds an arm pose for it.
    const RobotSpec& robot = scene_->robot;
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
    if (!unreachable.empty())
        return tr("Preview: the robot cannot reach %1 of %2 samples of %3 (the first at %4 s). "
                  "Check the position unit and the frame.")
            .arg(unreachable.size())
            .arg(samples)
            .arg(id, firstTime(unreachable));
    return tr("Preview: %1 on the robot in the 3D view; it reaches all %2 samples.")
        .arg(id)
        .arg(samples);
}

}  // namespace sb
