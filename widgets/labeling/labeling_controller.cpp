// The Labeling dock's controller: runs of a labeler on a worker thread, the Label with… menu,
// Accept / Reject of proposals on the undo stack.
#include "widgets/labeling/labeling_controller.h"

#include <QDockWidget>
#include <QMenu>
#include <QUndoStack>
#include <algorithm>
#include <exception>
#include <map>

#include "core/render/skill_replay.h"
#include "core/util/diagnostic.h"
#include "widgets/labeling/labeling_panel.h"
#include "widgets/labeling/proposal_table_model.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/label_commands.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"

namespace sb {
namespace {

QString vlmName(const VlmSettings& settings) {
    if (settings.provider == QLatin1String("offline")) return {};
    return settings.model.isEmpty() ? settings.provider : settings.provider + ':' + settings.model;
}

}  // namespace

LabelingController::LabelingController(ProjectHost& host, SkillsController& skills,
                                       RobotViewController& view, QUndoStack* undo, QWidget* parent)
    : QObject(parent),
      host_(host),
      skills_(skills),
      view_(view),
      undo_(undo),
      task_(new LabelingTask(this)),
      panel_(new LabelingPanel(parent)) {
    panel_->setReplayProvider([this](int skillId) { return replayOfSkill(skillId); });
    connect(panel_->model(), &ProposalTableModel::proposalsChanged, this,
            &LabelingController::onProposalsChanged);
    connect(panel_, &LabelingPanel::acceptRequested, this, &LabelingController::acceptProposal);
    connect(panel_, &LabelingPanel::rejectRequested, this, &LabelingController::rejectProposal);
    connect(panel_, &LabelingPanel::acceptAllRequested, this,
            &LabelingController::acceptProposalsAbove);
    connect(panel_, &LabelingPanel::cancelRequested, this, &LabelingController::cancel);
    SkillsPanel* skillsPanel = skills_.panel();
    // The skill of the proposal being judged is shown (and performed in 3D) beside it.
    connect(panel_, &LabelingPanel::proposalSelected, this, [skillsPanel](int skillId) {
        const int row = skillsPanel->model()->rowOfSkill(skillId);
        if (row >= 0 && row != skillsPanel->selectedSkill()) skillsPanel->selectSkill(row);
    });
    connect(task_, &LabelingTask::progress, panel_, &LabelingPanel::showProgress);
    connect(task_, &LabelingTask::proposed, this, &LabelingController::onProposed);
    connect(task_, &LabelingTask::finished, this, &LabelingController::finish);
    createMenu();
    skillsPanel->setLabelMenu(menu_);
    connect(skillsPanel, &SkillsPanel::skillSelected, this, &LabelingController::updateActions);
    applySettings();
}

void LabelingController::createMenu() {
    menu_ = new QMenu(tr("&Label with"), panel_);
    menu_->setObjectName(QStringLiteral("labelMenu"));
    const auto add = [this](const char* name, bool all, bool vlm) {
        QAction* action =
            menu_->addAction(QString(), this, [this, all, vlm] { labelSkills(all, vlm); });
        action->setObjectName(QString::fromLatin1(name));
        return action;
    };
    selectedOffline_ = add("labelSelectedOfflineAction", false, false);
    selectedVlm_ = add("labelSelectedVlmAction", false, true);
    menu_->addSeparator();
    allOffline_ = add("labelAllOfflineAction", true, false);
    allVlm_ = add("labelAllVlmAction", true, true);
    menu_->addSeparator();
    cancel_ = menu_->addAction(tr("&Cancel labeling"), this, &LabelingController::cancel);
    cancel_->setObjectName(QStringLiteral("cancelAction"));
    connect(menu_, &QMenu::aboutToShow, this, &LabelingController::updateActions);
    updateActions();
}

void LabelingController::updateActions() {
    if (!menu_) return;
    const QString vlm = vlmName(vlmSettings());
    const bool running = isLabeling();
    const bool any = skills_.panel()->model()->rowCount() > 0 && !running;
    const bool selected = any && skills_.panel()->selectedSkill() >= 0;
    const int row = skills_.panel()->selectedSkill();
    const QString skill = row >= 0 ? tr("skill %1").arg(skills_.panel()->skills()[size_t(row)].id)
                                   : tr("the selected skill");
    selectedOffline_->setText(tr("%1 with the &offline labeler").arg(skill));
    allOffline_->setText(tr("&All skills with the offline labeler"));
    const QString model = vlm.isEmpty() ? tr("a VLM (none set in Tools › Settings)") : vlm;
    selectedVlm_->setText(tr("%1 with %2").arg(skill, model));
    allVlm_->setText(tr("All skills with %1").arg(model));
    selectedOffline_->setEnabled(selected);
    allOffline_->setEnabled(any);
    selectedVlm_->setEnabled(selected && !vlm.isEmpty());
    allVlm_->setEnabled(any && !vlm.isEmpty());
    cancel_->setEnabled(running);
}

std::shared_ptr<const KitchenReplay> LabelingController::replayOfSkill(int skillId) const {
    const int row = skills_.panel()->model()->rowOfSkill(skillId);
    const Dataset* dataset = host_.dataset();
    if (row < 0 || !dataset) throw Error("the skill is not among the discovered skills");
    return skillReplay(view_.scene(), *dataset, skills_.panel()->skills()[size_t(row)],
                       skills_.panel()->channels(), view_.robot());
}

bool LabelingController::labelSkills(bool all, bool useVlm) {
    if (isLabeling()) {
        host_.showStatus(tr("Labeling is running; cancel it or wait."));
        return false;
    }
    const std::vector<DiscoveredSkill>& skills = skills_.panel()->skills();
    std::vector<size_t> rows;
    if (all) {
        for (size_t row = 0; row < skills.size(); ++row) rows.push_back(row);
    } else if (skills_.panel()->selectedSkill() >= 0) {
        rows.push_back(static_cast<size_t>(skills_.panel()->selectedSkill()));
    }
    const Dataset* dataset = host_.dataset();
    if (rows.empty() || !dataset) {
        host_.showStatus(all ? tr("No skills to label: run a discovery first.")
                             : tr("Select a skill to label."));
        return false;
    }
    LabelingOptions options;
    try {
        options = labelingOptions(vlmSettings(), vlmApiKey(), useVlm);
    } catch (const std::exception& e) {
        host_.log(LogView::Level::Error, tr("The VLM settings are not usable: %1").arg(e.what()));
        return false;
    }
    options.robot = view_.robot();
    std::vector<LabelingJob> jobs;
    for (size_t row : rows) {
        LabelingJob job;
        job.skillId = skills[row].id;
        try {
            job.played = playedSkillTrajectory(*dataset, skills[row], skills_.panel()->channels());
            jobs.push_back(std::move(job));
        } catch (const Error& e) {
            host_.log(LogView::Level::Warning, tr("Skill %1 is not labeled: %2")
                                                   .arg(job.skillId)
                                                   .arg(toQString(std::string(e.what()))));
        }
    }
    if (jobs.empty()) {
        host_.showStatus(tr("None of the skills can be labeled; see the Log."));
        return false;
    }
    const QString labeler = options.vlm ? vlmName(vlmSettings()) : tr("the offline labeler");
    const int total = static_cast<int>(jobs.size());
    const int first = jobs.front().skillId;
    host_.log(LogView::Level::Info,
              tr("Labeling %n skill(s) with %1 …", nullptr, total).arg(labeler));
    task_->start(view_.scene(), std::move(jobs), std::move(options));
    panel_->showProgress(0, total, first, -1);
    if (auto* dock = qobject_cast<QDockWidget*>(panel_->parentWidget())) dock->raise();
    updateActions();
    return true;
}

void LabelingController::onProposed(const LabelProposal& proposal) {
    ProposalTableModel* model = panel_->model();
    // A new run of the same labeler replaces its old proposal for the skill.
    const int row = model->rowOf(proposal.skillId, proposal.provider, proposal.model);
    if (row >= 0) {
        model->replaceProposal(row, proposal);
    } else {
        model->insertProposal(model->rowCount(), proposal);
    }
    if (panel_->selectedProposal() < 0)
        panel_->selectProposal(row >= 0 ? row : model->rowCount() - 1);
}

void LabelingController::finish(const LabelingOutcome& outcome) {
    QString text;
    if (!outcome.error.isEmpty()) {
        text = tr("Labeling failed after %n proposal(s): %1", nullptr, outcome.proposed)
                   .arg(outcome.error);
        host_.log(LogView::Level::Error, text);
    } else if (outcome.stopped) {
        text = tr("Labeling cancelled: %1 of %2 skill(s) labeled.")
                   .arg(outcome.proposed)
                   .arg(outcome.requested);
        host_.log(LogView::Level::Info, text);
    } else {
        text = tr("%n proposal(s) made.", nullptr, outcome.proposed) + QLatin1Char(' ') +
               pendingText();
        host_.log(LogView::Level::Info, text);
    }
    panel_->showFinished(text);
    host_.showStatus(text);
    updateActions();
    emit finished(outcome);
}

void LabelingController::stop() {
    if (!isLabeling()) return;
    task_->stopAndWait();
    panel_->showFinished(tr("Labeling stopped: the skills changed."));
    updateActions();
}

QString LabelingController::pendingText() const {
    const int pending = panel_->model()->rowCount();
    return pending == 0 ? tr("No proposal is waiting.")
                        : tr("%n proposal(s) waiting: accept or reject them.", nullptr, pending);
}

void LabelingController::onProposalsChanged() {
    skills_.panel()->model()->setProposals(panel_->model()->proposals());
    if (!isLabeling()) panel_->showFinished(pendingText());
    if (restoring_) return;
    host_.changeProject([this](Project& p) { p.proposals = panel_->model()->proposals(); });
}

void LabelingController::restoreProposals() {
    restoring_ = true;
    panel_->model()->setProposals(host_.project().proposals);
    panel_->clearGrids();
    restoring_ = false;
    panel_->showFinished(panel_->model()->rowCount() > 0 ? pendingText() : QString());
    updateActions();
}

void LabelingController::applySettings() {
    panel_->setGridOptions(labelingOptions(vlmSettings(), {}, false).grid);
    updateActions();
}

bool LabelingController::acceptProposal(int row) {
    ProposalTableModel* proposals = panel_->model();
    if (row < 0 || row >= proposals->rowCount()) return false;
    const LabelProposal& p = proposals->proposals()[size_t(row)];
    if (!ProposalTableModel::isApplicable(p)) return false;
    SkillTableModel* skills = skills_.panel()->model();
    const int skillRow = skills->rowOfSkill(p.skillId);
    if (skillRow < 0) {
        host_.showStatus(tr("Skill %1 is not among the discovered skills.").arg(p.skillId));
        return false;
    }
    undo_->push(acceptProposalCommand(skills, skillRow, skills->labelFromProposal(skillRow, p),
                                      proposals, row));
    return true;
}

bool LabelingController::rejectProposal(int row) {
    ProposalTableModel* proposals = panel_->model();
    if (row < 0 || row >= proposals->rowCount()) return false;
    undo_->push(new RemoveProposalCommand(proposals, row));
    return true;
}

int LabelingController::acceptProposalsAbove(double threshold) {
    ProposalTableModel* proposals = panel_->model();
    SkillTableModel* skills = skills_.panel()->model();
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
        host_.showStatus(
            tr("No proposal has a confidence of %1 or more.").arg(threshold, 0, 'f', 2));
        return 0;
    }
    // From the last row up, so every removal leaves the rows still to come where they were.
    std::sort(rows.rbegin(), rows.rend());
    undo_->beginMacro(
        tr("accept %n proposal(s) at or above %1", nullptr, static_cast<int>(rows.size()))
            .arg(threshold, 0, 'f', 2));
    for (int row : rows) {
        const LabelProposal p = proposals->proposals()[size_t(row)];
        const int skillRow = skills->rowOfSkill(p.skillId);
        undo_->push(acceptProposalCommand(skills, skillRow, skills->labelFromProposal(skillRow, p),
                                          proposals, row));
    }
    undo_->endMacro();
    return static_cast<int>(rows.size());
}

}  // namespace sb
