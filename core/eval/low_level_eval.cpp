// The low-level evaluation: demos -> discovery -> offline labels -> random trials, each step
// latent-planned, solved by IK on the UR10 and executed in the kitchen.
#include "core/eval/low_level_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// Trial positions keep this much room between an object's footprint and its region's sides,
// so that the open fingers fit beside it.
constexpr double kSideRoom = 0.05;
constexpr int kFailuresKept = 5;

struct Step {
    SkillSpec skill;
    int object = -1;
    Eigen::Vector3d tcp;  // world: where the tool point must be at the contact time
};

struct Trial {
    WorldState start;
    std::vector<Step> steps;
};

// The skills one mode plans with: a model and the latent each labeled skill starts from.
struct TrialSkills {
    const VqCnmp* model = nullptr;
    std::vector<std::pair<SkillSpec, Eigen::VectorXd>> starts;
};

struct Context {
    const KitchenScene& scene;
    CollisionWorld& world;
    const KinematicChain& chain;
    const ExecutorOptions& step;
};

std::vector<int> regionsWhere(const KitchenScene& scene, bool (*keep)(const Region&)) {
    std::vector<int> out;
    for (std::size_t r = 0; r < scene.regions.size(); ++r)
        if (keep(scene.regions[r])) out.push_back(int(r));
    return out;
}

std::vector<int> objectsWhere(const KitchenScene& scene, bool (*keep)(const SceneObject&)) {
    std::vector<int> out;
    for (std::size_t o = 0; o < scene.objects.size(); ++o)
        if (keep(scene.objects[o])) out.push_back(int(o));
    return out;
}

int pickOne(Rng& rng, const std::vector<int>& from) { return from[rng.belowInt(int(from.size()))]; }

// A base position for `object` inside the region's whole area (not only its demo area).
Eigen::Vector2d sampleXy(Rng& rng, const KitchenScene& scene, int region, int object) {
    const Region& r = scene.regions[region];
    const double room = scene.objects[object].footprintRadius() + kSideRoom;
    const Eigen::Vector2d half = (0.5 * r.size.array() - room).max(0.0).matrix();
    return {r.center.x() + rng.uniform(-1, 1) * half.x(),
            r.center.y() + rng.uniform(-1, 1) * half.y()};
}

void clearRegion(const KitchenScene& scene, WorldState& s, int region) {
    for (std::size_t o = 0; o < s.objects.size(); ++o)
        if (regionOf(scene, s, int(o)) == region) s.objects[o].status = ObjectStatus::Absent;
}

// Stands the object upright at xy on the region's support; returns its grasp point.
Eigen::Vector3d standAt(const KitchenScene& scene, WorldState& s, int object, int region,
                        const Eigen::Vector2d& xy) {
    ObjectState& o = s.objects[object];
    o.status = ObjectStatus::Placed;
    o.pose = Pose();
    o.pose.position = Eigen::Vector3d(xy.x(), xy.y(), scene.regions[region].support);
    return o.pose.position + scene.objects[object].grasp;
}

void holdAtHome(const KitchenScene& scene, WorldState& s, int object) {
    s.held = object;
    s.heldOffset = canonicalHeldOffset(scene, object);
    s.objects[object].status = ObjectStatus::Held;
    s.objects[object].pose =
        Pose::fromIsometry(scene.robot.home.isometry() * s.heldOffset.isometry());
}

Step placeStep(const KitchenScene& scene, int object, int region, const Eigen::Vector2d& xy) {
    const Region& r = scene.regions[region];
    return {{SkillAction::Place, region},
            object,
            Eigen::Vector3d(xy.x(), xy.y(), releaseBottom(scene, r)) + scene.objects[object].grasp};
}

// The tool point while pouring with the object's mouth over xy, as the demonstrator holds it.
Step pourStep(const KitchenScene& scene, int object, const Eigen::Vector2d& xy) {
    const SceneObject& obj = scene.objects[object];
    const Eigen::AngleAxisd tilt(kPourDegreesMean * M_PI / 180.0,
                                 scene.robot.home.orientation * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d mouth = tilt * Eigen::Vector3d(0, 0, obj.shape.height() - obj.grasp.z());
    Eigen::Vector3d tcp =
        Eigen::Vector3d(xy.x(), xy.y(), releaseBottom(scene, scene.regions[scene.potRegion()])) +
        obj.grasp;
    tcp.head<2>() -= mouth.head<2>();
    tcp.z() += 0.01;
    return {{SkillAction::Pour, scene.potRegion()}, object, tcp};
}

// A pick from a random position of a random non-container region, in a world where that region
// holds only the object.
Step pickFromAnywhere(Rng& rng, const KitchenScene& scene, WorldState& s, int object) {
    const int region =
        pickOne(rng, regionsWhere(scene, [](const Region& r) { return !r.container; }));
    clearRegion(scene, s, region);
    const Eigen::Vector3d grasp =
        standAt(scene, s, object, region, sampleXy(rng, scene, region, object));
    return {{SkillAction::Pick, region}, object, grasp};
}

Trial makeTrial(const KitchenScene& scene, LowLevelTask task, Rng& rng, int index) {
    Trial t;
    t.start = initialState(scene);
    const std::vector<int> all = objectsWhere(scene, [](const SceneObject&) { return true; });
    switch (task) {
        case LowLevelTask::PickUp:
            t.steps.push_back(pickFromAnywhere(rng, scene, t.start, pickOne(rng, all)));
            break;
        case LowLevelTask::Place: {
            const int region =
                pickOne(rng, regionsWhere(scene, [](const Region& r) { return !r.container; }));
            const int object = pickOne(rng, all);
            clearRegion(scene, t.start, region);
            holdAtHome(scene, t.start, object);
            t.steps.push_back(
                placeStep(scene, object, region, sampleXy(rng, scene, region, object)));
            break;
        }
        case LowLevelTask::Retrieve: {
            // The back object of a cupboard, behind another one: move the front one onto a
            // counter first.
            const int cupboard = pickOne(rng, regionsWhere(scene, [](const Region& r) {
                                             return r.approach == Approach::Front;
                                         }));
            const int counter = pickOne(rng, regionsWhere(scene, [](const Region& r) {
                                            return !r.container && r.approach == Approach::Above;
                                        }));
            const int back = pickOne(rng, all);
            std::vector<int> others = all;
            others.erase(std::find(others.begin(), others.end(), back));
            const int front = pickOne(rng, others);
            const Region& r = scene.regions[cupboard];
            clearRegion(scene, t.start, cupboard);
            clearRegion(scene, t.start, counter);
            const Eigen::Vector2d side(-r.inward.y(), r.inward.x());
            const double shift = rng.uniform(-0.02, 0.02);
            const Eigen::Vector2d backXy =
                r.slotPositions.at("back") + shift * side + rng.uniform(-0.01, 0.01) * r.inward;
            const Eigen::Vector2d frontXy =
                r.slotPositions.at("front") + shift * side + rng.uniform(-0.01, 0.01) * r.inward;
            const Eigen::Vector3d backGrasp = standAt(scene, t.start, back, cupboard, backXy);
            const Eigen::Vector3d frontGrasp = standAt(scene, t.start, front, cupboard, frontXy);
            t.steps.push_back({{SkillAction::Pick, cupboard}, front, frontGrasp});
            t.steps.push_back(
                placeStep(scene, front, counter, sampleXy(rng, scene, counter, front)));
            t.steps.push_back({{SkillAction::Pick, cupboard}, back, backGrasp});
            break;
        }
        case LowLevelTask::Cook: {
            // Alternately an ingredient into the pot and a pourable poured into it.
            const bool pour = index % 2 == 1;
            const std::vector<int> objects =
                pour ? objectsWhere(scene, [](const SceneObject& o) { return o.has("pourable"); })
                     : objectsWhere(scene, [](const SceneObject& o) {
                           return o.has("ingredient") && !o.has("pourable");
                       });
            const int object = pickOne(rng, objects);
            t.steps.push_back(pickFromAnywhere(rng, scene, t.start, object));
            const int pot = scene.potRegion();
            const Eigen::Vector2d xy = sampleXy(rng, scene, pot, object);
            t.steps.push_back(pour ? pourStep(scene, object, xy)
                                   : placeStep(scene, object, pot, xy));
            break;
        }
    }
    return t;
}

struct StepOutcome {
    std::string failure;  // empty: the step did what it should
    WorldState after;
    std::optional<double> residual;
};

StepOutcome runStep(const Context& c, const TrialSkills& skills, const WorldState& start,
                    const Step& step) {
    StepOutcome out;
    const std::string label = skillLabel(c.scene, step.skill);
    const auto it = std::find_if(skills.starts.begin(), skills.starts.end(),
                                 [&](const auto& s) { return s.first == step.skill; });
    if (it == skills.starts.end()) {
        out.failure = "no skill is labeled " + label;
        return out;
    }
    const Eigen::Vector3d target = c.scene.baseToWorld().inverse() * step.tcp;
    const StepResult r = checkedStep(c.scene, c.world, c.chain, *skills.model, it->second,
                                     {step.skill, step.object}, target, start, c.step);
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
        for (const Step& step : trial.steps) {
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
    callbacks.finished = [&](int run, const RunResult&, const VqCnmp& model) {
        models[std::size_t(run)] = model;  // each worker writes only its own run's slot
    };
    const std::vector<RunResult> runs = runFold(dataset, fold, {}, callbacks, stop);
    if (stop.stop_requested()) return std::nullopt;
    const Selection chosen = selectRun(runs, fold.sizes[0], SelectionRule::Consensus);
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

LowLevelEvalReport runLowLevelEval(const LowLevelEvalSettings& settings, const LowLevelLog& log,
                                   std::stop_token stop) {
    if (settings.workDir.empty()) throw std::invalid_argument("the evaluation needs a work folder");
    if (settings.demosPerSkill.empty() || settings.modes.empty() || settings.trials < 1)
        throw std::invalid_argument("the evaluation needs demos per skill, modes and trials >= 1");
    for (int n : settings.demosPerSkill)
        if (n < 1) throw std::invalid_argument("demos per skill must be >= 1");
    const KitchenScene scene = loadDefaultScene();
    const RobotModel robot = loadUrdf(defaultRobotPath());
    const KinematicChain chain(robot, robot.root, defaultTipLink(robot));
    CollisionWorld world(scene);
    const Context context{scene, world, chain, settings.step};
    const auto say = [&](const std::string& line) {
        if (log) log(line);
    };

    LowLevelEvalReport report;
    for (int n : settings.demosPerSkill) {
        const std::filesystem::path dir = settings.workDir / ("n" + std::to_string(n));
        std::filesystem::remove_all(dir);
        say("n=" + std::to_string(n) + ": discovering from " + std::to_string(n) +
            " demos per skill");
        writeKitchenDataset(dir / "data", n, settings.seed);
        const Dataset dataset = importDataset(dir / "data").dataset;
        DiscoveryCallbacks callbacks;
        callbacks.log = say;
        const DiscoveryReport found =
            runDiscovery(dataset, discoveryFold(settings, scene), dir / "discovery", false, nullptr,
                         callbacks, stop);
        if (stop.stop_requested() || !found.retrained) {
            report.stopped = true;
            return report;
        }
        const DiscoveryFiles files{dir / "discovery"};
        const VqCnmp retrained = loadModel(files.skills());
        LabeledModel discovered{loadModel(files.selected()), found.skills, {}};
        std::optional<LabeledModel> unsupervised;
        const bool wantUnsupervised =
            std::find(settings.modes.begin(), settings.modes.end(), SkillModelMode::Unsupervised) !=
            settings.modes.end();
        if (wantUnsupervised && settings.unsupervisedTimeFeatures > 0) {
            say("n=" + std::to_string(n) + ": training the unsupervised model with " +
                std::to_string(settings.unsupervisedTimeFeatures) + " time features");
            unsupervised = trainUnsupervised(settings, scene, dataset, stop);
            if (!unsupervised) {
                report.stopped = true;
                return report;
            }
        }
        const auto labelAll = [&](LabeledModel& m, const std::string& what) {
            std::string note = "n=" + std::to_string(n) + " " + what + ":";
            m.labels = labelSkills(scene, m.model, m.skills, settings.step.latent, note);
            say(note);
            report.notes.push_back(note);
        };
        labelAll(discovered, "labels");
        if (unsupervised) labelAll(*unsupervised, "unsupervised model labels");
        const LabeledModel& plain = unsupervised ? *unsupervised : discovered;
        for (SkillModelMode mode : settings.modes) {
            const TrialSkills lib = mode == SkillModelMode::Unsupervised
                                        ? library(plain.model, plain.labels, &plain.skills)
                                        : library(retrained, discovered.labels, nullptr);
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
                if (stop.stop_requested()) {
                    report.stopped = true;
                    return report;
                }
            }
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
