// The Skills dock's controller: labels in the project, the selected skill shown, label export.
#include "widgets/skills/skills_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <exception>

#include "core/project/labels.h"
#include "core/render/skill_replay.h"
#include "core/util/atomic_file.h"
#include "core/util/diagnostic.h"
#include "widgets/data/channel_plot.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"
#include "widgets/shell/named_action.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_panel.h"

namespace sb {
namespace {

// Samples of a demonstration played in the 3D view (IK runs for each, on a worker thread).
constexpr std::size_t kDemoReplaySamples = 300;

}  // namespace

SkillsController::SkillsController(ProjectHost& host, DemonstrationsPanel* demos,
                                   RobotViewController& view, QUndoStack* undo, QWidget* parent)
    : QObject(parent), host_(host), demos_(demos), view_(view), panel_(new SkillsPanel(parent)) {
    panel_->setUndoStack(undo);
    connect(panel_->model(), &SkillTableModel::labelsChanged, this,
            &SkillsController::onLabelsChanged);
    connect(panel_, &SkillsPanel::skillSelected, this, &SkillsController::showSkill);
    connect(demos_, &DemonstrationsPanel::selectionChanged, this,
            &SkillsController::onDemoSelectionChanged);
}

void SkillsController::setReport(const DiscoveryReport& report) {
    demos_->plot()->setBand(std::nullopt);  // it shows a skill of the old table
    panel_->setReport(report);
}

void SkillsController::clear() { panel_->clear(); }

std::string SkillsController::discoveryName() const {
    std::filesystem::path dir = host_.project().discoveryDir.lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();  // "a/b/" names b
    return dir.filename().string();
}

void SkillsController::restoreLabels() {
    SkillTableModel* model = panel_->model();
    model->setDiscoveryName(discoveryName());
    std::vector<SkillLabel> stored;
    try {
        stored = labelsFromJson(host_.project().labels, toPath(host_.projectFile()));
    } catch (const InputError& e) {
        host_.log(LogView::Level::Warning,
                  tr("The labels were not loaded: %1").arg(toQString(e.diagnostic().text())));
        return;
    }
    int restored = 0;
    restoring_ = true;
    for (const SkillLabel& label : stored) {
        if (!label.discovery.empty() && label.discovery != discoveryName()) continue;
        const std::vector<DiscoveredSkill>& skills = model->skills();
        for (size_t row = 0; row < skills.size(); ++row) {
            if (skills[row].id != label.skillId) continue;
            if (!label.members.empty() && label.members != skills[row].members) break;
            model->setLabel(static_cast<int>(row), label);
            ++restored;
            break;
        }
    }
    restoring_ = false;
    const int dropped = static_cast<int>(stored.size()) - restored;
    if (dropped > 0) {
        host_.log(
            LogView::Level::Warning,
            tr("Dropped %n label(s) that no longer match a discovered skill.", nullptr, dropped));
    }
    emit skillsChanged();
}

void SkillsController::onLabelsChanged() {
    if (restoring_) return;
    host_.changeProject([this](Project& p) { p.labels = labelsToJson(panel_->model()->labels()); });
    emit labelsEdited();
}

bool SkillsController::exportLabelsTo(const QString& file) {
    const std::vector<SkillLabel> labels = panel_->model()->labels();
    AtomicWriteOptions options;
    options.keepBackup = false;  // an export is made again at will; no .bak beside it
    try {
        // Machine proposals not yet accepted go with it, apart from the labels.
        writeFileAtomically(toPath(file),
                            labelsExportJson(labels, host_.project().proposals).dump(4) + "\n",
                            options);
    } catch (const std::exception& e) {
        host_.log(LogView::Level::Error, toQString(std::string(e.what())));
        QMessageBox::warning(panel_->window(), tr("Export labels"),
                             tr("The labels could not be exported:\n%1").arg(e.what()));
        return false;
    }
    const QString done = tr("Exported %n label(s) to %1.", nullptr, static_cast<int>(labels.size()))
                             .arg(QFileInfo(file).absoluteFilePath());
    host_.log(LogView::Level::Info, done);
    host_.showStatus(done);
    return true;
}

void SkillsController::exportLabelsWithDialog() {
    const QString projectFile = host_.projectFile();
    const QFileInfo project(projectFile);
    const QString base = projectFile.isEmpty() ? QStringLiteral("labels.json")
                                               : project.absolutePath() + '/' +
                                                     project.completeBaseName() + ".labels.json";
    QString file = QFileDialog::getSaveFileName(panel_->window(), tr("Export labels"), base,
                                                tr("JSON files (*.json);;All files (*)"));
    if (file.isEmpty()) return;
    if (QFileInfo(file).suffix().isEmpty()) file += QStringLiteral(".json");
    exportLabelsTo(file);
}

QAction* SkillsController::createExportAction() {
    return namedAction(this, tr("&Export labels…"), "exportLabelsAction",
                       [this] { exportLabelsWithDialog(); });
}

void SkillsController::showSkill(int row) {
    ChannelPlot* plot = demos_->plot();
    const std::vector<DiscoveredSkill>& skills = panel_->skills();
    const Dataset* dataset = host_.dataset();
    // Cleared first, so selecting the members below is not taken for the user leaving the skill.
    plot->setBand(std::nullopt);
    if (row < 0 || row >= static_cast<int>(skills.size()) || !dataset) return;
    const DiscoveredSkill& skill = skills[static_cast<size_t>(row)];
    std::vector<int> members;
    for (const std::string& id : skill.members) {
        if (const Demonstration* demo = dataset->find(id))
            members.push_back(static_cast<int>(demo - dataset->demos.data()));
    }
    selectingMembers_ = true;  // shown with the skill below, not as demos
    demos_->selectDemos(members);
    selectingMembers_ = false;
    skillDemos_ = demos_->selectedDemos();
    plot->setBand(PlotBand{tr("Skill %1").arg(skill.id), panel_->channels(), skill.decoded});
    try {
        auto replay =
            skillReplay(view_.scene(), *dataset, skill, panel_->channels(), view_.robot());
        if (!replay->hasRobot())
            host_.showStatus(tr("Skill %1 is shown by the gripper marker: %2")
                                 .arg(skill.id)
                                 .arg(toQString(replay->armProblem())));
        play(std::move(replay));
    } catch (const Error& e) {
        host_.showStatus(tr("Skill %1 cannot be replayed: %2")
                             .arg(skill.id)
                             .arg(toQString(std::string(e.what()))));
    }
}

void SkillsController::play(std::shared_ptr<const KitchenReplay> replay) {
    ++replayRequests_;  // a demo replay computed meanwhile no longer shows what was asked for
    RobotViewPanel* view = view_.show();
    connect(view->timeline(), &Timeline::timeChanged, this, &SkillsController::followTimeline,
            Qt::UniqueConnection);
    played_ = replay;
    view->setReplay(std::move(replay));
    followTimeline(view->timeline()->time());
}

void SkillsController::followTimeline(double t) {
    const RobotViewPanel* view = view_.panel();
    const auto played = played_.lock();
    if (view && played && view->replay() == played.get()) {
        demos_->plot()->setCursor(t);
    } else {
        demos_->plot()->clearCursor();  // a plan's replay, or the kitchen at rest
    }
}

void SkillsController::onDemoSelectionChanged(const std::vector<int>& demos) {
    if (selectingMembers_) return;
    if (demos_->plot()->band()) {
        if (demos == skillDemos_) return;
        // The user picked other demos: the band no longer belongs to what is shown.
        demos_->plot()->setBand(std::nullopt);
        panel_->selectSkill(-1);
    }
    showDemos(demos);
}

void SkillsController::showSelectedDemos() { showDemos(demos_->selectedDemos()); }

void SkillsController::showDemos(const std::vector<int>& demos) {
    const Dataset* dataset = host_.dataset();
    if (!dataset || demos.empty()) return;
    try {
        pendingDemos_ = demoPaths(*dataset, demos, kDemoReplaySamples);
    } catch (const Error&) {
        return;  // No position is mapped: the plot shows the channels, the 3D view stays as it was.
    }
    ++replayRequests_;
    if (!replayWork_.isRunning()) startDemoReplay();
}

void SkillsController::startDemoReplay() {
    if (!pendingDemos_) return;
    const int request = replayRequests_;
    replayWork_.start([this, request, scene = view_.scene(), robot = view_.robot(),
                       paths = std::move(*pendingDemos_)](
                          std::stop_token, const BackgroundWork::Post& post) mutable {
        std::shared_ptr<const KitchenReplay> replay;
        try {
            replay = demoReplay(scene, std::move(paths), std::move(robot));
        } catch (const Error&) {
            // Leaves the 3D view as it was, like a demo without a mapped position.
        }
        post.last([this, request, replay = std::move(replay)]() mutable {
            if (replay && request == replayRequests_) play(std::move(replay));
            startDemoReplay();
        });
    });
    pendingDemos_.reset();
}

}  // namespace sb
