// Execution semantics: the gripper's path through the kitchen, sample by sample.
#include "core/sim/execution.h"

#include <cmath>
#include <limits>

#include "core/sim/scene_validate.h"
#include "core/util/number_text.h"

namespace sb {
namespace {

std::string timeText(double t) { return numberText("t=%.2f", t); }

std::string metres(double d) { return numberText("%.3f m", d); }

// Lowest z of the object's bounding box at this pose.
double lowestPoint(const SceneObject& o, const Pose& pose) {
    const Eigen::Vector3d h = 0.5 * o.shape.size;
    double low = std::numeric_limits<double>::max();
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(),
                                     (c & 4) ? o.shape.height() : 0.0);
        low = std::min(low, (pose.orientation * corner).z() + pose.position.z());
    }
    return low;
}

// The same heading, standing upright.
Eigen::Quaterniond upright(const Eigen::Quaterniond& q) {
    const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
    const double yaw = std::hypot(x.x(), x.y()) > 1e-6 ? std::atan2(x.y(), x.x()) : 0.0;
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

void syncWorld(CollisionWorld& world, const WorldState& state) {
    for (std::size_t i = 0; i < state.objects.size(); ++i) {
        const ObjectState& o = state.objects[i];
        world.setObject(static_cast<int>(i), o.status == ObjectStatus::Placed ? &o.pose : nullptr);
    }
}

// Name of the support or region an object resting at `pose` is on.
std::string whereText(const KitchenScene& scene, const WorldState& state, int object) {
    const int r = regionOf(scene, state, object);
    if (r >= 0) return scene.regions[r].name;
    return "the counter outside any region";
}

}  // namespace

Execution::Execution(const KitchenScene& scene, CollisionWorld& world, const WorldState& start,
                     const ExecutionOptions& options)
    : scene_(scene),
      world_(world),
      options_(options),
      state_(start),
      baseToWorld_(scene.baseToWorld()) {
    trace_.before = start;
    closed_ = !start.handEmpty();
    syncWorld(world_, state_);
}

void Execution::event(const EeSample& s, EventKind kind, int object, const std::string& other,
                      const std::string& text) {
    trace_.events.push_back({s.t, step_, kind, object, other, text});
}

void Execution::fail(const EeSample& s, EventKind kind, int object, const std::string& other,
                     const std::string& text) {
    event(s, kind, object, other, text);
    trace_.success = false;
    trace_.failedStep = step_;
    trace_.failure = timeText(s.t) + " step " + std::to_string(step_) + ": " + text;
}

bool Execution::step(const EeSample& s) {
    if (!trace_.success) return false;
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = s.orientation.normalized().toRotationMatrix();
    tcp.translation() = s.position;
    tcp = baseToWorld_ * tcp;
    const int held = state_.held;
    if (held >= 0) {
        state_.objects[held].pose = Pose::fromIsometry(tcp * state_.heldOffset.isometry());
    }
    if (options_.checkCollisions) {
        if (auto hit = world_.gripperHit(tcp)) {
            fail(s, EventKind::Collision, held, hit->name, "gripper collides with " + hit->name);
            return false;
        }
        if (held >= 0) {
            if (auto hit = world_.heldObjectHit(held, state_.objects[held].pose.isometry())) {
                const std::string& name = scene_.objects[held].name;
                fail(s, EventKind::Collision, held, hit->name,
                     "held " + name + " collides with " + hit->name);
                return false;
            }
        }
    }
    const bool closed = s.gripper < options_.closedBelow;
    if (closed && !closed_) grasp(s, tcp);
    if (!closed && closed_ && state_.held >= 0) release(s);
    closed_ = closed;
    if (trace_.success && state_.held >= 0) checkPour(s);
    ++step_;
    return trace_.success;
}

void Execution::grasp(const EeSample& s, const Eigen::Isometry3d& tcp) {
    int best = -1;
    double bestDist = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < state_.objects.size(); ++i) {
        const ObjectState& o = state_.objects[i];
        if (o.status != ObjectStatus::Placed) continue;
        const Eigen::Vector3d g = o.pose.isometry() * scene_.objects[i].grasp;
        const double d = (g - tcp.translation()).norm();
        if (d < bestDist) {
            bestDist = d;
            best = static_cast<int>(i);
        }
    }
    if (best < 0 || bestDist > options_.graspTolerance) {
        std::string text = "gripper closed on nothing";
        if (best >= 0)
            text += " (nearest: " + scene_.objects[best].name + ", " + metres(bestDist) + ")";
        event(s, EventKind::GraspMiss, -1, "", text);
        return;
    }
    ObjectState& o = state_.objects[best];
    const std::string from = whereText(scene_, state_, best);
    o.status = ObjectStatus::Held;
    state_.held = best;
    state_.heldOffset = Pose::fromIsometry(tcp.inverse() * o.pose.isometry());
    world_.setObject(best, nullptr);
    event(s, EventKind::Grasp, best, from,
          "grasp " + scene_.objects[best].name + " from " + from + " (" + metres(bestDist) + ")");
}

void Execution::release(const EeSample& s) {
    const int i = state_.held;
    const SceneObject& spec = scene_.objects[i];
    ObjectState& o = state_.objects[i];
    const double bottom = lowestPoint(spec, o.pose);
    const int pot = scene_.potRegion();
    Pose landing;
    landing.orientation = upright(o.pose.orientation);
    landing.position = o.pose.position;
    state_.held = -1;
    if (pot >= 0) {
        const Region& r = scene_.regions[pot];
        const int fi = scene_.findFixture(r.fixture);
        const double rim =
            scene_.fixtures[fi].pose.position.z() + 0.5 * scene_.fixtures[fi].shape.height();
        if (overContainer(scene_, r, o.pose.position.head<2>(), 0.5 * spec.footprintRadius()) &&
            bottom >= rim - 0.01) {
            landing.position.z() = r.support;
            o.pose = landing;
            o.status = ObjectStatus::InPot;
            event(s, EventKind::Release, i, r.name, "release " + spec.name + " into " + r.name);
            return;
        }
    }
    const std::optional<double> support =
        supportBelow(scene_, o.pose.position.head<2>(), bottom, 0.01);
    o.status = ObjectStatus::Placed;
    if (!support || bottom - *support > options_.maxDrop) {
        const std::string what =
            support ? "falls " + metres(bottom - *support) : "has no support below";
        o.pose.position.z() = support.value_or(0.0);
        o.pose.orientation = landing.orientation;
        fail(s, EventKind::Fall, i, "", "released " + spec.name + " " + what);
        return;
    }
    landing.position.z() = *support;
    o.pose = landing;
    if (options_.checkCollisions) {
        if (auto hit = world_.objectHit(i, landing.isometry())) {
            fail(s, EventKind::Collision, i, hit->name,
                 "released " + spec.name + " lands on " + hit->name);
            return;
        }
    }
    world_.setObject(i, &o.pose);
    const std::string where = whereText(scene_, state_, i);
    event(s, EventKind::Release, i, where, "release " + spec.name + " onto " + where);
}

void Execution::checkPour(const EeSample& s) {
    const int i = state_.held;
    const SceneObject& spec = scene_.objects[i];
    ObjectState& o = state_.objects[i];
    if (!spec.has("pourable") || o.poured) return;
    const Eigen::Vector3d up = o.pose.orientation * Eigen::Vector3d::UnitZ();
    const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180.0 / M_PI;
    if (tilt <= options_.pourTiltDegrees) return;
    const Eigen::Vector3d mouth = o.pose.isometry() * Eigen::Vector3d(0, 0, spec.shape.height());
    const int pot = scene_.potRegion();
    if (pot >= 0) {
        const Region& r = scene_.regions[pot];
        const int fi = scene_.findFixture(r.fixture);
        const double rim =
            scene_.fixtures[fi].pose.position.z() + 0.5 * scene_.fixtures[fi].shape.height();
        if (overContainer(scene_, r, mouth.head<2>()) && mouth.z() > rim - 0.02) {
            o.poured = true;
            event(s, EventKind::Pour, i, r.name, "pour " + spec.name + " into " + r.name);
            return;
        }
    }
    if (!spilled_) {
        spilled_ = true;
        event(s, EventKind::Spill, i, "", "tilted " + spec.name + " away from the pot");
    }
}

ExecutionTrace Execution::finish() {
    trace_.after = state_;
    trace_.diff = difference(symbolicState(scene_, trace_.before), symbolicState(scene_, state_));
    return trace_;
}

ExecutionTrace execute(const KitchenScene& scene, CollisionWorld& world, const WorldState& start,
                       const EeTrajectory& trajectory, const ExecutionOptions& options) {
    Execution run(scene, world, start, options);
    for (const EeSample& s : trajectory.samples) {
        if (!run.step(s)) break;
    }
    return run.finish();
}

ExecutionTrace execute(const KitchenScene& scene, const WorldState& start,
                       const EeTrajectory& trajectory, const ExecutionOptions& options) {
    CollisionWorld world(scene);
    return execute(scene, world, start, trajectory, options);
}

const char* eventKindName(EventKind kind) {
    switch (kind) {
        case EventKind::Grasp:
            return "grasp";
        case EventKind::GraspMiss:
            return "grasp-miss";
        case EventKind::Release:
            return "release";
        case EventKind::Pour:
            return "pour";
        case EventKind::Spill:
            return "spill";
        case EventKind::Collision:
            return "collision";
        case EventKind::Fall:
            return "fall";
    }
    return "?";
}

std::string traceText(const KitchenScene& scene, const ExecutionTrace& trace) {
    std::string out;
    for (const ExecutionEvent& e : trace.events) {
        out += timeText(e.time) + " step " + std::to_string(e.step) + " " + eventKindName(e.kind) +
               ": " + e.text + "\n";
    }
    out += trace.success ? "result: success\n" : "result: FAILED at " + trace.failure + "\n";
    out += "change:\n" + diffText(scene, trace.diff);
    return out;
}

}  // namespace sb
