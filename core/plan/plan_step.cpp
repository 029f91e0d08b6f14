// The symbolic action model: step text, preconditions, free places and effects on world states.
#include "core/plan/plan_step.h"

#include <algorithm>

namespace sb {
namespace {

// Extra gap between two footprints for a place to count as free: the fingers need room.
constexpr double kPlaceClearance = 0.01;

// The candidate positions of a region, best first. Front-approach regions fill from the back, so
// an object placed there blocks nothing when it can help it; regions without slots offer their
// center.
std::vector<Eigen::Vector2d> placeCandidates(const Region& r) {
    std::vector<Eigen::Vector2d> out;
    for (const auto& [name, xy] : r.slotPositions) out.push_back(xy);
    if (out.empty()) out.push_back(r.center);
    if (r.approach == Approach::Front) {
        std::stable_sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
            return a.dot(r.inward) > b.dot(r.inward);
        });
    }
    return out;
}

// Free: no standing object's footprint within reach, and nothing between the place and the
// opening of a front-approach region (the gripper carrying the object would hit it).
bool isFree(const KitchenScene& scene, const WorldState& state, int object,
            const Eigen::Vector3d& at) {
    const double reach = scene.objects[object].footprintRadius() + kPlaceClearance;
    for (std::size_t j = 0; j < state.objects.size(); ++j) {
        const ObjectState& o = state.objects[j];
        if (static_cast<int>(j) == object || o.status != ObjectStatus::Placed) continue;
        const double d = (o.pose.position.head<2>() - at.head<2>()).norm();
        if (d < reach + scene.objects[j].footprintRadius()) return false;
    }
    WorldState placed = state;
    placed.objects[object].status = ObjectStatus::Placed;
    placed.objects[object].pose = Pose();
    placed.objects[object].pose.position = at;
    return !blocked(scene, placed, object);
}

// "at left of stove", "in the pot", "held", "at no region".
std::string whereIs(const KitchenScene& scene, const WorldState& state, int object) {
    switch (state.objects[object].status) {
        case ObjectStatus::Held:
            return "held";
        case ObjectStatus::InPot:
            return "in the pot";
        case ObjectStatus::Absent:
            return "not in the kitchen";
        case ObjectStatus::Placed:
            break;
    }
    const int r = regionOf(scene, state, object);
    return r >= 0 ? "at " + scene.regions[r].name : "at no region";
}

std::string handText(const KitchenScene& scene, const WorldState& state) {
    return state.handEmpty() ? "the hand is empty"
                             : "the hand holds " + scene.objects[state.held].name;
}

std::string pickFailure(const KitchenScene& scene, const WorldState& state, int object,
                        int region) {
    const std::string& name = scene.objects[object].name;
    if (scene.regions[region].container) return "nothing can be picked from the pot";
    if (state.held == object) return "already holding " + name;
    if (!state.handEmpty())
        return "the hand is not empty (it holds " + scene.objects[state.held].name + ")";
    if (!at(scene, state, object, region)) {
        return name + " is not at " + scene.regions[region].name + " (it is " +
               whereIs(scene, state, object) + ")";
    }
    const int b = blocker(scene, state, object);
    if (b >= 0) return name + " is blocked by " + scene.objects[b].name;
    return {};
}

std::string placeFailure(const KitchenScene& scene, const WorldState& state, int object,
                         int region) {
    const SceneObject& obj = scene.objects[object];
    if (state.held != object)
        return "not holding " + obj.name + " (" + handText(scene, state) + ")";
    if (scene.regions[region].container && (obj.has("pourable") || !obj.has("ingredient"))) {
        // As the demonstrator's place-into-pot skill: solid ingredients only; liquids are poured.
        return obj.name + " does not go into the pot (only solid ingredients do; pour " + obj.name +
               " instead)";
    }
    if (!placePose(scene, state, object, region)) {
        return scene.regions[region].name + " has no free place";
    }
    return {};
}

std::string pourFailure(const KitchenScene& scene, const WorldState& state, int object,
                        int region) {
    const SceneObject& obj = scene.objects[object];
    if (!scene.regions[region].container) {
        return "pour goes into the pot, not " + scene.regions[region].name;
    }
    if (!obj.has("pourable")) return obj.name + " is not pourable";
    if (state.held != object)
        return "not holding " + obj.name + " (" + handText(scene, state) + ")";
    if (state.objects[object].poured) return obj.name + " was already poured";
    return {};
}

}  // namespace

std::string stepText(const KitchenScene& scene, const PlanStep& step) {
    const std::string object = step.object >= 0 && step.object < int(scene.objects.size())
                                   ? scene.objects[step.object].name
                                   : "?";
    const std::string region =
        step.skill.region >= 0 && step.skill.region < int(scene.regions.size())
            ? scene.regions[step.skill.region].name
            : "?";
    return std::string(actionName(step.skill.action)) + "(" + object + ", " + region + ")";
}

std::string planText(const KitchenScene& scene, const Plan& plan) {
    std::string out;
    for (std::size_t i = 0; i < plan.size(); ++i)
        out += std::to_string(i + 1) + ". " + stepText(scene, plan[i]) + "\n";
    return out + std::to_string(plan.size() + 1) + ". Done\n";
}

std::string preconditionFailure(const KitchenScene& scene, const WorldState& state,
                                const PlanStep& step) {
    const int object = step.object;
    const int region = step.skill.region;
    if (object < 0 || object >= static_cast<int>(scene.objects.size()))
        return "the step names no known object";
    if (region < 0 || region >= static_cast<int>(scene.regions.size()))
        return "the step names no known location";
    if (state.objects[object].status == ObjectStatus::Absent)
        return scene.objects[object].name + " is not in the kitchen";
    switch (step.skill.action) {
        case SkillAction::Pick:
            return pickFailure(scene, state, object, region);
        case SkillAction::Place:
            return placeFailure(scene, state, object, region);
        case SkillAction::Pour:
            return pourFailure(scene, state, object, region);
    }
    return "unknown action";
}

std::optional<Pose> placePose(const KitchenScene& scene, const WorldState& state, int object,
                              int region) {
    const Region& r = scene.regions[region];
    Pose pose;  // upright, as the simulator releases a canonically held object
    if (r.container) {
        pose.position = Eigen::Vector3d(r.demoCenter.x(), r.demoCenter.y(), r.support);
        return pose;
    }
    for (const Eigen::Vector2d& xy : placeCandidates(r)) {
        pose.position = Eigen::Vector3d(xy.x(), xy.y(), r.support);
        if (isFree(scene, state, object, pose.position)) return pose;
    }
    return std::nullopt;
}

WorldState applyStep(const KitchenScene& scene, const WorldState& state, const PlanStep& step) {
    WorldState next = state;
    ObjectState& o = next.objects[step.object];
    switch (step.skill.action) {
        case SkillAction::Pick:
            // Every skill ends at home, so the object ends there in the canonical grasp.
            next.held = step.object;
            next.heldOffset = canonicalHeldOffset(scene, step.object);
            o.status = ObjectStatus::Held;
            o.pose = Pose::fromIsometry(scene.robot.home.isometry() * next.heldOffset.isometry());
            break;
        case SkillAction::Place: {
            const std::optional<Pose> pose =
                placePose(scene, state, step.object, step.skill.region);
            if (pose) o.pose = *pose;
            o.status = scene.regions[step.skill.region].container ? ObjectStatus::InPot
                                                                  : ObjectStatus::Placed;
            next.held = -1;
            next.heldOffset = Pose();
            break;
        }
        case SkillAction::Pour:
            o.poured = true;
            break;
    }
    return next;
}

}  // namespace sb
