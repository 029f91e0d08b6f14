// The offline labeler: gripper events located in the scene's regions, checked by execution.
#include "core/sim/offline_labeler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/sim/demonstrator.h"
#include "core/sim/execution.h"
#include "core/util/number_text.h"

namespace sb {
namespace {

// Hysteresis around execution's 0.5, so a decoded gripper hovering at the threshold makes one
// event, not several.
constexpr double kStartsClosedBelow = 0.5;
constexpr double kClosesBelow = 0.4;
constexpr double kOpensAbove = 0.6;
constexpr double kPourTiltDegrees = 60.0;
constexpr double kRegionMargin = 0.03;  // m outside a region that still counts as its edge
constexpr double kFarScale = 0.05;      // m over which a nearest-region guess loses a factor e
constexpr double kLiftMin = 0.03;       // m the tool must rise after closing to carry something
// Evidence factors, multiplied into the confidence.
constexpr double kConflict = 0.6;       // another gripper event that contradicts the action
constexpr double kNotLifted = 0.7;      // a pick that never rises
constexpr double kReplayMissed = 0.85;  // the replay does not show the action there
constexpr double kReplayFailed = 0.85;  // the replay ends in a collision or a fall

struct WorldSample {
    double t = 0.0;
    Eigen::Vector3d p;   // tool point, world frame
    Eigen::Vector3d up;  // axis of a held object, upright at the home orientation
    double tilt = 0.0;   // degrees of `up` from vertical
    double gripper = 1.0;
};

std::vector<WorldSample> worldSamples(const KitchenScene& scene, const EeTrajectory& trajectory) {
    const Eigen::Isometry3d toWorld = scene.baseToWorld();
    const Eigen::Quaterniond baseRot(toWorld.linear());
    // The demonstrator's objects hang upright from the tool at home (canonicalHeldOffset), so
    // the object turns with the tool's rotation away from home.
    const Eigen::Quaterniond fromHome = scene.robot.home.orientation.normalized().conjugate();
    std::vector<WorldSample> out;
    for (const EeSample& s : trajectory.samples) {
        WorldSample w;
        w.t = s.t;
        w.p = toWorld * s.position;
        w.up = (baseRot * s.orientation.normalized() * fromHome) * Eigen::Vector3d::UnitZ();
        w.tilt = std::acos(std::clamp(w.up.z(), -1.0, 1.0)) * 180.0 / M_PI;
        w.gripper = s.gripper;
        out.push_back(w);
    }
    return out;
}

struct GripperEvents {
    bool startsClosed = false;
    std::vector<int> changes;  // samples where the gripper closes or opens, alternating
    int tilt = -1;             // the sample of largest tilt while closed
};

GripperEvents gripperEvents(const std::vector<WorldSample>& s) {
    GripperEvents e;
    e.startsClosed = s.front().gripper < kStartsClosedBelow;
    bool closed = e.startsClosed;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (i > 0 && (closed ? s[i].gripper > kOpensAbove : s[i].gripper < kClosesBelow)) {
            closed = !closed;
            e.changes.push_back(static_cast<int>(i));
        }
        if (closed && (e.tilt < 0 || s[i].tilt > s[e.tilt].tilt)) e.tilt = static_cast<int>(i);
    }
    return e;
}

bool allows(const Region& r, const std::string& action) {
    if (action == "pick") return !r.container;
    if (action == "pour") return r.container;
    return true;
}

struct RegionMatch {
    int region = -1;
    double outside = 0.0;  // m from the region's rectangle, 0 inside
    double score = 0.0;
    std::string where;  // "in left of stove", "2 cm outside pot", ...
};

std::string centimetres(double m) { return numberText("%.0f cm", 100.0 * m); }

// The region for an event at `xy`: the one containing it, else the nearest, which the action
// can use. Inside, the score falls from 1 at the centre to 0.8 at the edge.
RegionMatch locate(const KitchenScene& scene, const Eigen::Vector2d& xy,
                   const std::string& action) {
    RegionMatch best;
    double bestCentre = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < scene.regions.size(); ++i) {
        const Region& r = scene.regions[i];
        if (!allows(r, action)) continue;
        const Eigen::Vector2d d = (xy - r.center).cwiseAbs();
        const double outside = (d - 0.5 * r.size).cwiseMax(0.0).norm();
        const double centre = d.norm();
        if (best.region < 0 || outside < best.outside ||
            (outside == best.outside && centre < bestCentre)) {
            best.region = static_cast<int>(i);
            best.outside = outside;
            bestCentre = centre;
        }
    }
    if (best.region < 0) return best;
    const Region& r = scene.regions[best.region];
    if (r.containsXy(xy)) {
        const Eigen::Vector2d d = (xy - r.center).cwiseAbs().cwiseQuotient(0.5 * r.size);
        best.score = 1.0 - 0.2 * d.maxCoeff();
        best.where = "in " + r.name;
    } else if (r.containsXy(xy, -kRegionMargin)) {
        best.score = 0.7;
        best.where = centimetres(best.outside) + " outside " + r.name;
    } else {
        best.score = 0.6 * std::exp(-(best.outside - kRegionMargin) / kFarScale);
        best.where = "nearest to " + r.name + " (" + centimetres(best.outside) + " outside it)";
    }
    return best;
}

struct ReplayCheck {
    double factor = 1.0;
    std::string object;  // what the replay handled, when it shows the action at the region
    std::string note;    // why the factor is below 1
};

// replayStart() holds the object a place or a pour needs, but for a pick it is the initial
// world, whose objects stand at their slots rather than where this trajectory closes. So for a
// pick the region is cleared as the demonstrator clears it, and the object whose grasp point
// fits the closing height stands under the tool: the replay then tests the approach, the grasp
// height and the lift, not the initial layout.
WorldState replayWorld(const KitchenScene& scene, const EeTrajectory& trajectory,
                       const std::string& action, int region, const Eigen::Vector3d& tcp) {
    WorldState start = replayStart(scene, trajectory);
    if (action != "pick" || scene.objects.empty()) return start;
    const Region& r = scene.regions[region];
    for (const Placement& p : scene.initial) {
        if (p.region == region) start.objects[p.object].status = ObjectStatus::Absent;
    }
    const auto miss = [&](const SceneObject& o) {
        return std::abs(tcp.z() - r.support - o.grasp.z());
    };
    const auto best = std::min_element(
        scene.objects.begin(), scene.objects.end(),
        [&](const SceneObject& a, const SceneObject& b) { return miss(a) < miss(b); });
    ObjectState& o = start.objects[best - scene.objects.begin()];
    o.status = ObjectStatus::Placed;
    o.pose = Pose();
    o.pose.position = Eigen::Vector3d(tcp.x(), tcp.y(), r.support);
    return start;
}

// Runs the trajectory from `start` and looks for the action's event at the region.
ReplayCheck checkReplay(const KitchenScene& scene, const EeTrajectory& trajectory,
                        const WorldState& start, const std::string& action, const Region& region) {
    const ExecutionTrace trace = execute(scene, start, trajectory);
    const EventKind wanted = action == "pick"    ? EventKind::Grasp
                             : action == "place" ? EventKind::Release
                                                 : EventKind::Pour;
    ReplayCheck check;
    const auto hit = std::find_if(trace.events.begin(), trace.events.end(),
                                  [&](const ExecutionEvent& e) { return e.kind == wanted; });
    if (hit != trace.events.end() && hit->other == region.name) {
        check.object = scene.objects[hit->object].name;
    } else {
        check.factor *= kReplayMissed;
        const auto miss =
            std::find_if(trace.events.begin(), trace.events.end(),
                         [](const ExecutionEvent& e) { return e.kind == EventKind::GraspMiss; });
        if (hit != trace.events.end()) {
            check.note = "the replay shows " + hit->text + " instead";
        } else if (action == "pick" && miss != trace.events.end()) {
            check.note = "the replay's " + miss->text;
        } else {
            check.note = "the replay shows no " + std::string(eventKindName(wanted)) + " there";
        }
    }
    if (!trace.success) {
        check.factor *= kReplayFailed;
        if (!check.note.empty()) check.note += ", and ";
        check.note += "the replay fails at " + trace.failure;
    }
    return check;
}

std::string atTime(double t) { return numberText("at t=%.1f s", t); }

std::string degrees(double d) { return numberText("%.0f degrees", d); }

OfflineLabel nothing(const std::string& reason) {
    OfflineLabel out;
    out.reason = reason;
    return out;
}

// The action, the event sample that locates it and the point used, from the gripper events.
struct Reading {
    std::string action;
    int sample = -1;
    Eigen::Vector2d point;  // xy the region is chosen by
    Eigen::Vector3d tool;   // where the tool is at the event (pick and place)
    std::string event;      // "gripper closed", ...
    std::string after;      // "and lifted 15 cm", ...
    double factor = 1.0;    // from the motion's agreement with the action
    std::string conflicts;  // why the factor is below 1
};

void addConflict(Reading& r, double factor, const std::string& text) {
    r.factor *= factor;
    r.conflicts += (r.conflicts.empty() ? "" : ", ") + text;
}

// The point a tilted object pours from lies along its axis beyond the tool point, as far as
// the scene's longest pourable object reaches: the one of those points nearest the pot.
Eigen::Vector2d pourPoint(const KitchenScene& scene, const WorldSample& s) {
    double reach = 0.0;
    for (const SceneObject& o : scene.objects) {
        if (o.has("pourable")) reach = std::max(reach, o.shape.height() - o.grasp.z());
    }
    const int pot = scene.potRegion();
    const Eigen::Vector2d a = s.p.head<2>();
    const Eigen::Vector2d axis = reach * s.up.head<2>();
    if (pot < 0 || axis.squaredNorm() < 1e-12) return a;
    const double k =
        std::clamp((scene.regions[pot].center - a).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
    return a + k * axis;
}

// The tool point around an event, averaged over a few samples: the tool holds still while the
// gripper moves, and the average keeps a demo's sample noise out of the replay's object pose.
Eigen::Vector3d steadyPoint(const std::vector<WorldSample>& s, int i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int k = std::max(0, i - 2); k <= std::min(static_cast<int>(s.size()) - 1, i + 2); ++k) {
        sum += s[k].p;
        ++n;
    }
    return sum / n;
}

// A pick closes and then carries the object up, and does nothing else.
void readPick(const std::vector<WorldSample>& s, const GripperEvents& e, Reading& r) {
    r.action = "pick";
    r.sample = e.changes[0];
    r.event = "gripper closed";
    const int end = e.changes.size() > 1 ? e.changes[1] : static_cast<int>(s.size());
    double top = s[r.sample].p.z();
    for (int i = r.sample; i < end; ++i) top = std::max(top, s[i].p.z());
    const double lift = top - s[r.sample].p.z();
    if (lift >= kLiftMin) {
        r.after = "and lifted " + centimetres(lift);
    } else {
        addConflict(r, kNotLifted, "but rose only " + centimetres(lift) + " after closing");
    }
    if (e.changes.size() > 1)
        addConflict(r, kConflict, "but opened again " + atTime(s[e.changes[1]].t));
    const double tilt = e.tilt >= 0 ? s[e.tilt].tilt : 0.0;
    if (tilt > kPourTiltDegrees) addConflict(r, kConflict, "and tilted " + degrees(tilt));
}

Reading readEvents(const KitchenScene& scene, const std::vector<WorldSample>& s,
                   const GripperEvents& e, std::string& why) {
    Reading r;
    const double tilt = e.tilt >= 0 ? s[e.tilt].tilt : 0.0;
    if (!e.startsClosed) {
        if (e.changes.empty()) {
            double lowest = 1.0;
            for (const WorldSample& w : s) lowest = std::min(lowest, w.gripper);
            why = "the gripper never closes (its lowest value is " + numberText("%.2f", lowest) +
                  "), so nothing is picked, placed or poured";
            return r;
        }
        readPick(s, e, r);
    } else if (!e.changes.empty()) {
        r.action = "place";
        r.sample = e.changes[0];
        r.event = "gripper opened";
        r.after = "after starting closed";
        if (e.tilt >= 0 && e.tilt < r.sample && tilt > kPourTiltDegrees)
            addConflict(r, kConflict, "although it tilted " + degrees(tilt) + " before");
        if (e.changes.size() > 1)
            addConflict(r, kConflict, "but closed again " + atTime(s[e.changes[1]].t));
    } else if (tilt > kPourTiltDegrees) {
        r.action = "pour";
        r.sample = e.tilt;
        r.event = "gripper stayed closed and tilted the held object " + degrees(tilt);
        r.point = pourPoint(scene, s[e.tilt]);
        return r;
    } else {
        why = "the gripper stays closed and tilts at most " + degrees(tilt) +
              ", so it only carries the object: no pick, place or pour";
        return r;
    }
    r.tool = steadyPoint(s, r.sample);
    r.point = r.tool.head<2>();
    return r;
}

}  // namespace

OfflineLabel labelOffline(const KitchenScene& scene, const EeTrajectory& trajectory) {
    if (trajectory.samples.empty()) return nothing("the trajectory has no samples.");
    if (!trajectory.hasGripper) {
        return nothing(
            "the data has no gripper channel, and picks, places and pours differ by "
            "what the gripper does; label this skill by hand.");
    }
    const std::vector<WorldSample> s = worldSamples(scene, trajectory);
    std::string why;
    const Reading r = readEvents(scene, s, gripperEvents(s), why);
    if (r.action.empty()) return nothing(why + ".");
    const RegionMatch m = locate(scene, r.point, r.action);
    if (m.region < 0)
        return nothing("the " + r.event + " but the scene has no region to " + r.action + " at.");
    const Region& region = scene.regions[m.region];
    const WorldState start = replayWorld(scene, trajectory, r.action, m.region, r.tool);
    const ReplayCheck replay = checkReplay(scene, trajectory, start, r.action, region);

    OfflineLabel out;
    out.action = r.action;
    out.location = region.name;
    out.label = r.action + "(" + region.name + ")";
    out.confidence = std::clamp(m.score * r.factor * replay.factor, 0.0, 1.0);
    std::string text = r.event;
    if (!replay.object.empty() && r.action != "pick")
        text += r.action == "place" ? " releasing " + replay.object : " (" + replay.object + ")";
    text += (r.action == "pour" ? " with its mouth " : " ") + m.where + " " + atTime(s[r.sample].t);
    if (!r.after.empty()) text += " " + r.after;
    if (!r.conflicts.empty()) text += ", " + r.conflicts;
    if (!replay.object.empty() && r.action == "pick")
        text += "; the replay grasps " + replay.object + " standing there";
    if (!replay.note.empty()) text += "; " + replay.note;
    out.reason = text + ".";
    return out;
}

}  // namespace sb
