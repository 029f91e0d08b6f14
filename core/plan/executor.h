// The plan executor: each step's latent plan from its labeled skill, IK on the robot, execution
// in the kitchen and a check of the step's symbolic effect; then the goal.
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <stop_token>
#include <string>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/plan/latent_planner.h"
#include "core/plan/plan_step.h"
#include "core/plan/skill_library.h"
#include "core/robot/arm_path.h"
#include "core/robot/kinematics.h"
#include "core/sim/collision.h"
#include "core/sim/execution.h"

namespace sb {

struct ExecutorOptions {
    ExecutorOptions() { latent.tolerance = 0.005; }
    // The paper stops at 2 cm; the open fingers clear a tomato by less than that on each side,
    // so a step plans its contact point closer.
    LatentPlanOptions latent;
    ExecutionOptions execution;
    ArmPathOptions ik;
    // Latent plans a step may try: the skill's code first, then restarts from offsets around it
    // that grow to about restartSpread times the mean distance between the model's codes by the
    // last candidate. Each is checked in the scene model (IK, execution with collisions, the
    // step's effect) before it counts; the first that passes is the step. 1: the code alone, as
    // in the paper.
    int candidates = 20;
    double restartSpread = 1.0;
};

struct StepResult {
    int index = 0;  // in the plan, from 0
    PlanStep step;
    std::string text;                                  // "pick(tomato, right cupboard)"
    int skillId = -1;                                  // the labeled skill it used; -1 when none
    Eigen::Vector3d target = Eigen::Vector3d::Zero();  // of the latent plan, robot base frame
    LatentPlan latent;  // residual, iterations, the decoded trajectory
    int candidate = 0;  // which latent plan this is: 0 from the skill's code
    int candidatesTried = 0;
    std::vector<Eigen::VectorXd> joints;  // the robot's joint path, one per trajectory sample
    std::vector<int> unreachable;         // sample indices the arm cannot follow (arm_path.h)
    ExecutionTrace trace;
    bool success = false;
    std::string reason;  // why not, when !success
};

struct PlanRun {
    std::vector<StepResult> steps;  // the steps tried, up to the first failure
    WorldState start, end;
    bool stepsSucceeded = false;  // every step ran and had its effect
    bool goalChecked = false;
    std::string goalFailure;  // why the goal does not hold at the end (when checked)
    bool success = false;     // every step, and the goal when one was given
    bool stopped = false;     // a stop request ended it early
    std::string failure;      // "step 2 place(tomato, pot): ..." or the goal's reason
};

// Why the goal does not hold over the run's worlds (the start, then the world after each step),
// empty when it does: runFailure of goal.h, for one.
using GoalCheck = std::function<std::string(const std::vector<WorldState>&)>;

// Called after every step (on the calling thread), with its index and the plan's length.
using StepCallback = std::function<void(const StepResult&, int index, int total)>;

// The arm a step moves: its chain, the check of its links against the fixtures (null: none) and
// the joints it stands at when the step begins (empty: homePosture).
struct StepArm {
    const KinematicChain& chain;
    const ArmCollision* collision = nullptr;
    Eigen::VectorXd joints;
};

// One step's low level in `state`: the latent plans of ExecutorOptions::candidates from `start`
// toward `target` (robot base frame), each solved by IK from the arm's joints (continuous, no
// link inside a fixture) and executed in `world` until one runs without collision and has the
// step's effect. Returns that one, or the first candidate with its reason when none does. Fills
// everything of StepResult but index, text and skillId.
StepResult checkedStep(const KitchenScene& scene, CollisionWorld& world, const StepArm& arm,
                       const VqCnmp& model,
                       const Eigen::VectorXd& start, const PlanStep& step,
                       const Eigen::Vector3d& target, const WorldState& state,
                       const ExecutorOptions& options);

// Holds references to the scene, model, library and chain; they must outlive it. Not
// thread-safe (it owns a collision world): one per thread.
class PlanExecutor {
public:
    PlanExecutor(const KitchenScene& scene, const VqCnmp& model, const SkillLibrary& library,
                 const KinematicChain& chain, const ExecutorOptions& options = {});
    ~PlanExecutor();
    PlanExecutor(const PlanExecutor&) = delete;
    PlanExecutor& operator=(const PlanExecutor&) = delete;

    // Runs the plan from `start` and stops at the first failed step. A step with no labeled
    // skill fails before anything moves. `goal` (optional) is checked at the end. The arm starts
    // at the scene's home posture and each step from where the last one ended; a step whose path
    // the arm cannot follow in that configuration may start in another (ik.freeStart: the arm
    // changes configuration between two steps, at the home pose they meet at).
    PlanRun run(const WorldState& start, const Plan& plan, const GoalCheck& goal = {},
                const StepCallback& stepDone = {}, std::stop_token stop = {});

    // What the latent plan of this step aims at in `state` (robot base frame): the object's
    // grasp point (pick), the tool point that lets the held object go just above placePose
    // (place), the tool point that tilts its mouth over the pot (pour). Empty reason: ok.
    Eigen::Vector3d stepTarget(const WorldState& state, const PlanStep& step,
                               std::string& reason) const;

private:
    StepResult runStep(const WorldState& state, const PlanStep& step, const Eigen::VectorXd& joints);

    const KitchenScene& scene_;
    const VqCnmp& model_;
    const SkillLibrary& library_;
    const KinematicChain& chain_;
    ExecutorOptions options_;
    std::unique_ptr<CollisionWorld> world_;
    std::unique_ptr<ArmCollision> arm_;
};

// The trace file of `run --out`: every step with its target, latent plan, trajectory, joint
// path, events and outcome, then the goal.
nlohmann::json planRunToJson(const KitchenScene& scene, const PlanRun& run);

// "✓ 1. pick(tomato, right cupboard)  residual 0.004 m, 12 iterations" or "✗ ...: reason".
std::string stepLine(const StepResult& step);
// One line per step ("✓ 1. pick(tomato, right cupboard)  residual 0.004 m, 12 iterations" or
// "✗ ... : reason"), then the goal's line.
std::string planRunText(const PlanRun& run);

}  // namespace sb
