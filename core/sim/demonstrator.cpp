// Scripted demonstrations: keyframes per skill, minimum-jerk motion, seeded variation.
#include "core/sim/demonstrator.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/sim/motion.h"
#include "core/util/rng.h"

namespace sb {
namespace {

constexpr double kAboveClearance = 0.15;  // m above the grasp/release point for top approaches
constexpr double kFrontClearance = 0.03;  // m between fingertips and the cupboard opening
constexpr double kReleaseHeight = 0.02;   // m an object is let go above its support
constexpr double kPotClearance = 0.03;    // m between a held object's bottom and the pot rim
constexpr double kPourDegreesMin = 100.0;
constexpr double kPourDegreesMax = 115.0;
static_assert(kPourDegreesMean == 0.5 * (kPourDegreesMin + kPourDegreesMax));

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finalizer
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

std::uint64_t hashText(const std::string& s) {  // FNV-1a, fixed across platforms
    std::uint64_t h = 1469598103934665603ULL;
    for (const unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
    return h;
}

Eigen::Vector2d sampleArea(const Region& r, Rng& rng) {
    return {r.demoCenter.x() + rng.uniform(-0.5, 0.5) * r.demoSize.x(),
            r.demoCenter.y() + rng.uniform(-0.5, 0.5) * r.demoSize.y()};
}

double potRim(const KitchenScene& scene, const Region& pot) {
    const Fixture& f = scene.fixtures[scene.findFixture(pot.fixture)];
    return f.pose.position.z() + 0.5 * f.shape.height();
}

// Objects of the scene that a demo of this skill may handle.
std::vector<int> candidates(const KitchenScene& scene, const SkillSpec& skill) {
    std::vector<int> out;
    const bool intoPot =
        skill.action == SkillAction::Place && scene.regions[skill.region].container;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        if (skill.action == SkillAction::Pour && !o.has("pourable")) continue;
        if (intoPot && (!o.has("ingredient") || o.has("pourable"))) continue;
        out.push_back(static_cast<int>(i));
    }
    if (out.empty() && intoPot) {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) out.push_back(static_cast<int>(i));
    }
    return out;
}

// The scene's initial world without the objects standing in `region`, so the demo has room.
WorldState clearedWorld(const KitchenScene& scene, int region) {
    WorldState s = initialState(scene);
    for (const Placement& p : scene.initial) {
        if (p.region == region) s.objects[p.object].status = ObjectStatus::Absent;
    }
    return s;
}

// Where the tool point waits in front of a cupboard, level with `p`.
Eigen::Vector3d frontOf(const KitchenScene& scene, const Region& r, const Eigen::Vector3d& p) {
    const Eigen::Vector2d d = r.inward;
    const double halfDepth = 0.5 * (std::abs(d.x()) * r.size.x() + std::abs(d.y()) * r.size.y());
    const double opening = r.center.dot(d) - halfDepth;
    const double back =
        p.head<2>().dot(d) - opening + 0.5 * scene.gripper.finger.z() + kFrontClearance;
    return p - back * Eigen::Vector3d(d.x(), d.y(), 0.0);
}

struct KeyList {
    std::vector<MotionKey> keys;
    Eigen::Quaterniond q;

    void add(const Eigen::Vector3d& p, double gripper, double duration) {
        keys.push_back({p, q, gripper, duration});
    }
};

// Home, to a point near the target, to the target, gripper change, away, home.
std::vector<MotionKey> reachMotion(const KitchenScene& scene, const Region& r,
                                   const Eigen::Vector3d& tcp, bool pick) {
    KeyList k;
    k.q = scene.robot.home.orientation;
    const Eigen::Vector3d home = scene.robot.home.position;
    const double g0 = pick ? 1.0 : 0.0, g1 = pick ? 0.0 : 1.0;
    const Eigen::Vector3d lift(0.0, 0.0, pick ? kReleaseHeight : 0.0);
    k.add(home, g0, 0.0);
    if (r.approach == Approach::Front) {
        const Eigen::Vector3d front = frontOf(scene, r, tcp);
        k.add(front, g0, 3.0);
        k.add(tcp, g0, 1.5);
        k.add(tcp, g1, 0.8);
        k.add(tcp + lift, g1, 0.5);
        k.add(front + lift, g1, 1.5);
        k.add(home, g1, 2.65);
    } else {
        const double up = r.container ? 0.08 : kAboveClearance;
        const Eigen::Vector3d above = tcp + Eigen::Vector3d(0.0, 0.0, up);
        k.add(above, g0, 3.0);
        k.add(tcp, g0, 1.5);
        k.add(tcp, g1, 0.8);
        k.add(above, g1, 1.5);
        k.add(home, g1, 3.15);
    }
    return k.keys;
}

// Home, to `tcp` (the upright object's grasp point over the pot), tilt about the approach axis,
// hold, back upright, home. The tool shifts so the object's mouth ends over the sampled point,
// and rises a little so the tilted object clears the rim.
std::vector<MotionKey> pourMotion(const KitchenScene& scene, const SceneObject& obj,
                                  Eigen::Vector3d tcp, double degrees) {
    const Eigen::Quaterniond home = scene.robot.home.orientation;
    const Eigen::AngleAxisd tilt(degrees * M_PI / 180.0, home * Eigen::Vector3d::UnitZ());
    const Eigen::Quaterniond tilted = Eigen::Quaterniond(tilt) * home;
    const Eigen::Vector3d mouth =
        tilt * Eigen::Vector3d(0.0, 0.0, obj.shape.height() - obj.grasp.z());
    tcp.head<2>() -= mouth.head<2>();
    tcp.z() += 0.01;
    const Eigen::Vector3d h = scene.robot.home.position;
    return {{h, home, 0.0, 0.0},     {tcp, home, 0.0, 3.5}, {tcp, tilted, 0.0, 1.5},
            {tcp, tilted, 0.0, 1.0}, {tcp, home, 0.0, 1.5}, {h, home, 0.0, 2.45}};
}

void addNoise(EeTrajectory& traj, double sigma, Rng& rng) {
    if (sigma <= 0.0) return;
    for (EeSample& s : traj.samples) {
        for (int a = 0; a < 3; ++a) s.position[a] += sigma * rng.normal();
    }
}

}  // namespace

double releaseBottom(const KitchenScene& scene, const Region& r) {
    return r.container ? potRim(scene, r) + kPotClearance : r.support + kReleaseHeight;
}

const char* actionName(SkillAction action) {
    switch (action) {
        case SkillAction::Pick:
            return "pick";
        case SkillAction::Place:
            return "place";
        case SkillAction::Pour:
            return "pour";
    }
    return "?";
}

std::string skillLabel(const KitchenScene& scene, const SkillSpec& skill) {
    return std::string(actionName(skill.action)) + "(" + scene.regions[skill.region].name + ")";
}

std::optional<SkillSpec> parseSkillLabel(const KitchenScene& scene, const std::string& label) {
    const std::size_t open = label.find('(');
    if (open == std::string::npos || label.empty() || label.back() != ')') return std::nullopt;
    auto trim = [](std::string s) {
        s.erase(0, s.find_first_not_of(' '));
        s.erase(s.find_last_not_of(' ') + 1);
        return s;
    };
    const std::string action = trim(label.substr(0, open));
    const std::string region = trim(label.substr(open + 1, label.size() - open - 2));
    SkillSpec spec;
    spec.region = scene.findRegion(region);
    if (spec.region < 0) return std::nullopt;
    const bool container = scene.regions[spec.region].container;
    if (action == "pick" && !container) {
        spec.action = SkillAction::Pick;
    } else if (action == "place") {
        spec.action = SkillAction::Place;
    } else if (action == "pour" && container) {
        spec.action = SkillAction::Pour;
    } else {
        return std::nullopt;
    }
    return spec;
}

std::vector<SkillSpec> kitchenSkills(const KitchenScene& scene) {
    std::vector<SkillSpec> out;
    for (SkillAction a : {SkillAction::Pick, SkillAction::Place}) {
        for (std::size_t r = 0; r < scene.regions.size(); ++r) {
            if (!scene.regions[r].container) out.push_back({a, static_cast<int>(r)});
        }
    }
    const int pot = scene.potRegion();
    if (pot >= 0) {
        out.push_back({SkillAction::Pour, pot});
        out.push_back({SkillAction::Place, pot});
    }
    return out;
}

std::string skillList(const KitchenScene& scene) {
    std::string out;
    for (const SkillSpec& s : kitchenSkills(scene))
        out += (out.empty() ? "" : ", ") + skillLabel(scene, s);
    return out;
}

std::vector<Fact> skillEffect(const KitchenScene& scene, const SkillSpec& skill, int object) {
    const int pot = scene.potRegion();
    switch (skill.action) {
        case SkillAction::Pick:
            return {{Predicate::Holding, object, -1}};
        case SkillAction::Pour:
            return {{Predicate::Holding, object, -1}, {Predicate::Poured, object, pot}};
        case SkillAction::Place:
            if (skill.region == pot) {
                return {{Predicate::In, object, pot}, {Predicate::HandEmpty, -1, -1}};
            }
            return {{Predicate::At, object, skill.region}, {Predicate::HandEmpty, -1, -1}};
    }
    return {};
}

std::vector<std::string> missingEffect(const KitchenScene& scene, const SkillSpec& skill,
                                       const WorldState& before, const WorldState& after) {
    const int object = skill.action == SkillAction::Pick ? after.held : before.held;
    if (object < 0) {
        return {skill.action == SkillAction::Pick ? "holding(an object)"
                                                  : "holding(an object) at the start"};
    }
    const SymbolicState state = symbolicState(scene, after);
    std::vector<std::string> missing;
    for (const Fact& f : skillEffect(scene, skill, object)) {
        if (!state.holds(f)) missing.push_back(factText(scene, f));
    }
    return missing;
}

void requireEffect(const KitchenScene& scene, const SkillSpec& skill, ExecutionTrace& trace) {
    if (!trace.success) return;
    const std::vector<std::string> missing = missingEffect(scene, skill, trace.before, trace.after);
    if (missing.empty()) return;
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    trace.success = false;
    trace.failure = "the end: " + skillLabel(scene, skill) + " did not happen: " + list +
                    (missing.size() == 1 ? " does not hold" : " do not hold");
}

GeneratedDemo generateDemo(const KitchenScene& scene, const SkillSpec& skill, std::uint64_t seed,
                           const DemoOptions& options) {
    if (skill.region < 0 || skill.region >= static_cast<int>(scene.regions.size()) ||
        !parseSkillLabel(scene, skillLabel(scene, skill))) {
        throw Error("the scene has no such skill");
    }
    Rng rng(seed);
    const Region& r = scene.regions[skill.region];
    const std::vector<int> objects = candidates(scene, skill);
    if (objects.empty()) throw Error("no object can be used for this skill");
    GeneratedDemo demo;
    demo.skill = skill;
    demo.label = skillLabel(scene, skill);
    demo.object = objects[rng.belowInt(static_cast<int>(objects.size()))];
    const SceneObject& obj = scene.objects[demo.object];
    demo.start = clearedWorld(scene, skill.region);
    std::vector<MotionKey> keys;
    const Eigen::Vector2d xy = sampleArea(r, rng);
    if (skill.action == SkillAction::Pick) {
        ObjectState& o = demo.start.objects[demo.object];
        o.status = ObjectStatus::Placed;
        o.pose = Pose();
        o.pose.position = Eigen::Vector3d(xy.x(), xy.y(), r.support);
        demo.target = o.pose.position + obj.grasp;
        keys = reachMotion(scene, r, demo.target, true);
    } else {
        holdAtHome(scene, demo.start, demo.object);
        demo.target = Eigen::Vector3d(xy.x(), xy.y(), releaseBottom(scene, r));
        Eigen::Vector3d tcp = demo.target + obj.grasp;
        if (skill.action == SkillAction::Place) {
            keys = reachMotion(scene, r, tcp, false);
        } else {
            keys = pourMotion(scene, obj, tcp, rng.uniform(kPourDegreesMin, kPourDegreesMax));
        }
    }
    demo.trajectory = sampleMotion(keys, options.samples, options.rate);
    const Eigen::Isometry3d worldToBase = scene.baseToWorld().inverse();
    const Eigen::Quaterniond baseRot(worldToBase.linear());
    for (EeSample& s : demo.trajectory.samples) {
        s.position = worldToBase * s.position;
        s.orientation = (baseRot * s.orientation).normalized();
    }
    addNoise(demo.trajectory, options.noise, rng);
    return demo;
}

std::vector<GeneratedDemo> generateDemos(const KitchenScene& scene,
                                         const std::vector<SkillSpec>& skills, int perSkill,
                                         std::uint64_t seed, const DemoOptions& options) {
    std::vector<GeneratedDemo> out;
    for (const SkillSpec& skill : skills) {
        const std::uint64_t base = mix(seed ^ hashText(skillLabel(scene, skill)));
        for (int k = 0; k < perSkill; ++k) {
            out.push_back(
                generateDemo(scene, skill, mix(base + static_cast<std::uint64_t>(k)), options));
        }
    }
    return out;
}

WorldState replayStart(const KitchenScene& scene, const EeTrajectory& trajectory) {
    const auto closed = [](const EeSample& e) { return e.gripper < 0.5; };
    if (trajectory.samples.empty() || !closed(trajectory.samples.front()))
        return initialState(scene);
    const auto opens =
        std::find_if_not(trajectory.samples.begin(), trajectory.samples.end(), closed);
    std::optional<SkillSpec> skill;
    if (opens != trajectory.samples.end()) {
        const Eigen::Vector3d p = scene.baseToWorld() * opens->position;
        for (std::size_t r = 0; r < scene.regions.size() && !skill; ++r) {
            if (scene.regions[r].containsXy(p.head<2>()))
                skill = SkillSpec{SkillAction::Place, static_cast<int>(r)};
        }
    } else {
        for (std::size_t r = 0; r < scene.regions.size() && !skill; ++r)
            skill = parseSkillLabel(scene, "pour(" + scene.regions[r].name + ")");
    }
    WorldState s = skill ? clearedWorld(scene, skill->region) : initialState(scene);
    std::vector<int> objects = skill ? candidates(scene, *skill) : std::vector<int>{};
    if (objects.empty() && !scene.objects.empty()) objects.push_back(0);
    if (objects.empty()) return s;
    // Of a place's candidates, the one whose grasp height puts its bottom at the release
    // height when the gripper opens: the object the demonstrator made the trajectory for.
    int held = objects.front();
    if (opens != trajectory.samples.end() && skill) {
        const double tcpZ = (scene.baseToWorld() * opens->position).z();
        const double bottom = releaseBottom(scene, scene.regions[skill->region]);
        const auto miss = [&](int o) {
            return std::abs(tcpZ - scene.objects[o].grasp.z() - bottom);
        };
        held = *std::min_element(objects.begin(), objects.end(),
                                 [&](int a, int b) { return miss(a) < miss(b); });
    }
    holdAtHome(scene, s, held);
    return s;
}

}  // namespace sb
