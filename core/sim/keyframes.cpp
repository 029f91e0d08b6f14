// Keyframes files, the motion through the keys and its run in the kitchen simulator.
#include "core/sim/keyframes.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/sim/demonstrator.h"
#include "core/sim/motion.h"
#include "core/util/diagnostic.h"
#include "core/util/json_fields.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

using nlohmann::json;

constexpr double kMaxDuration = 600.0;  // s; longer is a typo, not a demonstration

Eigen::Quaterniond orientationOf(const JsonFields& f, const KitchenScene& scene) {
    const Eigen::Quaterniond home = scene.robot.home.orientation;
    if (f.has("orientation") && f.has("rpy")) f.fail("rpy", "give orientation or rpy, not both");
    if (f.has("orientation")) {
        const std::vector<double> q = f.numbers("orientation", 4);
        const Eigen::Quaterniond o(q[3], q[0], q[1], q[2]);
        if (o.norm() < 1e-9) f.fail("orientation", "must not be zero");
        return o.normalized();
    }
    if (!f.has("rpy")) return home;
    // Roll, pitch, yaw in degrees about the gripper's own x, y and z axes at home.
    const std::vector<double> a = f.numbers("rpy", 3);
    const double k = M_PI / 180.0;
    return (home * Eigen::AngleAxisd(a[0] * k, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(a[1] * k, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(a[2] * k, Eigen::Vector3d::UnitZ()))
        .normalized();
}

double gripperOf(const JsonFields& f, double previous) {
    if (!f.has("gripper")) return previous;
    const json& g = f.at("gripper");
    if (g.is_string()) {
        if (g == "open") return 1.0;
        if (g == "closed") return 0.0;
        f.fail("gripper", "expected \"open\", \"closed\" or a number from 0 (closed) to 1 (open)");
    }
    const double v = f.number("gripper");
    if (v < 0.0 || v > 1.0) f.fail("gripper", "must be from 0 (closed) to 1 (open)");
    return v;
}

Keyframe readKey(const JsonFields& f, const KitchenScene& scene, const Keyframe* previous) {
    Keyframe k;
    k.time = f.number("time");
    if (!previous && k.time != 0.0) f.fail("time", "the first key is at 0 s");
    if (previous && !(k.time > previous->time)) {
        f.fail("time",
               "must be later than the key before (" + std::to_string(previous->time) + " s)");
    }
    if (k.time > kMaxDuration) f.fail("time", "longer than 600 s");
    if (f.has("object") && f.has("region")) f.fail("region", "give object or region, not both");
    if (f.has("object")) k.object = f.text("object");
    if (f.has("region")) k.region = f.text("region");
    const bool relative = !k.object.empty() || !k.region.empty();
    if (f.at("position").is_string()) {
        if (f.text("position") != "home" || relative) {
            f.fail("position", "expected [x, y, z] or \"home\" (with no object or region)");
        }
        k.position = scene.robot.home.position;
    } else {
        k.position = f.vec3("position");
    }
    k.orientation = orientationOf(f, scene);
    // The first key's gripper is open unless the scene starts with something held.
    const bool holding = initialState(scene).held >= 0;
    k.gripper = gripperOf(f, previous ? previous->gripper : (holding ? 0.0 : 1.0));
    return k;
}

std::string names(const auto& items) {
    std::string out;
    for (const auto& i : items) out += (out.empty() ? "" : ", ") + i.name;
    return out.empty() ? "none" : out;
}

json keyJson(const Keyframe& k) {
    const Eigen::Quaterniond& q = k.orientation;
    json j = {{"time", k.time},
              {"position", {k.position.x(), k.position.y(), k.position.z()}},
              {"orientation", {q.x(), q.y(), q.z(), q.w()}},
              {"gripper", k.gripper}};
    if (!k.object.empty()) j["object"] = k.object;
    if (!k.region.empty()) j["region"] = k.region;
    return j;
}

}  // namespace

AuthoredDemo parseKeyframes(std::string_view text, const std::filesystem::path& file,
                            const KitchenScene& scene) {
    const json doc = parseJson(text, file);
    const JsonFields root(doc, "", file);
    if (!doc.is_object()) root.fail("", "expected a JSON object");
    if (root.text("format") != "skillbench-keyframes") {
        root.fail("format", "expected \"skillbench-keyframes\"");
    }
    if (root.number("version") != 1) root.fail("version", "unsupported version (this reads 1)");
    AuthoredDemo demo;
    if (root.has("label")) demo.label = root.text("label");
    if (root.has("rate")) {
        demo.rate = root.positive("rate");
        if (demo.rate > 1000.0) root.fail("rate", "at most 1000 samples per second");
    }
    root.forEach("keys", [&](const JsonFields& f) {
        demo.keys.push_back(readKey(f, scene, demo.keys.empty() ? nullptr : &demo.keys.back()));
    });
    if (demo.keys.size() < 2) root.fail("keys", "needs two keys or more");
    checkKeyframes(demo, scene, file);
    return demo;
}

AuthoredDemo loadKeyframes(const std::filesystem::path& file, const KitchenScene& scene) {
    return parseKeyframes(readWholeFile(file), file, scene);
}

std::string keyframesJsonText(const AuthoredDemo& demo) {
    json keys = json::array();
    for (const Keyframe& k : demo.keys) keys.push_back(keyJson(k));
    std::string out = "{\n  \"format\": \"skillbench-keyframes\",\n  \"version\": 1,\n";
    if (!demo.label.empty()) out += "  \"label\": " + json(demo.label).dump() + ",\n";
    out += "  \"rate\": " + json(demo.rate).dump() + ",\n  \"keys\": [\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
        out += "    " + keys[i].dump() + (i + 1 < keys.size() ? ",\n" : "\n");
    }
    return out + "  ]\n}\n";
}

void checkKeyframes(const AuthoredDemo& demo, const KitchenScene& scene,
                    const std::filesystem::path& file) {
    const WorldState start = initialState(scene);
    for (std::size_t i = 0; i < demo.keys.size(); ++i) {
        const Keyframe& k = demo.keys[i];
        const std::string key = "keys[" + std::to_string(i) + "]";
        if (!k.object.empty()) {
            const int o = scene.findObject(k.object);
            if (o < 0) {
                failAt(file, 0, 0,
                       "unknown object '" + k.object + "' (the scene has: " + names(scene.objects) +
                           ")",
                       key + ".object");
            }
            if (start.objects[o].status == ObjectStatus::Held) {
                failAt(file, 0, 0,
                       "'" + k.object +
                           "' is held at the start; a key can follow only an object standing "
                           "in the kitchen",
                       key + ".object");
            }
        }
        if (!k.region.empty() && scene.findRegion(k.region) < 0) {
            failAt(
                file, 0, 0,
                "unknown region '" + k.region + "' (the scene has: " + names(scene.regions) + ")",
                key + ".region");
        }
    }
    if (!demo.label.empty() && !parseSkillLabel(scene, demo.label)) {
        failAt(file, 0, 0,
               "'" + demo.label + "' is no skill of this scene (known: " + skillList(scene) + ")",
               "label");
    }
}

Eigen::Isometry3d keyPose(const KitchenScene& scene, const WorldState& start, const Keyframe& key) {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    if (!key.object.empty()) {
        origin = start.objects[scene.findObject(key.object)].pose.position;
    } else if (!key.region.empty()) {
        const Region& r = scene.regions[scene.findRegion(key.region)];
        origin = Eigen::Vector3d(r.center.x(), r.center.y(), r.support);
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = key.orientation.toRotationMatrix();
    pose.translation() = origin + key.position;
    return pose;
}

EeTrajectory authoredTrajectory(const KitchenScene& scene, const WorldState& start,
                                const AuthoredDemo& demo) {
    std::vector<MotionKey> keys;
    const Eigen::Isometry3d worldToBase = scene.baseToWorld().inverse();
    for (std::size_t i = 0; i < demo.keys.size(); ++i) {
        const Keyframe& k = demo.keys[i];
        const Eigen::Isometry3d pose = worldToBase * keyPose(scene, start, k);
        keys.push_back({pose.translation(), Eigen::Quaterniond(pose.linear()).normalized(),
                        k.gripper, i == 0 ? 0.0 : k.time - demo.keys[i - 1].time});
    }
    const double duration = demo.keys.back().time;
    const int samples = static_cast<int>(std::lround(duration * demo.rate)) + 1;
    return sampleMotion(keys, std::max(samples, 2), demo.rate);
}

namespace {

constexpr double kRestSpeed = 0.01;     // m/s (plus 0.1 m per unit of gripper per second)
constexpr double kFollowRadius = 0.15;  // m from the grasped object's grasp point
constexpr double kStill = 1e-6;         // m/s: below this the tool stands still

// How fast the tool (and the gripper) moves around each sample, by central differences of the
// positions averaged over 2 * `half` + 1 samples.
std::vector<double> speeds(const EeTrajectory& t, std::size_t half) {
    const std::vector<EeSample>& s = t.samples;
    std::vector<Eigen::Vector3d> p(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const std::size_t a = i < half ? 0 : i - half, b = std::min(i + half, s.size() - 1);
        p[i] = Eigen::Vector3d::Zero();
        for (std::size_t k = a; k <= b; ++k) p[i] += s[k].position;
        p[i] /= static_cast<double>(b - a + 1);
    }
    std::vector<double> v(s.size(), 0.0);
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
        const double dt = std::max(s[i + 1].t - s[i - 1].t, 1e-9);
        const double turn = s[i + 1].orientation.angularDistance(s[i - 1].orientation);
        v[i] = ((p[i + 1] - p[i - 1]).norm() + 0.1 * turn +
                0.1 * std::abs(s[i + 1].gripper - s[i - 1].gripper)) /
               dt;
        if (v[i] < kStill) v[i] = 0.0;
    }
    return v;
}

// The samples where the motion rests, and the first and last samples. A rest is a local minimum
// of the speed below kRestSpeed, found on positions averaged over five samples (so a tremor of
// a millimetre is no motion) and then put on the slowest raw sample near it. A standstill gives
// its two ends, the samples just outside it (the differences smear a segment's end over one
// sample either side), so a pause keeps its length.
std::vector<std::size_t> restSamples(const EeTrajectory& t) {
    const std::vector<double> raw = speeds(t, 0), v = speeds(t, 2);
    const std::size_t n = raw.size();
    std::vector<std::size_t> out = {0};
    const auto add = [&out](std::size_t i) {
        if (i > out.back()) out.push_back(i);
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (raw[i] == 0.0) {
            const std::size_t first = i;
            while (i + 1 < n && raw[i + 1] == 0.0) ++i;
            add(first - 1);
            add(std::min(i + 1, n - 1));
            continue;
        }
        // A rest of the raw motion (a clean recording) or of the averaged one (a tremor).
        if (raw[i] < kRestSpeed && raw[i] <= raw[i - 1] && raw[i] <= raw[i + 1]) {
            add(i);
            continue;
        }
        if (v[i] >= kRestSpeed || v[i] > v[i - 1] || v[i] > v[i + 1]) continue;
        std::size_t slowest = i;
        for (std::size_t k = std::max<std::size_t>(i, 3) - 2; k <= std::min(i + 2, n - 2); ++k) {
            if (raw[k] < raw[slowest]) slowest = k;
        }
        add(slowest);
    }
    add(n - 1);
    return out;
}

}  // namespace

void followNearObject(const KitchenScene& scene, const WorldState& start, Keyframe& key, int only) {
    int best = -1;
    double nearest = kFollowRadius;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectState& o = start.objects[i];
        if (o.status != ObjectStatus::Placed || (only >= 0 && static_cast<int>(i) != only))
            continue;
        const double d = (o.pose.position + scene.objects[i].grasp - key.position).norm();
        if (d < nearest) {
            nearest = d;
            best = static_cast<int>(i);
        }
    }
    if (best < 0) return;
    key.object = scene.objects[static_cast<std::size_t>(best)].name;
    key.position -= start.objects[static_cast<std::size_t>(best)].pose.position;
}

AuthoredDemo keysFromDemonstration(const KitchenScene& scene, const EeTrajectory& trajectory,
                                   const std::string& label) {
    if (trajectory.size() < 2) throw Error("a demonstration needs two samples or more");
    const WorldState start = initialState(scene);
    const ExecutionTrace trace = execute(scene, start, trajectory);
    int grasped = -1;
    for (const ExecutionEvent& e : trace.events) {
        if (e.kind == EventKind::Grasp && grasped < 0) grasped = e.object;
    }
    AuthoredDemo demo;
    demo.label = label;
    const Eigen::Isometry3d baseToWorld = scene.baseToWorld();
    const double t0 = trajectory.samples.front().t;
    const std::vector<std::size_t> rests = restSamples(trajectory);
    demo.rate = (trajectory.size() - 1) / std::max(trajectory.samples.back().t - t0, 1e-9);
    for (const std::size_t i : rests) {
        const EeSample& s = trajectory.samples[i];
        Keyframe k;
        k.time = s.t - t0;
        k.position = baseToWorld * s.position;
        k.orientation = (Eigen::Quaterniond(baseToWorld.linear()) * s.orientation).normalized();
        k.gripper = s.gripper;
        // Only the object it grasps: the others stay where they are in a variation.
        if (grasped >= 0) followNearObject(scene, start, k, grasped);
        demo.keys.push_back(k);
    }
    return demo;
}

AuthoredRun runAuthored(const KitchenScene& scene, CollisionWorld& world,
                        const AuthoredDemo& demo) {
    AuthoredRun run;
    const WorldState start = initialState(scene);
    run.trajectory = authoredTrajectory(scene, start, demo);
    run.trace = execute(scene, world, start, run.trajectory);
    if (!demo.label.empty()) requireEffect(scene, *parseSkillLabel(scene, demo.label), run.trace);
    return run;
}

}  // namespace sb
