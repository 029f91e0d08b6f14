// World state: initial state, geometric and symbolic predicates, and their text form.
#include "core/sim/world_state.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sb {

WorldState initialState(const KitchenScene& scene) {
    WorldState s;
    s.objects.resize(scene.objects.size());
    const int pot = scene.potRegion();
    for (const Placement& p : scene.initial) {
        ObjectState& o = s.objects[p.object];
        o.pose = p.pose;
        o.status = (pot >= 0 && p.region == pot) ? ObjectStatus::InPot : ObjectStatus::Placed;
        if (p.held) holdAtHome(scene, s, p.object);
    }
    return s;
}

Pose canonicalHeldOffset(const KitchenScene& scene, int object) {
    const Eigen::Isometry3d home = scene.robot.home.isometry();
    Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
    obj.translation() = home.translation() - scene.objects[object].grasp;
    return Pose::fromIsometry(home.inverse() * obj);
}

void holdAtHome(const KitchenScene& scene, WorldState& s, int object) {
    s.held = object;
    s.heldOffset = canonicalHeldOffset(scene, object);
    s.objects[object].status = ObjectStatus::Held;
    s.objects[object].pose =
        Pose::fromIsometry(scene.robot.home.isometry() * s.heldOffset.isometry());
}

bool SymbolicState::holds(const Fact& f) const {
    return std::binary_search(facts.begin(), facts.end(), f);
}

namespace {

bool insideVolume(const Region& r, const Eigen::Vector3d& p) {
    return r.containsXy(p.head<2>()) && p.z() >= r.support - 0.01 && p.z() <= r.top();
}

}  // namespace

int regionOf(const KitchenScene& scene, const WorldState& state, int object) {
    const ObjectState& o = state.objects[object];
    if (o.status != ObjectStatus::Placed) return -1;
    for (std::size_t r = 0; r < scene.regions.size(); ++r) {
        const Region& region = scene.regions[r];
        if (!region.container && insideVolume(region, o.pose.position)) return static_cast<int>(r);
    }
    return -1;
}

bool at(const KitchenScene& scene, const WorldState& state, int object, int region) {
    return region >= 0 && regionOf(scene, state, object) == region;
}

bool holding(const WorldState& state, int object) { return state.held == object && object >= 0; }

bool inPot(const WorldState& state, int object) {
    return state.objects[object].status == ObjectStatus::InPot;
}

bool poured(const WorldState& state, int object) { return state.objects[object].poured; }

int blocker(const KitchenScene& scene, const WorldState& state, int object) {
    const int r = regionOf(scene, state, object);
    if (r < 0 || scene.regions[r].approach != Approach::Front) return -1;
    const Eigen::Vector2d in = scene.regions[r].inward;
    const Eigen::Vector2d side(-in.y(), in.x());
    const Eigen::Vector2d p = state.objects[object].pose.position.head<2>();
    // The gripper comes in along `inward` as wide as its palm; anything in that corridor and
    // nearer the opening is in the way.
    const double corridor = 0.5 * scene.gripper.palm.x();
    int nearest = -1;
    double nearestDepth = 0.0;
    for (std::size_t j = 0; j < state.objects.size(); ++j) {
        const int other = static_cast<int>(j);
        if (other == object || regionOf(scene, state, other) != r) continue;
        const Eigen::Vector2d d = state.objects[j].pose.position.head<2>() - p;
        const double depth = d.dot(in);
        const bool inCorridor =
            std::abs(d.dot(side)) < corridor + scene.objects[j].footprintRadius();
        if (depth < -1e-3 && inCorridor && (nearest < 0 || depth > nearestDepth)) {
            nearest = other;
            nearestDepth = depth;
        }
    }
    return nearest;
}

bool blocked(const KitchenScene& scene, const WorldState& state, int object) {
    return blocker(scene, state, object) >= 0;
}

SymbolicState symbolicState(const KitchenScene& scene, const WorldState& state) {
    SymbolicState s;
    const int pot = scene.potRegion();
    for (std::size_t i = 0; i < state.objects.size(); ++i) {
        const int o = static_cast<int>(i);
        const int r = regionOf(scene, state, o);
        if (r >= 0) s.facts.push_back({Predicate::At, o, r});
        if (holding(state, o)) s.facts.push_back({Predicate::Holding, o, -1});
        if (inPot(state, o)) s.facts.push_back({Predicate::In, o, pot});
        if (poured(state, o)) s.facts.push_back({Predicate::Poured, o, pot});
        if (blocked(scene, state, o)) s.facts.push_back({Predicate::Blocked, o, -1});
    }
    if (state.handEmpty()) s.facts.push_back({Predicate::HandEmpty, -1, -1});
    std::sort(s.facts.begin(), s.facts.end());
    return s;
}

SymbolicDiff difference(const SymbolicState& before, const SymbolicState& after) {
    SymbolicDiff d;
    std::set_difference(after.facts.begin(), after.facts.end(), before.facts.begin(),
                        before.facts.end(), std::back_inserter(d.added));
    std::set_difference(before.facts.begin(), before.facts.end(), after.facts.begin(),
                        after.facts.end(), std::back_inserter(d.removed));
    return d;
}

std::string factText(const KitchenScene& scene, const Fact& f) {
    const std::string obj = f.object >= 0 ? scene.objects[f.object].name : "?";
    const std::string reg = f.region >= 0 ? scene.regions[f.region].name : "pot";
    switch (f.predicate) {
        case Predicate::At:
            return "at(" + obj + ", " + reg + ")";
        case Predicate::Holding:
            return "holding(" + obj + ")";
        case Predicate::In:
            return "in(" + obj + ", " + reg + ")";
        case Predicate::Poured:
            return "poured(" + obj + ", " + reg + ")";
        case Predicate::Blocked:
            return "blocked(" + obj + ")";
        case Predicate::HandEmpty:
            return "hand-empty";
    }
    return "?";
}

std::string symbolicText(const KitchenScene& scene, const SymbolicState& state) {
    std::string out;
    for (const Fact& f : state.facts) out += factText(scene, f) + "\n";
    return out;
}

std::string diffText(const KitchenScene& scene, const SymbolicDiff& diff) {
    if (diff.empty()) return "(no change)\n";
    std::string out;
    for (const Fact& f : diff.added) out += "+ " + factText(scene, f) + "\n";
    for (const Fact& f : diff.removed) out += "- " + factText(scene, f) + "\n";
    return out;
}

namespace {

const char* statusName(ObjectStatus s) {
    switch (s) {
        case ObjectStatus::Placed:
            return "placed";
        case ObjectStatus::Held:
            return "held";
        case ObjectStatus::InPot:
            return "in pot";
        case ObjectStatus::Absent:
            return "absent";
    }
    return "?";
}

}  // namespace

std::string worldText(const KitchenScene& scene, const WorldState& state) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(3);
    for (std::size_t i = 0; i < state.objects.size(); ++i) {
        const ObjectState& o = state.objects[i];
        out << scene.objects[i].name << ": " << statusName(o.status);
        if (o.status != ObjectStatus::Absent) {
            const Eigen::Vector3d& p = o.pose.position;
            out << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
        }
        if (o.poured) out << ", poured";
        out << "\n";
    }
    out << symbolicText(scene, symbolicState(scene, state));
    return out.str();
}

}  // namespace sb
