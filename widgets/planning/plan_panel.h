// The Plan dock: a goal (typed, with completion, or a task of the suite and its kitchen), the
// planner's steps as an editable, undoable list checked after every edit, and Run, which
// executes the steps on the trained skills and hands the replay to the 3D view.
#pragma once

#include <QWidget>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/plan/goal.h"
#include "core/plan/task_suite.h"
#include "core/project/labels.h"
#include "core/render/kitchen_replay.h"
#include "core/robot/robot_model.h"
#include "core/vlm/vlm_client.h"
#include "widgets/shell/log_view.h"

class QComboBox;
class QCompleter;
class QLabel;
class QLayout;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTableView;
class QUndoStack;

namespace sb {

class GoalEdit;
class PlanStepModel;
class PlanTask;
struct PlanOutcome;
struct RunOutcome;
struct StepResult;

// Red text for the panel's error lines (goal, plan problem, status).
inline constexpr char kPlanErrorStyle[] = "color: #c62828;";

class PlanPanel : public QWidget {
    Q_OBJECT

public:
    explicit PlanPanel(QWidget* parent = nullptr);
    ~PlanPanel() override;

    // The project's kitchen; also reloads the task suite (resources/tasks) for it. Clears the
    // steps and the undo stack.
    void setScene(const KitchenScene& scene);
    // The model whose codes the labels' skills map to (codeOfSkill as in SkillLibrary; empty:
    // code = skill id), and the labels. Null model or no usable label: Run is disabled.
    void setSkillModel(std::shared_ptr<const VqCnmp> model, std::vector<int> codeOfSkill = {});
    void setLabels(std::vector<SkillLabel> labels);
    // Null: the bundled UR10.
    void setRobot(std::shared_ptr<const RobotModel> robot) { robot_ = std::move(robot); }
    // Where step edits go (the window's Edit menu). Not owned; null: a stack of the panel's own.
    void setUndoStack(QUndoStack* stack);
    // Offers the LLM planner while set.
    void setLlmProvider(std::optional<ProviderConfig> provider);

    // For Project::plans: every plan of the Plan list (goal, task, steps, last run), the shown
    // one as it is now; plans with neither goal nor steps are left out.
    nlohmann::json plansJson() const;
    // Restores what plansJson wrote and shows the first plan; an empty array clears. Throws
    // sb::InputError naming the field (and nothing changes) when a plan does not fit its kitchen.
    void setPlansJson(const nlohmann::json& plans, const std::filesystem::path& file);
    // The Plan list: shows plan `index` (the shown one is kept as it is), starts an empty one,
    // or deletes the shown one.
    void selectPlan(int index);
    void newPlan();
    void deletePlan();
    // Names the shown plan; an empty name restores the automatic one (its task, or the start
    // of its goal). The Rename button asks for it.
    void renamePlan(const QString& name);
    QPushButton* renamePlanButton() const { return renamePlan_; }

    // Plans the goal on a worker thread; false (with the reason shown) when it cannot start.
    bool plan();
    // Runs the steps on a worker thread; false when Run is disabled.
    bool run();
    void cancel();
    void stopAndWait();
    // The 3D view shows `shown` at normalized time t: while that is the last run's replay, the
    // step it plays is highlighted (and scrolled to); otherwise none is.
    void showReplayTime(const KitchenReplay* shown, double t);
    bool isRunning() const;

    // The kitchen the steps refer to (a task variation or the project's).
    const KitchenScene& kitchen() const;
    PlanStepModel* stepModel() const { return steps_; }
    GoalEdit* goalEdit() const { return goal_; }
    QLabel* goalError() const { return goalError_; }
    QCompleter* completer() const { return completer_; }
    QComboBox* planCombo() const { return planCombo_; }
    QPushButton* deletePlanButton() const { return deletePlan_; }
    QComboBox* taskCombo() const { return taskCombo_; }
    QSpinBox* variationSpin() const { return variation_; }
    QRadioButton* llmRadio() const { return llm_; }
    QTableView* stepView() const { return view_; }
    QLabel* problemLabel() const { return problem_; }
    QPushButton* planButton() const { return plan_; }
    QPushButton* runButton() const { return run_; }
    QString statusText() const;

signals:
    void logMessage(sb::LogView::Level level, const QString& text);
    // The kitchen changed (another task or variation): show it at rest.
    void kitchenChanged(const sb::KitchenScene& scene, const sb::WorldState& state);
    // A run ended: the robot doing the steps one after another, for RobotViewPanel::setReplay.
    void replayReady(std::shared_ptr<const sb::KitchenReplay> replay);
    // What plansJson returns changed (the project is modified).
    void plansChanged();

private:
    QWidget* createGoalBox();
    QLayout* createGoalField(QWidget* box);
    QLayout* createPlanList(QWidget* box);  // the Plan row of the goal box
    // The shown plan as a plan file entry; null with neither goal nor steps.
    nlohmann::json shownPlanJson() const;
    bool shownPlanEmpty() const;  // neither goal nor steps
    // What the status says of the plan shown: its last run, or what to do next.
    QString shownPlanStatus() const;
    // Checks one entry of Project::plans and finds its kitchen; throws sb::InputError naming
    // the field.
    struct LoadedPlan;
    LoadedPlan readPlan(const nlohmann::json& plan, const std::filesystem::path& file,
                        const std::string& field) const;
    void showPlan(const nlohmann::json& plan);  // null: an empty plan
    void fillPlan(const nlohmann::json& plan);
    void refreshPlanList();
    QString planListText(int index) const;
    // A plan's name when the user gave none: the task's title while the goal is the task's,
    // else the first atoms of the goal.
    QString automaticName(const QString& goal, const std::string& taskId) const;
    QWidget* createSteps();
    QLayout* createStepButtons(QWidget* box);
    void chooseTask();
    void applyKitchen(KitchenScene kitchen);
    void parseGoalText();
    void completeWord();
    void insertCompletion(const QString& word);
    void onPlanned(const PlanOutcome& outcome);
    void onStepStarted(int index, int total, double secondsLeft);
    void onStepFinished(const StepResult& result);
    void onRan(const RunOutcome& outcome);
    void updateButtons();
    QString runBlocker() const;
    void showStatus(const QString& text, bool error = false);

    KitchenScene base_;
    std::vector<Task> tasks_;
    std::optional<Goal> goalValue_;
    std::shared_ptr<const VqCnmp> model_;
    std::vector<int> codeOfSkill_;
    std::vector<SkillLabel> labels_;
    std::shared_ptr<const RobotModel> robot_;
    std::optional<ProviderConfig> provider_;
    QUndoStack* ownStack_;
    QString planner_ = QStringLiteral("edited");
    QString name_;  // the shown plan's, as the user named it
    bool ran_ = false;
    bool runSuccess_ = false;
    QString runFailure_;
    std::shared_ptr<const KitchenReplay> replay_;  // of the last run
    // The Plan list: entries as Project::plans holds them (null: a new, empty plan); the shown
    // one's entry is refreshed from the widgets when another is shown or the list is saved.
    std::vector<nlohmann::json> plans_{nlohmann::json()};
    int shown_ = 0;
    bool showingPlan_ = false;  // showPlan is filling the widgets: not an edit

    PlanStepModel* steps_;
    PlanTask* task_;
    QComboBox* planCombo_ = nullptr;
    QPushButton* newPlan_ = nullptr;
    QPushButton* deletePlan_ = nullptr;
    QPushButton* renamePlan_ = nullptr;
    QComboBox* taskCombo_ = nullptr;
    QSpinBox* variation_ = nullptr;
    GoalEdit* goal_ = nullptr;
    QCompleter* completer_ = nullptr;
    QLabel* goalError_ = nullptr;
    QRadioButton* symbolic_ = nullptr;
    QRadioButton* llm_ = nullptr;
    QPushButton* plan_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QTableView* view_ = nullptr;
    QPushButton* add_ = nullptr;
    QPushButton* remove_ = nullptr;
    QPushButton* up_ = nullptr;
    QPushButton* down_ = nullptr;
    QLabel* problem_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace sb
