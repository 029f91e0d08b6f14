// The plan executor: targets from the current world, latent plans, IK, execution, effect checks.
#include "core/plan/executor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/util/rng.h"

namespace sb {
namespace {

// How far the demonstrator's tool rises while pouring: the latent pour plans aim where the
// demos held the mouth over the pot.
constexpr double kPourRise = 0.01;
// A pick aims this far above the grasp point: a decoded mean keeps sinking a few millimetres
// after its gripper closes, which would press the grasped object into its support.
constexpr double kPickAimAbove = 0.01;

std::string format(const char* pattern, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, pattern, value);
    return buf;
}

// The tool point (world) that puts the held object's bottom center at `bottom`, the tool at the
// home orientation the demos keep.
Eigen::Vector3d toolFor(const KitchenScene& scene, const WorldState& state,
                        const Eigen::Vector3d& bottom) {
    return bottom - scene.robot.home.orientation * state.heldOffset.position;
}

// "+ holding(salt), - hand-empty": the symbolic change on one line.
std::string changeText(const KitchenScene& scene, const SymbolicDiff& diff) {
    std::string out;
    for (const Fact& f : diff.added) out += (out.empty() ? "+ " : ", + ") + factText(scene, f);
    for (const Fact& f : diff.removed) out += (out.empty() ? "- " : ", - ") + factText(scene, f);
    return out.empty() ? "nothing changed" : out;
}

// Why the step did not have its effect: a missed grasp when there was one, else the facts that
// do not hold and what changed instead.
std::string effectFailure(const KitchenScene& scene, const PlanStep& step,
                          const ExecutionTrace& trace) {
    const SymbolicState after = symbolicState(scene, trace.after);
    std::string missing;
    for (const Fact& f : skillEffect(scene, step.skill, step.object)) {
        if (!after.holds(f)) missing += (missing.empty() ? "" : ", ") + factText(scene, f);
    }
    if (missing.empty()) return {};
    for (const ExecutionEvent& e : trace.events) {
        if (e.kind == EventKind::GraspMiss)
            return "missed grasp at " + format("t=%.2f s", e.time) + ": " + e.text;
    }
    return "wrong effect: expected " + missing + "; " + changeText(scene, trace.diff);
}

nlohmann::json vec(const Eigen::VectorXd& v) {
    nlohmann::json out = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
    return out;
}

nlohmann::json trajectoryJson(const EeTrajectory& t) {
    nlohmann::json out = nlohmann::json::array();
    for (const EeSample& s : t.samples) {
        const Eigen::Quaterniond& q = s.orientation;
        out.push_back({s.t, s.position.x(), s.position.y(), s.position.z(), q.x(), q.y(), q.z(),
                       q.w(), s.gripper});
    }
    return out;
}

nlohmann::json factsJson(const KitchenScene& scene, const std::vector<Fact>& facts) {
    nlohmann::json out = nlohmann::json::array();
    for (const Fact& f : facts) out.push_back(factText(scene, f));
    return out;
}

nlohmann::json stepJson(const KitchenScene& scene, const StepResult& s) {
    nlohmann::json events = nlohmann::json::array();
    for (const ExecutionEvent& e : s.trace.events) {
        events.push_back({{"t", e.time},
                          {"kind", eventKindName(e.kind)},
                          {"object", e.object >= 0 ? scene.objects[e.object].name : ""},
                          {"other", e.other},
                          {"text", e.text}});
    }
    nlohmann::json joints = nlohmann::json::array();
    for (const Eigen::VectorXd& q : s.joints) joints.push_back(vec(q));
    return {{"index", s.index + 1},
            {"step", s.text},
            {"skill", s.skillId},
            {"success", s.success},
            {"reason", s.reason},
            {"target", vec(s.target)},
            {"residual", s.latent.residual},
            {"initialResidual", s.latent.initialResidual},
            {"iterations", s.latent.iterations},
            {"candidate", s.candidate},  // 0: planned from the skill's code
            {"candidatesTried", s.candidatesTried},
            {"reached", s.latent.reached},
            {"contactTime", s.latent.contactTime},
            {"trajectory", trajectoryJson(s.latent.trajectory)},
            {"trajectoryColumns", trajectoryColumns()},
            {"joints", joints},
            {"unreachable", s.unreachable},
            {"events", events},
            {"added", factsJson(scene, s.trace.diff.added)},
            {"removed", factsJson(scene, s.trace.diff.removed)}};
}

// The mean distance between the model's codes: the scale of the restarts' offsets.
double meanCodeDistance(const VqCnmp& model) {
    double sum = 0.0;
    int pairs = 0;
    for (int a = 0; a < model.codes(); ++a) {
        for (int b = a + 1; b < model.codes(); ++b, ++pairs)
            sum += (model.code(a) - model.code(b)).norm();
    }
    return pairs > 0 ? sum / pairs : 0.0;
}

// Candidate `c` of `count`'s start: the skill's code, then fixed pseudo-random offsets around
// it, of a size growing to about `scale` by the last, the same for every step (a plan's run is
// reproducible). The near restarts keep the skill's motion; the far ones leave it more room.
Eigen::VectorXd candidateStart(const Eigen::VectorXd& code, int c, int count, double scale) {
    Eigen::VectorXd z = code;
    if (c == 0) return z;
    Rng rng(0x5eedULL + static_cast<std::uint64_t>(c));
    const double perDim = scale * c / (count - 1) / std::sqrt(static_cast<double>(z.size()));
    for (Eigen::Index i = 0; i < z.size(); ++i)
        z[i] += perDim * rng.uniform(-std::sqrt(3.0), std::sqrt(3.0));
    return z;
}

// One candidate: its latent plan, IK, execution in `world` and the effect check.
StepResult tryCandidate(const KitchenScene& scene, CollisionWorld& world, const StepArm& arm,
                        const VqCnmp& model,
                        const Eigen::VectorXd& start, const PlanStep& step,
                        const Eigen::Vector3d& target, const WorldState& state,
                        const PlanScene& planned, const ExecutorOptions& options) {
    StepResult r;
    r.step = step;
    r.target = target;
    r.trace.before = r.trace.after = state;
    try {
        r.latent = planLatent(model, start, step.skill.action, target, options.latent, &planned);
    } catch (const Error& e) {
        r.reason = std::string("the model cannot be planned with: ") + e.what();
        return r;
    }
    const std::string offTarget =
        r.latent.reached
            ? ""
            : format(" (the latent plan ended %.3f m from its target)", r.latent.residual);
    const Eigen::VectorXd seed =
        arm.joints.size() == arm.chain.dof() ? arm.joints : homePosture(arm.chain);
    const TrajectoryIk ik =
        solveTrajectoryIk(arm.chain, r.latent.trajectory, seed, options.ik, arm.collision);
    r.joints = ik.joints;
    r.unreachable = ik.unreachable;
    if (!ik.unreachable.empty()) {
        const int i = ik.unreachable.front();
        r.reason = "unreachable at " +
                   format("t=%.2f s", r.latent.trajectory.samples[static_cast<std::size_t>(i)].t) +
                   " (sample " + std::to_string(i) + ", " + std::to_string(ik.unreachable.size()) +
                   " of " + std::to_string(r.latent.trajectory.size()) +
                   " samples): " + ik.reasons.front() + offTarget;
        return r;
    }
    r.trace = execute(scene, world, state, r.latent.trajectory, options.execution);
    if (!r.trace.success) {
        const ExecutionEvent& e = r.trace.events.back();
        r.reason = std::string(eventKindName(e.kind)) + " at " + format("t=%.2f s", e.time) + ": " +
                   e.text + offTarget;
        return r;
    }
    r.reason = effectFailure(scene, step, r.trace);
    if (!r.reason.empty()) r.reason += offTarget;
    r.success = r.reason.empty();
    return r;
}

}  // namespace

StepResult checkedStep(const KitchenScene& scene, CollisionWorld& world, const StepArm& arm,
                       const VqCnmp& model,
                       const Eigen::VectorXd& start, const PlanStep& step,
                       const Eigen::Vector3d& target, const WorldState& state,
                       const ExecutorOptions& options) {
    const double scale = options.restartSpread * meanCodeDistance(model);
    // Without a spread every restart would repeat the first plan.
    const int candidates = scale > 0.0 ? std::max(1, options.candidates) : 1;
    const PlanScene planned = planScene(scene, state);
    StepResult first;
    for (int c = 0; c < candidates; ++c) {
        StepResult r =
            tryCandidate(scene, world, arm, model, candidateStart(start, c, candidates, scale),
                         step, target, state, planned, options);
        r.candidate = c;
        r.candidatesTried = c + 1;
        if (r.success) return r;
        if (c == 0) first = std::move(r);
        // A model that cannot be planned with fails the same way from every start.
        if (first.latent.trajectory.samples.empty()) break;
        first.candidatesTried = c + 1;
    }
    if (first.candidatesTried > 1) {
        first.reason +=
            " [all " + std::to_string(first.candidatesTried) + " candidate plans failed]";
    }
    return first;
}

PlanExecutor::PlanExecutor(const KitchenScene& scene, const VqCnmp& model,
                           const SkillLibrary& library, const KinematicChain& chain,
                           const ExecutorOptions& options)
    : scene_(scene),
      model_(model),
      library_(library),
      chain_(chain),
      options_(options),
      world_(std::make_unique<CollisionWorld>(scene)),
      arm_(std::make_unique<ArmCollision>(chain, scene)) {}

PlanExecutor::~PlanExecutor() = default;

Eigen::Vector3d PlanExecutor::stepTarget(const WorldState& state, const PlanStep& step,
                                         std::string& reason) const {
    reason.clear();
    const SceneObject& object = scene_.objects[static_cast<std::size_t>(step.object)];
    const ObjectState& now = state.objects[static_cast<std::size_t>(step.object)];
    const Region& region = scene_.regions[static_cast<std::size_t>(step.skill.region)];
    Eigen::Vector3d world = Eigen::Vector3d::Zero();
    if (step.skill.action == SkillAction::Pick) {
        world = now.pose.isometry() * object.grasp + Eigen::Vector3d(0.0, 0.0, kPickAimAbove);
    } else if (step.skill.action == SkillAction::Place) {
        const std::optional<Pose> pose = placePose(scene_, state, step.object, step.skill.region);
        if (!pose) {
            reason = region.name + " has no free place for " + object.name;
            return world;
        }
        Eigen::Vector3d bottom = pose->position;
        bottom.z() = releaseBottom(scene_, region);
        world = toolFor(scene_, state, bottom);
    } else {
        const Eigen::Vector3d bottom(region.demoCenter.x(), region.demoCenter.y(),
                                     releaseBottom(scene_, region));
        world = toolFor(scene_, state, bottom);
        // Shift the tool so the tilted object's mouth, not its axis, ends over the pot.
        const Eigen::Quaterniond home = scene_.robot.home.orientation;
        const Eigen::Vector3d mouth =
            home * (state.heldOffset.isometry() * Eigen::Vector3d(0, 0, object.shape.height()));
        const Eigen::AngleAxisd tilt(kPourDegreesMean * M_PI / 180.0, home * Eigen::Vector3d::UnitZ());
        world.head<2>() -= (tilt * mouth).head<2>();
        world.z() += kPourRise;
    }
    return scene_.baseToWorld().inverse() * world;
}

StepResult PlanExecutor::runStep(const WorldState& state, const PlanStep& step,
                                 const Eigen::VectorXd& joints) {
    StepResult r;
    r.step = step;
    r.text = stepText(scene_, step);
    r.trace.before = r.trace.after = state;
    r.reason = preconditionFailure(scene_, state, step);
    if (!r.reason.empty()) return r;
    const LibrarySkill* skill = library_.find(step.skill);
    if (!skill) {
        r.reason = "no skill labeled " + skillLabel(scene_, step.skill) + "; label one";
        return r;
    }
    r.skillId = skill->skillId;
    const Eigen::Vector3d target = stepTarget(state, step, r.reason);
    if (!r.reason.empty()) return r;
    StepResult checked = checkedStep(scene_, *world_, {chain_, arm_.get(), joints}, model_,
                                     skill->latent, step, target, state, options_);
    checked.text = std::move(r.text);
    checked.skillId = r.skillId;
    return checked;
}

PlanRun PlanExecutor::run(const WorldState& start, const Plan& plan, const GoalCheck& goal,
                          const StepCallback& stepDone, std::stop_token stop) {
    PlanRun out;
    out.start = out.end = start;
    const int total = static_cast<int>(plan.size());
    auto failAt = [&](StepResult r, int i) {
        r.index = i;
        out.failure = "step " + std::to_string(i + 1) + " " + r.text + ": " + r.reason;
        out.steps.push_back(std::move(r));
        if (stepDone) stepDone(out.steps.back(), i, total);
        return out;
    };
    // A plan that cannot run to the end for want of a labeled skill does not start.
    for (int i = 0; i < total; ++i) {
        const PlanStep& step = plan[static_cast<std::size_t>(i)];
        if (library_.find(step.skill)) continue;
        StepResult r;
        r.step = step;
        r.text = stepText(scene_, step);
        r.trace.before = r.trace.after = start;
        r.reason = library_.missingSkill(scene_, {step});
        return failAt(std::move(r), i);
    }
    WorldState state = start;
    std::vector<WorldState> worlds = {start};
    Eigen::VectorXd joints = sceneHomePosture(chain_, scene_, *arm_);
    for (int i = 0; i < total; ++i) {
        if (stop.stop_requested()) {
            out.stopped = true;
            out.failure = "stopped before step " + std::to_string(i + 1);
            return out;
        }
        StepResult r = runStep(state, plan[static_cast<std::size_t>(i)], joints);
        out.end = state = r.trace.after;
        if (!r.success) return failAt(std::move(r), i);
        if (!r.joints.empty()) joints = r.joints.back();
        r.index = i;
        out.steps.push_back(std::move(r));
        worlds.push_back(state);
        if (stepDone) stepDone(out.steps.back(), i, total);
    }
    out.stepsSucceeded = true;
    if (goal) {
        out.goalChecked = true;
        out.goalFailure = goal(worlds);
        if (!out.goalFailure.empty()) out.failure = "goal not reached: " + out.goalFailure;
    }
    out.success = out.goalFailure.empty();
    return out;
}

nlohmann::json planRunToJson(const KitchenScene& scene, const PlanRun& run) {
    nlohmann::json steps = nlohmann::json::array();
    for (const StepResult& s : run.steps) steps.push_back(stepJson(scene, s));
    return {{"scene", scene.name},
            {"success", run.success},
            {"stepsSucceeded", run.stepsSucceeded},
            {"goalChecked", run.goalChecked},
            {"goalFailure", run.goalFailure},
            {"stopped", run.stopped},
            {"failure", run.failure},
            {"steps", steps},
            {"finalState", symbolicText(scene, symbolicState(scene, run.end))}};
}

std::string stepLine(const StepResult& s) {
    std::string out =
        std::string(s.success ? "✓ " : "✗ ") + std::to_string(s.index + 1) + ". " + s.text;
    if (s.skillId >= 0) {
        out += format("  residual %.3f m", s.latent.residual) + ", " +
               std::to_string(s.latent.iterations) + " iterations";
        if (s.success && s.candidate > 0) out += ", candidate " + std::to_string(s.candidate + 1);
    }
    if (!s.success) out += ": " + s.reason;
    return out;
}

std::string planRunText(const PlanRun& run) {
    std::string out;
    for (const StepResult& s : run.steps) out += stepLine(s) + "\n";
    if (run.stopped) out += "stopped\n";
    if (run.goalChecked) {
        out += run.goalFailure.empty() ? "goal reached\n"
                                       : "goal not reached: " + run.goalFailure + "\n";
    }
    out += run.success ? "result: success\n" : "result: FAILED: " + run.failure + "\n";
    return out;
}

}  // namespace sb
