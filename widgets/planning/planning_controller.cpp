// The Plan dock's controller: plans in the project, the skill model they run with.
#include "widgets/planning/planning_controller.h"

#include <exception>

#include "core/plan/skill_library.h"
#include "core/util/diagnostic.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"
#include "widgets/shell/project_host.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"

namespace sb {

PlanningController::PlanningController(ProjectHost& host, SkillsController& skills,
                                       RobotViewController& view, QUndoStack* undo, QWidget* parent)
    : QObject(parent), host_(host), skills_(skills), view_(view), panel_(new PlanPanel(parent)) {
    panel_->setUndoStack(undo);
    connect(panel_, &PlanPanel::logMessage, this,
            [this](LogView::Level level, const QString& text) { host_.log(level, text); });
    connect(panel_, &PlanPanel::kitchenChanged, this,
            [this](const KitchenScene& scene, const WorldState& state) {
                // Restored plans wait until the user turns to them; the view keeps the data.
                if (!restoring_) view_.show()->showKitchen(scene, state);
            });
    connect(panel_, &PlanPanel::replayReady, this, &PlanningController::playRun);
    connect(panel_, &PlanPanel::plansChanged, this, [this] {
        if (restoring_) return;
        host_.changeProject([this](Project& p) { p.plans = panel_->plansJson(); });
    });
    connect(&skills_, &SkillsController::skillsChanged, this, &PlanningController::updateSkills);
    connect(&skills_, &SkillsController::labelsEdited, this,
            [this] { panel_->setLabels(skills_.panel()->model()->labels()); });
}

void PlanningController::playRun(std::shared_ptr<const KitchenReplay> replay) {
    RobotViewPanel* view = view_.show();
    connect(view->timeline(), &Timeline::timeChanged, this, &PlanningController::followReplay,
            Qt::UniqueConnection);
    view->setReplay(std::move(replay));
    followReplay(0.0);
    view->timeline()->play();
}

void PlanningController::followReplay(double t) {
    if (const RobotViewPanel* view = view_.panel()) panel_->showReplayTime(view->replay(), t);
}

void PlanningController::setRobot(std::shared_ptr<const RobotModel> robot) {
    panel_->setRobot(std::move(robot));
}

void PlanningController::stopAndWait() { panel_->stopAndWait(); }

void PlanningController::updateSkills() {
    panel_->setRobot(view_.robot());
    std::shared_ptr<const VqCnmp> model;
    std::vector<int> codeOfSkill;
    const std::filesystem::path& dir = host_.project().discoveryDir;
    if (!dir.empty() && skills_.panel()->model()->rowCount() > 0) {
        try {
            DiscoverySkillModel loaded = loadDiscoverySkillModel(dir);
            model = std::make_shared<const VqCnmp>(std::move(loaded.model));
            codeOfSkill = std::move(loaded.codeOfSkill);
        } catch (const std::exception& e) {
            host_.log(LogView::Level::Warning,
                      tr("Plans cannot run: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    panel_->setSkillModel(std::move(model), std::move(codeOfSkill));
    panel_->setLabels(skills_.panel()->model()->labels());
}

void PlanningController::restorePlans() {
    panel_->stopAndWait();
    restoring_ = true;
    try {
        panel_->setPlansJson(host_.project().plans, toPath(host_.projectFile()));
    } catch (const InputError& e) {
        // Not another project's plans: the panel starts empty (the project keeps its own until
        // a plan is edited).
        panel_->setPlansJson(nlohmann::json::array(), {});
        host_.log(
            LogView::Level::Warning,
            tr("The saved plans were not restored: %1").arg(toQString(e.diagnostic().text())));
    }
    restoring_ = false;
    updateSkills();
}

}  // namespace sb
