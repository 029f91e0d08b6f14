// The low-level evaluation: demos -> discovery -> offline labels -> random trials, each step
// latent-planned, solved by IK on the UR10 and executed in the kitchen.
#include "core/eval/low_level_eval.h"
#include "core/eval/low_level_trials.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>

#include "core/data/importer.h"
#include "core/discovery/discovery.h"
#include "core/discovery/fold.h"
#include "core/discovery/selection.h"
#include "core/model/checkpoint.h"
#include "core/render/skill_replay.h"
#include "core/robot/kinematics.h"
#include "core/sim/collision.h"
#include "core/sim/execution.h"
#include "core/sim/offline_labeler.h"
#include "core/util/rng.h"

namespace sb {
namespace {

constexpr int kFailuresKept = 5;

// The skills one mode plans with: a model and the latent each labeled skill starts from.
struct TrialSkills {
    const VqCnmp* model = nullptr;
    std::vector<std::pair<SkillSpec, Eigen::VectorXd>> starts;
};

struct Context {
    const KitchenScene& scene;
    CollisionWorld& world;
    const KinematicChain& chain;
    const ArmCollision& arm;
    Eigen::VectorXd home;  // sceneHomePosture
    const ExecutorOptions& step;
};

struct StepOutcome {
    std::string failure;  // empty: the step did what it should
    WorldState after;
    std::optional<double> residual;
};

StepOutcome runStep(const Context& c, const TrialSkills& skills, const WorldState& start,
                    const TrialStep& step) {
    StepOutcome out;
    const std::string label = skillLabel(c.scene, step.skill);
    const auto it = std::find_if(skills.starts.begin(), skills.starts.end(),
                                 [&](const auto& s) { return s.first == step.skill; });
    if (it == skills.starts.end()) {
        out.failure = "no skill is labeled " + label;
        return out;
    }
    const Eigen::Vector3d target = c.scene.baseToWorld().inverse() * step.tcp;
    // Each trial step starts from the home posture, as the trial's demonstration does.
    const StepResult r = checkedStep(c.scene, c.world, {c.chain, &c.arm, c.home}, *skills.model,
                                     it->second, {step.skill, step.object}, target, start, c.step);
    out.residual = r.latent.residual;
    if (!r.success) out.failure = label + ": " + r.reason;
    out.after = r.trace.after;
    return out;
}

// The offline labeler's label for each discovered skill (its decoded mean, no ground truth);
// of two skills with one label, the more confident one.
std::vector<std::pair<SkillSpec, int>> labelSkills(const KitchenScene& scene,
                                                   const VqCnmp& selected,
                                                   const std::vector<DiscoveredSkill>& skills,
                                                   const LatentPlanOptions& plan,
                                                   std::string& note) {
    std::vector<std::pair<SkillSpec, int>> out;
    std::vector<double> confidence;
    for (const DiscoveredSkill& s : skills) {
        const OfflineLabel l = labelOffline(
            scene, decodedSkillTrajectory(selected, s.code, plan.samples, plan.duration));
        note += " " + std::to_string(s.id) + "=" + (l.label.empty() ? "?" : l.label);
        const std::optional<SkillSpec> spec = parseSkillLabel(scene, l.label);
        if (!spec) continue;
        const auto it =
            std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == *spec; });
        if (it == out.end()) {
            out.push_back({*spec, s.id});
            confidence.push_back(l.confidence);
        } else if (l.confidence > confidence[it - out.begin()]) {
            it->second = s.id;
            confidence[it - out.begin()] = l.confidence;
        }
    }
    return out;
}

// The trials' skills from a model: each label's skill starts at its code, which is the skill's
// code in a discovery model (`skills`) or the skill id itself (the self-supervised model).
TrialSkills library(const VqCnmp& model, const std::vector<std::pair<SkillSpec, int>>& labels,
                    const std::vector<DiscoveredSkill>* skills) {
    TrialSkills lib;
    lib.model = &model;
    for (const auto& [spec, id] : labels)
        lib.starts.push_back({spec, model.code(skills ? (*skills)[id].code : id)});
    return lib;
}

void runTrials(const Context& c, const TrialSkills& lib, LowLevelCell& cell, int trials,
               std::uint64_t seed, const std::stop_token& stop) {
    for (int k = 0; k < trials && !stop.stop_requested(); ++k) {
        Rng rng(seed * 1000003ULL + std::uint64_t(cell.task) * 7919ULL + std::uint64_t(k));
        const Trial trial = makeTrial(c.scene, cell.task, rng, k);
        WorldState world = trial.start;
        std::string failure;
        for (const TrialStep& step : trial.steps) {
            StepOutcome o = runStep(c, lib, world, step);
            if (o.residual) {
                ++cell.plans;
                cell.residualSum += *o.residual;
            }
            if (!o.failure.empty()) {
                failure = o.failure;
                break;
            }
            world = std::move(o.after);
        }
        ++cell.trials;
        if (failure.empty()) {
            ++cell.successes;
        } else if (int(cell.failures.size()) < kFailuresKept) {
            cell.failures.push_back("trial " + std::to_string(k + 1) + ": " + failure);
        }
    }
}

// The discovery's fold: the kitchen's skill count, the evaluation's seeds and budget.
FoldSettings discoveryFold(const LowLevelEvalSettings& settings, const KitchenScene& scene) {
    FoldSettings fold;
    fold.sizes = {int(kitchenSkills(scene).size())};
    fold.seeds = settings.discoverySeeds;
    fold.firstSeed = settings.seed;
    fold.train.iterations = settings.iterations;
    fold.jobs = settings.jobs;
    return fold;
}

// A discovery model and its skills: each skill's code and offline label.
struct LabeledModel {
    VqCnmp model;
    std::vector<DiscoveredSkill> skills;
    std::vector<std::pair<SkillSpec, int>> labels;  // skill id
};

// The unsupervised model with time features: the discovery's fold again, with
// settings.unsupervisedTimeFeatures in the decoders, the consensus run kept in memory.
// nullopt when stopped.
std::optional<LabeledModel> trainUnsupervised(const LowLevelEvalSettings& settings,
                                              const KitchenScene& scene, const Dataset& dataset,
                                              std::stop_token stop) {
    FoldSettings fold = discoveryFold(settings, scene);
    fold.model.timeFeatures = settings.unsupervisedTimeFeatures;
    std::vector<std::optional<VqCnmp>> models(foldRuns(fold).size());
    FoldCallbacks callbacks;
    callbacks.finished = [&](int run, const RunResult&, const VqCnmp* model) {
        if (model) models[std::size_t(run)] = *model;  // each worker writes only its own slot
    };
    const std::vector<RunResult> runs = runFold(dataset, fold, {}, callbacks, stop);
    if (stop.stop_requested()) return std::nullopt;
    const Selection chosen = selectRun(runs, fold.sizes[0], SelectionRule::Consensus);
    if (chosen.run < 0) throw Error("unsupervised discovery: " + chosen.reason);
    VqCnmp& model = *models[std::size_t(chosen.run)];
    std::vector<DiscoveredSkill> skills =
        discoveredSkills(model, dataset, runs[std::size_t(chosen.run)].assignment);
    return LabeledModel{std::move(model), std::move(skills), {}};
}

}  // namespace

const std::vector<LowLevelTask>& lowLevelTasks() {
    static const std::vector<LowLevelTask> tasks{LowLevelTask::PickUp, LowLevelTask::Place,
                                                 LowLevelTask::Retrieve, LowLevelTask::Cook};
    return tasks;
}

const char* lowLevelTaskName(LowLevelTask task) {
    switch (task) {
        case LowLevelTask::PickUp:
            return "pick-up";
        case LowLevelTask::Place:
            return "place";
        case LowLevelTask::Retrieve:
            return "retrieve";
        case LowLevelTask::Cook:
            return "cook";
    }
    return "?";
}

const char* skillModelModeName(SkillModelMode mode) {
    return mode == SkillModelMode::Unsupervised ? "unsupervised" : "self-supervised";
}

namespace {

void checkSettings(const LowLevelEvalSettings& settings) {
    if (settings.workDir.empty()) throw Error("the evaluation needs a work folder");
    if (settings.demosPerSkill.empty() || settings.modes.empty() || settings.trials < 1)
        throw Error("the evaluation needs demos per skill, modes and trials >= 1");
    for (int n : settings.demosPerSkill)
        if (n < 1) throw Error("demos per skill must be >= 1");
}

// The models of one demos-per-skill count, labeled offline.
struct CountModels {
    VqCnmp retrained;                          // the self-supervised model
    LabeledModel discovered;                   // the discovery's selected model
    std::optional<LabeledModel> unsupervised;  // with time features, when asked for
};

// Demos, discovery, the unsupervised model if asked for, and offline labels for `n` demos per
// skill; nullopt when stopped. Label notes go to the log and the report.
std::optional<CountModels> prepareModels(const LowLevelEvalSettings& settings,
                                         const KitchenScene& scene, int n,
                                         const std::function<void(const std::string&)>& say,
                                         LowLevelEvalReport& report, std::stop_token stop) {
    const std::filesystem::path dir = settings.workDir / ("n" + std::to_string(n));
    std::filesystem::remove_all(dir);
    say("n=" + std::to_string(n) + ": discovering from " + std::to_string(n) + " demos per skill");
    writeKitchenDataset(dir / "data", n, settings.seed);
    const Dataset dataset = importDataset(dir / "data").dataset;
    DiscoveryCallbacks callbacks;
    callbacks.log = say;
    const DiscoveryReport found = runDiscovery(dataset, discoveryFold(settings, scene),
                                               dir / "discovery", false, nullptr, callbacks, stop);
    if (stop.stop_requested() || !found.retrained) return std::nullopt;
    const DiscoveryFiles files{dir / "discovery"};
    CountModels m{loadModel(files.skills()), {loadModel(files.selected()), found.skills, {}}, {}};
    const bool wantUnsupervised = std::find(settings.modes.begin(), settings.modes.end(),
                                            SkillModelMode::Unsupervised) != settings.modes.end();
    if (wantUnsupervised && settings.unsupervisedTimeFeatures > 0) {
        say("n=" + std::to_string(n) + ": training the unsupervised model with " +
            std::to_string(settings.unsupervisedTimeFeatures) + " time features");
        m.unsupervised = trainUnsupervised(settings, scene, dataset, stop);
        if (!m.unsupervised) return std::nullopt;
    }
    const auto labelAll = [&](LabeledModel& labeled, const std::string& what) {
        std::string note = "n=" + std::to_string(n) + " " + what + ":";
        labeled.labels =
            labelSkills(scene, labeled.model, labeled.skills, settings.step.latent, note);
        say(note);
        report.notes.push_back(note);
    };
    labelAll(m.discovered, "labels");
    if (m.unsupervised) labelAll(*m.unsupervised, "unsupervised model labels");
    return m;
}

// Every mode and task of one count: a cell each, logged as it finishes. False when stopped.
bool runCells(const Context& context, const LowLevelEvalSettings& settings, int n,
              const CountModels& m, const std::function<void(const std::string&)>& say,
              LowLevelEvalReport& report, std::stop_token stop) {
    const LabeledModel& plain = m.unsupervised ? *m.unsupervised : m.discovered;
    for (SkillModelMode mode : settings.modes) {
        const TrialSkills lib = mode == SkillModelMode::Unsupervised
                                    ? library(plain.model, plain.labels, &plain.skills)
                                    : library(m.retrained, m.discovered.labels, nullptr);
        for (LowLevelTask task : lowLevelTasks()) {
            LowLevelCell cell;
            cell.demosPerSkill = n;
            cell.mode = mode;
            cell.task = task;
            runTrials(context, lib, cell, settings.trials, settings.seed, stop);
            char line[160];
            std::snprintf(line, sizeof line, "n=%d %s %s: %d/%d, mean residual %.2f cm", n,
                          skillModelModeName(mode), lowLevelTaskName(task), cell.successes,
                          cell.trials, 100.0 * cell.meanResidual());
            say(line);
            for (const std::string& f : cell.failures) say("  " + f);
            report.cells.push_back(std::move(cell));
            if (stop.stop_requested()) return false;
        }
    }
    return true;
}

}  // namespace

LowLevelEvalReport runLowLevelEval(const LowLevelEvalSettings& settings, const LowLevelLog& log,
                                   std::stop_token stop) {
    checkSettings(settings);
    const KitchenScene scene = loadDefaultScene();
    const RobotModel robot = loadUrdf(defaultRobotPath());
    const KinematicChain chain(robot, robot.root, defaultTipLink(robot));
    CollisionWorld world(scene);
    const ArmCollision arm(chain, scene);
    const Context context{scene,        world, chain, arm, sceneHomePosture(chain, scene, arm),
                          settings.step};
    const std::function<void(const std::string&)> say = [&](const std::string& line) {
        if (log) log(line);
    };
    LowLevelEvalReport report;
    for (int n : settings.demosPerSkill) {
        const std::optional<CountModels> models =
            prepareModels(settings, scene, n, say, report, stop);
        if (!models || !runCells(context, settings, n, *models, say, report, stop)) {
            report.stopped = true;
            return report;
        }
    }
    return report;
}

std::string formatLowLevelTable(const LowLevelEvalReport& report) {
    std::vector<int> ns;
    std::vector<SkillModelMode> modes;
    for (const LowLevelCell& c : report.cells) {
        if (std::find(ns.begin(), ns.end(), c.demosPerSkill) == ns.end())
            ns.push_back(c.demosPerSkill);
        if (std::find(modes.begin(), modes.end(), c.mode) == modes.end()) modes.push_back(c.mode);
    }
    const auto find = [&](int n, SkillModelMode m, LowLevelTask t) -> const LowLevelCell* {
        for (const LowLevelCell& c : report.cells)
            if (c.demosPerSkill == n && c.mode == m && c.task == t) return &c;
        return nullptr;
    };
    std::string out;
    char buf[64];
    for (SkillModelMode m : modes) {
        std::snprintf(buf, sizeof buf, "%-22s", skillModelModeName(m));
        out += buf;
        for (int n : ns) {
            std::snprintf(buf, sizeof buf, "%8s", ("n=" + std::to_string(n)).c_str());
            out += buf;
        }
        out += '\n';
        for (LowLevelTask t : lowLevelTasks()) {
            std::snprintf(buf, sizeof buf, "  %-20s", lowLevelTaskName(t));
            out += buf;
            for (int n : ns) {
                const LowLevelCell* c = find(n, m, t);
                if (c) {
                    std::snprintf(buf, sizeof buf, "%7.0f%%", 100.0 * c->successRate());
                } else {
                    std::snprintf(buf, sizeof buf, "%8s", "-");
                }
                out += buf;
            }
            out += '\n';
        }
        out += "  mean residual (cm)  ";
        for (int n : ns) {
            double sum = 0;
            int plans = 0;
            for (LowLevelTask t : lowLevelTasks()) {
                if (const LowLevelCell* c = find(n, m, t)) {
                    sum += c->residualSum;
                    plans += c->plans;
                }
            }
            std::snprintf(buf, sizeof buf, "%8.2f", plans > 0 ? 100.0 * sum / plans : 0.0);
            out += buf;
        }
        out += '\n';
    }
    return out;
}

}  // namespace sb
