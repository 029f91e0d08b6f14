// The Plan panel's worker thread: planning, running, and building the replay.
#include "widgets/planning/plan_task.h"

#include <chrono>
#include <exception>

#include "core/plan/llm_planner.h"
#include "core/plan/side_effects.h"
#include "core/plan/symbolic_planner.h"
#include "core/vlm/vlm_error.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

QString whatOf(const std::exception& e) { return toQString(std::string(e.what())); }

PlanOutcome planOn(const PlanRequest& r, std::stop_token stop) {
    PlanOutcome out;
    try {
        if (r.llm) {
            LlmPlanOptions options;
            options.provider = *r.llm;
            const LlmPlanResult result =
                planWithLlm(r.scene, r.start, r.instruction, r.goal, options, stop);
            out.plan = result.plan;
            out.found = result.valid;
            out.reason = toQString(result.reason);
            if (out.found) {
                for (const std::string& e : planSideEffects(r.scene, r.start, out.plan, r.goal))
                    out.sideEffects << toQString(e);
            }
            return out;
        }
        const PlanResult result = planSymbolic(r.scene, r.start, r.goal, {}, stop);
        out.stopped = stop.stop_requested() && !result.found;
        out.found = result.found;
        out.plan = result.plan;
        out.reason = toQString(result.failure);
        for (const std::string& e : result.sideEffects) out.sideEffects << toQString(e);
    } catch (const VlmError& e) {
        out.stopped = e.kind() == VlmErrorKind::Cancelled;
        if (!out.stopped) out.error = whatOf(e);
    } catch (const std::exception& e) {
        out.error = whatOf(e);
    }
    return out;
}

}  // namespace

EeTrajectory chainTrajectories(const std::vector<StepResult>& steps, std::vector<double>& starts) {
    EeTrajectory out;
    starts.clear();
    for (const StepResult& s : steps) {
        const std::vector<EeSample>& samples = s.latent.trajectory.samples;
        double offset = 0.0;
        if (!out.samples.empty() && !samples.empty()) {
            const double period = samples.size() > 1 ? samples[1].t - samples[0].t : 0.1;
            offset = out.samples.back().t + period - samples.front().t;
        }
        starts.push_back(out.samples.empty() ? 0.0 : out.samples.back().t);
        for (EeSample sample : samples) {
            sample.t += offset;
            out.samples.push_back(sample);
        }
    }
    return out;
}

PlanTask::PlanTask(QObject* parent) : QObject(parent) {}

PlanTask::~PlanTask() { stopAndWait(); }

void PlanTask::plan(PlanRequest request) {
    work_.start([this, request = std::move(request)](std::stop_token stop,
                                                     const BackgroundWork::Post& post) {
        PlanOutcome out = planOn(request, stop);
        post.last([this, out = std::move(out)] { emit planned(out); });
    });
}

void PlanTask::run(RunRequest request) {
    work_.start([this, r = std::move(request)](std::stop_token stop,
                                               const BackgroundWork::Post& post) {
        using Clock = std::chrono::steady_clock;
        const auto begin = Clock::now();
        RunOutcome out;
        try {
            const std::shared_ptr<const RobotModel> robot =
                r.robot ? r.robot
                        : std::make_shared<const RobotModel>(loadUrdf(defaultRobotPath()));
            const KinematicChain chain(*robot, robot->root, defaultTipLink(*robot));
            const SkillLibrary library(r.scene, *r.model, r.labels, r.codeOfSkill);
            PlanExecutor executor(r.scene, *r.model, library, chain);
            const int total = static_cast<int>(r.plan.size());
            post([this, total] { emit stepStarted(0, total, -1.0); });
            const auto stepDone = [&](const StepResult& step, int index, int count) {
                post([this, step] { emit stepFinished(step); });
                if (!step.success || index + 1 >= count) return;
                const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
                const double left = elapsed / (index + 1) * (count - index - 1);
                post([this, index, count, left] { emit stepStarted(index + 1, count, left); });
            };
            const Goal& goal = r.goal;
            const KitchenScene& scene = r.scene;
            out.run = executor.run(
                r.start, r.plan,
                [&](const std::vector<WorldState>& states) {
                    return runFailure(scene, states, goal);
                },
                stepDone, stop);
            const EeTrajectory played = chainTrajectories(out.run.steps, out.stepStarts);
            if (!played.samples.empty() && !stop.stop_requested()) {
                ReplayPaths paths;
                paths.mean = played;
                std::vector<std::size_t> firstSamples;  // of each step, where the arm may
                std::size_t sample = 0;                 // change configuration as it did
                for (const StepResult& step : out.run.steps) {
                    firstSamples.push_back(sample);
                    sample += step.latent.trajectory.size();
                }
                out.replay = std::make_shared<const KitchenReplay>(
                    r.scene, r.start, played, std::move(paths), robot, std::move(firstSamples));
            }
        } catch (const std::exception& e) {
            out.error = whatOf(e);
        }
        post.last([this, out = std::move(out)] { emit ran(out); });
    });
}

void PlanTask::requestStop() { work_.requestStop(); }

void PlanTask::stopAndWait() { work_.stopAndWait(); }

}  // namespace sb
