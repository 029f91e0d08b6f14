// Side effects object by object, with the same per-object places and costs as the planner.
#include "core/plan/side_effects.h"

#include "core/plan/object_goal.h"
#include "core/plan/symbolic_planner.h"

namespace sb {
namespace {

using object_goal::Abstract;

// "left cupboard", "the hand", "no location".
std::string placeName(const KitchenScene& scene, const Abstract& a) {
    if (a.location == object_goal::heldLocation(scene)) return "the hand";
    if (a.location == object_goal::nowhereLocation(scene)) return "no location";
    return scene.regions[a.location].name;
}

std::string movedText(const KitchenScene& scene, const std::string& name, const Abstract& from,
                      const Abstract& to) {
    if (to.location == object_goal::heldLocation(scene))
        return name + " picked up from " + placeName(scene, from) + " and still held";
    return name + " moved from " + placeName(scene, from) + " to " + placeName(scene, to);
}

}  // namespace

std::vector<SideEffect> sideEffects(const KitchenScene& scene, const WorldState& start,
                                    const WorldState& end, const Goal& goal) {
    std::vector<SideEffect> out;
    const std::vector<object_goal::ObjectGoal> goals = object_goal::splitGoal(scene, start, goal);
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const int object = static_cast<int>(i);
        const Abstract place = object_goal::abstractOf(scene, end, object);
        const object_goal::SideEffectCost cost =
            object_goal::sideEffectCost(scene, goals[i], place);
        const std::string& name = scene.objects[i].name;
        const bool intoPot = place.location == scene.potRegion() &&
                             goals[i].start.location != place.location && !goals[i].wantsPot;
        if (intoPot) out.push_back({SideEffectKind::IntoPot, object, name + " put into the pot"});
        if (cost.moved > 0) {
            out.push_back(
                {SideEffectKind::Moved, object, movedText(scene, name, goals[i].start, place)});
        }
        if (cost.irreversible > (intoPot ? 1 : 0))
            out.push_back({SideEffectKind::Poured, object, name + " poured into the pot"});
    }
    return out;
}

std::vector<std::string> planSideEffects(const KitchenScene& scene, const WorldState& start,
                                         const Plan& plan, const Goal& goal) {
    std::vector<std::string> out;
    for (const SideEffect& e : sideEffects(scene, start, planRun(scene, start, plan).back(), goal))
        out.push_back(e.text);
    return out;
}

}  // namespace sb
