// The Training dock's controller: the discovery folder, stopping a discovery, its skills.
#include "widgets/training/training_controller.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>
#include <exception>

#include "core/project/labels.h"
#include "widgets/labeling/labeling_controller.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/discovery_task.h"
#include "widgets/training/training_panel.h"

namespace sb {

TrainingController::TrainingController(ProjectHost& host, SkillsController& skills,
                                       LabelingController& labeling, QWidget* parent)
    : QObject(parent),
      host_(host),
      skills_(skills),
      labeling_(labeling),
      panel_(new TrainingPanel(parent)) {
    panel_->setFolderProvider([this] { return discoveryBase(); });
    connect(panel_, &TrainingPanel::logMessage, this,
            [this](LogView::Level level, const QString& text) { host_.log(level, text); });
    connect(panel_, &TrainingPanel::discoveryFinished, this, &TrainingController::finishDiscovery);
    connect(panel_, &TrainingPanel::clusterSubmitted, this, [this](const std::filesystem::path& dir) {
        host_.changeProject([&](Project& p) { p.clusterDiscoveryDir = dir; });
    });
}

void TrainingController::setDataset(std::shared_ptr<const Dataset> dataset) {
    panel_->setDataset(std::move(dataset));
}

bool TrainingController::isRunning() const { return panel_->isRunning(); }

void TrainingController::dataImported(bool forProject) {
    // Skills found in other data do not describe these demonstrations.
    if (!forProject) panel_->forgetFolder();
    panel_->setGroundTruth(host_.project().groundTruth);
    if (forProject) loadDiscovery();
}

std::filesystem::path TrainingController::discoveryBase() const {
    if (!host_.project().discoveryDir.empty()) return host_.project().discoveryDir;
    const QString projectFile = host_.projectFile();
    if (!projectFile.isEmpty()) {
        const QFileInfo file(projectFile);
        return toPath(file.absolutePath()) / toPath(file.completeBaseName() + ".discovery");
    }
    // Not saved yet: a folder of its own, so two unsaved sessions never share one.
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return toPath(data) / "discovery" /
           toPath(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-hhmmss")));
}

bool TrainingController::confirmStop() {
    if (!panel_->isRunning()) return true;
    const bool stop =
        stopPrompt_ ? stopPrompt_()
                    : QMessageBox::question(panel_->window(), tr("Discovery is running"),
                                            tr("Discovery is running — stop it?\nFinished runs "
                                               "are kept; Start continues from them."),
                                            QMessageBox::Yes | QMessageBox::No,
                                            QMessageBox::No) == QMessageBox::Yes;
    if (!stop) return false;
    QElapsedTimer clock;
    clock.start();
    panel_->stopAndWait();
    host_.log(LogView::Level::Info,
              tr("Discovery stopped after %1 ms; %2 finished runs are kept in %3.")
                  .arg(clock.elapsed())
                  .arg(panel_->finishedRuns())
                  .arg(toQString(panel_->folder())));
    return true;
}

void TrainingController::stopForNewProject() {
    panel_->stopAndWait();
    panel_->forgetFolder();
}

void TrainingController::finishDiscovery(const DiscoveryOutcome& outcome) {
    // A cluster fold that failed is forgotten (Start tries its failed tasks again); one only
    // stopped being watched is still the project's.
    if (!outcome.error.isEmpty() && outcome.dir == host_.project().clusterDiscoveryDir)
        host_.changeProject([](Project& p) { p.clusterDiscoveryDir.clear(); });
    if (!outcome.error.isEmpty() || outcome.stopped) return;
    labeling_.stop();
    const int dropped = static_cast<int>(host_.project().proposals.size());
    host_.changeProject([&](Project& p) {
        p.discoveryDir = outcome.dir;
        if (p.clusterDiscoveryDir == outcome.dir) p.clusterDiscoveryDir.clear();
        // Proposals name skill ids only, which the new skills reuse for other things.
        p.proposals.clear();
    });
    skills_.setReport(outcome.report);
    if (dropped > 0) {
        host_.log(LogView::Level::Info,
                  tr("Dropped %n label proposal(s) of the previous skills.", nullptr, dropped));
    }
    labeling_.restoreProposals();
    skills_.restoreLabels();  // labels of skills the new discovery found again are kept
    host_.changeProject(
        [this](Project& p) { p.labels = labelsToJson(skills_.panel()->model()->labels()); });
    if (!outcome.report.metrics.empty()) {
        host_.log(LogView::Level::Info,
                  tr("Clustering against %1:\n%2")
                      .arg(toQString(outcome.report.truth),
                           toQString(formatMetricsTable(outcome.report.metrics)).trimmed()));
    }
    host_.showStatus(skills_.panel()->summary());
}

void TrainingController::loadDiscovery() {
    loadFinishedDiscovery();
    const std::filesystem::path& cluster = host_.project().clusterDiscoveryDir;
    if (!cluster.empty() && host_.dataset() && panel_->watchCluster(cluster))
        host_.log(LogView::Level::Info,
                  tr("Watching the discovery submitted to the cluster in %1 again.")
                      .arg(toQString(cluster)));
}

void TrainingController::loadFinishedDiscovery() {
    const std::filesystem::path& dir = host_.project().discoveryDir;
    if (dir.empty() || !host_.dataset()) return;
    try {
        const DiscoveryReport report = loadDiscoveryFolder(dir, *host_.dataset());
        skills_.setReport(report);
        panel_->showReport(report, dir);
        host_.log(LogView::Level::Info, tr("Loaded %n discovered skill(s) from %1.", nullptr,
                                           static_cast<int>(report.skills.size()))
                                            .arg(toQString(dir)));
        skills_.restoreLabels();
        labeling_.restoreProposals();
    } catch (const std::exception& e) {
        // The project is still usable: its demos are there, only the skills are missing.
        host_.log(
            LogView::Level::Warning,
            tr("The discovered skills were not loaded: %1").arg(toQString(std::string(e.what()))));
    }
}

}  // namespace sb
