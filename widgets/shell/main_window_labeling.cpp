// The main window's machine labeling: the Label with… menu, runs of the offline labeler or a VLM
// on a worker thread, the Labeling dock, and Accept / Reject of proposals on the undo stack.
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QUndoStack>
#include <algorithm>
#include <exception>
#include <map>

#include "core/render/skill_replay.h"
#include "widgets/shell/app_settings.h"
#include "widgets/skills/label_commands.h"
#include "widgets/labeling/labeling_panel.h"
#include "widgets/shell/main_window.h"
#include "widgets/labeling/proposal_table_model.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_panel.h"

namespace sb {
namespace {

QString vlmName(const VlmSettings& settings) {
    if (settings.provider == QLatin1String("offline")) return {};
    return settings.model.isEmpty() ? settings.provider : settings.provider + ':' + settings.model;
}

}  // namespace

void MainWindow::createLabelingDock(QDockWidget* tabWith) {
    labelingTask_ = new LabelingTask(this);
    labeling_ = new LabelingPanel(this);
    auto* dock = new QDockWidget(tr("Labeling"), this);
    dock->setObjectName(QStringLiteral("labelingDock"));
    dock->setWidget(labeling_);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    tabifyDockWidget(tabWith, dock);

    labeling_->setReplayProvider([this](int skillId) { return replayOfSkill(skillId); });
    connect(labeling_->model(), &ProposalTableModel::proposalsChanged, this,
            &MainWindow::onProposalsChanged);
    connect(labeling_, &LabelingPanel::acceptRequested, this, &MainWindow::acceptProposal);
    connect(labeling_, &LabelingPanel::rejectRequested, this, &MainWindow::rejectProposal);
    connect(labeling_, &LabelingPanel::acceptAllRequested, this, &MainWindow::acceptProposalsAbove);
    connect(labeling_, &LabelingPanel::cancelRequested, this, &MainWindow::cancelLabeling);
    // The skill of the proposal being judged is shown (and performed in 3D) beside it.
    connect(labeling_, &LabelingPanel::proposalSelected, this, [this](int skillId) {
        const int row = skills_->model()->rowOfSkill(skillId);
        if (row >= 0 && row != skills_->selectedSkill()) skills_->selectSkill(row);
    });
    connect(labelingTask_, &LabelingTask::progress, labeling_, &LabelingPanel::showProgress);
    connect(labelingTask_, &LabelingTask::proposed, this, &MainWindow::onProposed);
    connect(labelingTask_, &LabelingTask::finished, this, &MainWindow::finishLabeling);
    skills_->setLabelMenu(createLabelMenu());
    connect(skills_, &SkillsPanel::skillSelected, this, &MainWindow::updateLabelActions);
    applyLabelingSettings();
}

QMenu* MainWindow::createLabelMenu() {
    labelMenu_ = new QMenu(tr("&Label with"), this);
    labelMenu_->setObjectName(QStringLiteral("labelMenu"));
    const auto add = [this](const char* name, bool all, bool vlm) {
        QAction* action =
            labelMenu_->addAction(QString(), this, [this, all, vlm] { labelSkills(all, vlm); });
        action->setObjectName(QString::fromLatin1(name));
        return action;
    };
    labelSelectedOffline_ = add("labelSelectedOfflineAction", false, false);
    labelSelectedVlm_ = add("labelSelectedVlmAction", false, true);
    labelMenu_->addSeparator();
    labelAllOffline_ = add("labelAllOfflineAction", true, false);
    labelAllVlm_ = add("labelAllVlmAction", true, true);
    labelMenu_->addSeparator();
    cancelLabeling_ =
        labelMenu_->addAction(tr("&Cancel labeling"), this, &MainWindow::cancelLabeling);
    cancelLabeling_->setObjectName(QStringLiteral("cancelLabelingAction"));
    connect(labelMenu_, &QMenu::aboutToShow, this, &MainWindow::updateLabelActions);
    updateLabelActions();
    return labelMenu_;
}

void MainWindow::updateLabelActions() {
    if (!labelMenu_) return;
    const QString vlm = vlmName(vlmSettings());
    const bool running = isLabeling();
    const bool any = skills_->model()->rowCount() > 0 && !running;
    const bool selected = any && skills_->selectedSkill() >= 0;
    const int row = skills_->selectedSkill();
    const QString skill =
        row >= 0 ? tr("skill %1").arg(skills_->skills()[size_t(row)].id) : tr("the selected skill");
    labelSelectedOffline_->setText(tr("%1 with the &offline labeler").arg(skill));
    labelAllOffline_->setText(tr("&All skills with the offline labeler"));
    const QString model = vlm.isEmpty() ? tr("a VLM (none set in Tools › Settings)") : vlm;
    labelSelectedVlm_->setText(tr("%1 with %2").arg(skill, model));
    labelAllVlm_->setText(tr("All skills with %1").arg(model));
    labelSelectedOffline_->setEnabled(selected);
    labelAllOffline_->setEnabled(any);
    labelSelectedVlm_->setEnabled(selected && !vlm.isEmpty());
    labelAllVlm_->setEnabled(any && !vlm.isEmpty());
    cancelLabeling_->setEnabled(running);
}

std::shared_ptr<const KitchenReplay> MainWindow::replayOfSkill(int skillId) const {
    const int row = skills_->model()->rowOfSkill(skillId);
    if (row < 0 || !dataset_) return nullptr;
    const KitchenScene scene = scene_ ? *scene_ : loadDefaultScene();
    std::string why;
    return skillReplay(scene, *dataset_, skills_->skills()[size_t(row)], skills_->channels(), why,
                       robot_);
}

bool MainWindow::labelSkills(bool all, bool useVlm) {
    if (isLabeling()) {
        statusBar()->showMessage(tr("Labeling is running; cancel it or wait."), 8000);
        return false;
    }
    const std::vector<DiscoveredSkill>& skills = skills_->skills();
    std::vector<size_t> rows;
    if (all) {
        for (size_t row = 0; row < skills.size(); ++row) rows.push_back(row);
    } else if (skills_->selectedSkill() >= 0) {
        rows.push_back(static_cast<size_t>(skills_->selectedSkill()));
    }
    if (rows.empty() || !dataset_) {
        statusBar()->showMessage(
            all ? tr("No skills to label: run a discovery first.") : tr("Select a skill to label."),
            8000);
        return false;
    }
    LabelingOptions options;
    try {
        options = labelingOptions(vlmSettings(), vlmApiKey(), useVlm);
    } catch (const std::exception& e) {
        log(LogView::Level::Error, tr("The VLM settings are not usable: %1").arg(e.what()));
        return false;
    }
    options.robot = robot_;
    std::vector<LabelingJob> jobs;
    for (size_t row : rows) {
        LabelingJob job;
        job.skillId = skills[row].id;
        QString why;
        if (playedTrajectory(*dataset_, skills[row], skills_->channels(), job.played, why)) {
            jobs.push_back(std::move(job));
        } else {
            log(LogView::Level::Warning,
                tr("Skill %1 is not labeled: %2").arg(job.skillId).arg(why));
        }
    }
    if (jobs.empty()) {
        statusBar()->showMessage(tr("None of the skills can be labeled; see the Log."), 8000);
        return false;
    }
    const QString labeler = options.vlm ? vlmName(vlmSettings()) : tr("the offline labeler");
    const int total = static_cast<int>(jobs.size());
    const int first = jobs.front().skillId;
    log(LogView::Level::Info, tr("Labeling %n skill(s) with %1 …", nullptr, total).arg(labeler));
    labelingTask_->start(scene_ ? *scene_ : loadDefaultScene(), std::move(jobs),
                         std::move(options));
    labeling_->showProgress(0, total, first, -1);
    if (auto* dock = findChild<QDockWidget*>(QStringLiteral("labelingDock"))) dock->raise();
    updateLabelActions();
    return true;
}

void MainWindow::onProposed(const LabelProposal& proposal) {
    ProposalTableModel* model = labeling_->model();
    // A new run of the same labeler replaces its old proposal for the skill.
    const int row = model->rowOf(proposal.skillId, proposal.provider, proposal.model);
    if (row >= 0) {
        model->replaceProposal(row, proposal);
    } else {
        model->insertProposal(model->rowCount(), proposal);
    }
    if (labeling_->selectedProposal() < 0)
        labeling_->selectProposal(row >= 0 ? row : model->rowCount() - 1);
}

void MainWindow::finishLabeling(const LabelingOutcome& outcome) {
    QString text;
    if (!outcome.error.isEmpty()) {
        text = tr("Labeling failed after %n proposal(s): %1", nullptr, outcome.proposed)
                   .arg(outcome.error);
        log(LogView::Level::Error, text);
    } else if (outcome.stopped) {
        text = tr("Labeling cancelled: %1 of %2 skill(s) labeled.")
                   .arg(outcome.proposed)
                   .arg(outcome.requested);
        log(LogView::Level::Info, text);
    } else {
        text = tr("%n proposal(s) made: accept or reject them.", nullptr, outcome.proposed);
        log(LogView::Level::Info, text);
    }
    labeling_->showFinished(text);
    statusBar()->showMessage(text, 8000);
    updateLabelActions();
    emit labelingFinished(outcome);
}

void MainWindow::stopLabeling() {
    if (!labelingTask_ || !isLabeling()) return;
    labelingTask_->stopAndWait();
    labeling_->showFinished(tr("Labeling stopped: the skills changed."));
    updateLabelActions();
}

void MainWindow::onProposalsChanged() {
    skills_->model()->setProposals(labeling_->model()->proposals());
    if (restoringProposals_) return;
    project_.proposals = labeling_->model()->proposals();
    setModified(true);
}

void MainWindow::restoreProposals() {
    restoringProposals_ = true;
    labeling_->model()->setProposals(project_.proposals);
    labeling_->clearGrids();
    restoringProposals_ = false;
    updateLabelActions();
}

void MainWindow::applyLabelingSettings() {
    labeling_->setGridOptions(labelingOptions(vlmSettings(), {}, false).grid);
    updateLabelActions();
}

bool MainWindow::acceptProposal(int row) {
    ProposalTableModel* proposals = labeling_->model();
    if (row < 0 || row >= proposals->rowCount()) return false;
    const LabelProposal& p = proposals->proposals()[size_t(row)];
    if (!ProposalTableModel::isApplicable(p)) return false;
    SkillTableModel* skills = skills_->model();
    const int skillRow = skills->rowOfSkill(p.skillId);
    if (skillRow < 0) {
        statusBar()->showMessage(tr("Skill %1 is not among the discovered skills.").arg(p.skillId),
                                 8000);
        return false;
    }
    undoStack_->push(acceptProposalCommand(skills, skillRow, skills->labelFromProposal(skillRow, p),
                                           proposals, row));
    return true;
}

bool MainWindow::rejectProposal(int row) {
    ProposalTableModel* proposals = labeling_->model();
    if (row < 0 || row >= proposals->rowCount()) return false;
    undoStack_->push(new RemoveProposalCommand(proposals, row));
    return true;
}

int MainWindow::acceptProposalsAbove(double threshold) {
    ProposalTableModel* proposals = labeling_->model();
    SkillTableModel* skills = skills_->model();
    // Per skill, its most confident applicable proposal at or above the threshold.
    std::map<int, int> best;  // skill id -> proposal row
    for (int row = 0; row < proposals->rowCount(); ++row) {
        const LabelProposal& p = proposals->proposals()[size_t(row)];
        if (!ProposalTableModel::isApplicable(p) || p.confidence < threshold ||
            skills->rowOfSkill(p.skillId) < 0)
            continue;
        const auto it = best.find(p.skillId);
        if (it == best.end() ||
            proposals->proposals()[size_t(it->second)].confidence < p.confidence)
            best[p.skillId] = row;
    }
    std::vector<int> rows;
    for (const auto& [skill, row] : best) rows.push_back(row);
    if (rows.empty()) {
        statusBar()->showMessage(
            tr("No proposal has a confidence of %1 or more.").arg(threshold, 0, 'f', 2), 8000);
        return 0;
    }
    // From the last row up, so every removal leaves the rows still to come where they were.
    std::sort(rows.rbegin(), rows.rend());
    undoStack_->beginMacro(
        tr("accept %n proposal(s) at or above %1", nullptr, static_cast<int>(rows.size()))
            .arg(threshold, 0, 'f', 2));
    for (int row : rows) {
        const LabelProposal p = proposals->proposals()[size_t(row)];
        const int skillRow = skills->rowOfSkill(p.skillId);
        undoStack_->push(acceptProposalCommand(
            skills, skillRow, skills->labelFromProposal(skillRow, p), proposals, row));
    }
    undoStack_->endMacro();
    return static_cast<int>(rows.size());
}

}  // namespace sb
