// Plans and runs plans on a worker thread for the Plan panel: the symbolic or LLM planner, then
// the executor (latent plan, IK, execution per step) and the replay of what the robot did.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/plan/executor.h"
#include "core/plan/goal.h"
#include "core/project/labels.h"
#include "core/render/kitchen_replay.h"
#include "core/robot/robot_model.h"
#include "core/vlm/vlm_client.h"
#include "widgets/shell/background_work.h"

namespace sb {

struct PlanRequest {
    KitchenScene scene;
    WorldState start;
    Goal goal;
    std::string instruction;            // the goal in words, for the LLM
    std::optional<ProviderConfig> llm;  // set: ask the LLM, else the symbolic planner
};

struct PlanOutcome {
    bool found = false;
    Plan plan;       // also the LLM's steps when its plan was not valid
    QString reason;  // why there is no (valid) plan
    QString error;   // the planner failed (network, render); the plan is empty
    bool stopped = false;
    QStringList sideEffects;  // what the plan changes that the goal did not ask for
};

struct RunRequest {
    KitchenScene scene;
    WorldState start;
    Goal goal;
    Plan plan;
    std::shared_ptr<const VqCnmp> model;
    std::vector<SkillLabel> labels;
    std::vector<int> codeOfSkill;             // empty: code = skill id
    std::shared_ptr<const RobotModel> robot;  // null: the bundled UR10
};

struct RunOutcome {
    PlanRun run;
    // The steps' trajectories one after the other, from run.start; null when no step moved.
    std::shared_ptr<const KitchenReplay> replay;
    std::vector<double> stepStarts;  // s into the replay where each step of run.steps starts
    QString error;                   // the run could not start (no robot chain, bad model)
};

class PlanTask : public QObject {
    Q_OBJECT

public:
    explicit PlanTask(QObject* parent = nullptr);
    ~PlanTask() override;  // stops and joins

    // Each does nothing while a job is running.
    void plan(PlanRequest request);
    void run(RunRequest request);
    // Returns at once; the job's finished signal follows (planners and the executor check the
    // stop token between states and steps).
    void requestStop();
    // Stops and joins; nothing more is emitted for the job.
    void stopAndWait();
    bool isRunning() const { return work_.isRunning(); }

signals:
    void planned(const sb::PlanOutcome& outcome);
    // Before step `index` of `total` starts; seconds left is negative until one step finished.
    void stepStarted(int index, int total, double secondsLeft);
    void stepFinished(const sb::StepResult& result);
    void ran(const sb::RunOutcome& outcome);

private:
    BackgroundWork work_{this};
};

// The trajectories of the steps that moved, chained in time (each starts one sample period
// after the previous one ends); `starts` gets where each step begins.
EeTrajectory chainTrajectories(const std::vector<StepResult>& steps, std::vector<double>& starts);

}  // namespace sb
