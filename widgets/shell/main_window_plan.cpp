// The main window's Plan dock: goals planned and run with the project's labeled skills.
#include "core/plan/skill_library.h"
#include "widgets/shell/main_window.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/shell/qt_text.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_panel.h"

#include <QDockWidget>

namespace sb {

void MainWindow::createPlanDock(QDockWidget* tabWith) {
    plan_ = new PlanPanel(this);
    plan_->setUndoStack(undoStack_);
    auto* dock = new QDockWidget(tr("Plan"), this);
    dock->setObjectName(QStringLiteral("planDock"));
    dock->setWidget(plan_);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    tabifyDockWidget(tabWith, dock);

    connect(plan_, &PlanPanel::logMessage, this, &MainWindow::log);
    connect(plan_, &PlanPanel::kitchenChanged, this,
            [this](const KitchenScene& scene, const WorldState& state) {
                showKitchenView();
                robotPanel_->showKitchen(scene, state);
            });
    connect(plan_, &PlanPanel::replayReady, this,
            [this](std::shared_ptr<const KitchenReplay> replay) {
                showKitchenView();
                robotPanel_->setReplay(std::move(replay));
            });
    connect(plan_, &PlanPanel::plansChanged, this, [this] {
        if (restoringPlans_) return;
        project_.plans = plan_->plansJson();
        setModified(true);
    });
}

void MainWindow::updatePlanSkills() {
    plan_->setRobot(robot_);
    std::shared_ptr<const VqCnmp> model;
    std::vector<int> codeOfSkill;
    if (!project_.discoveryDir.empty() && skills_->model()->rowCount() > 0) {
        try {
            DiscoverySkillModel loaded = loadDiscoverySkillModel(project_.discoveryDir);
            model = std::make_shared<const VqCnmp>(std::move(loaded.model));
            codeOfSkill = std::move(loaded.codeOfSkill);
        } catch (const std::exception& e) {
            log(LogView::Level::Warning,
                tr("Plans cannot run: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    plan_->setSkillModel(std::move(model), std::move(codeOfSkill));
    plan_->setLabels(skills_->model()->labels());
}

void MainWindow::restorePlans() {
    plan_->stopAndWait();
    restoringPlans_ = true;
    const QString error = plan_->setPlansJson(project_.plans, toPath(projectFile_));
    // Not another project's plans: the panel starts empty (the project keeps its own until a
    // plan is edited).
    if (!error.isEmpty()) plan_->setPlansJson(nlohmann::json::array(), {});
    restoringPlans_ = false;
    if (!error.isEmpty())
        log(LogView::Level::Warning, tr("The saved plans were not restored: %1").arg(error));
    updatePlanSkills();
}

}  // namespace sb
