// Checks of world states (and runs of them) against a goal, with the reason a check fails.
#include "core/plan/goal.h"

namespace sb {
namespace {

bool atomHolds(const KitchenScene& scene, const WorldState& state, GoalPredicate p, int object,
               int region) {
    switch (p) {
        case GoalPredicate::At:
            return at(scene, state, object, region);
        case GoalPredicate::In:
            return inPot(state, object);
        case GoalPredicate::Poured:
            return poured(state, object);
        case GoalPredicate::Holding:
            return holding(state, object);
        case GoalPredicate::HandEmpty:
            return state.handEmpty();
        case GoalPredicate::Empty:
            for (std::size_t i = 0; i < state.objects.size(); ++i) {
                const int o = static_cast<int>(i);
                if (scene.regions[region].container ? inPot(state, o) : at(scene, state, o, region))
                    return false;
            }
            return true;
    }
    return false;
}

// Where an object is, for failure messages.
std::string whereText(const KitchenScene& scene, const WorldState& state, int object) {
    const std::string& name = scene.objects[object].name;
    switch (state.objects[object].status) {
        case ObjectStatus::Held:
            return name + " is held";
        case ObjectStatus::InPot:
            return name + " is in the pot";
        case ObjectStatus::Absent:
            return name + " is not in the kitchen";
        case ObjectStatus::Placed:
            break;
    }
    const int r = regionOf(scene, state, object);
    return name + (r >= 0 ? " is at " + scene.regions[r].name : " is at no region");
}

std::string conditionFailure(const KitchenScene& scene, const WorldState& state,
                             const GoalCondition& c) {
    if (conditionHolds(scene, state, c)) return {};
    const std::string head = conditionText(scene, c) + ": ";
    if (!c.property.empty()) {
        for (const int o : quantifiedObjects(scene, state, c.property)) {
            if (!atomHolds(scene, state, c.predicate, o, c.region)) {
                return head + whereText(scene, state, o) +
                       (c.predicate == GoalPredicate::Poured ? ", not poured" : "");
            }
        }
    }
    switch (c.predicate) {
        case GoalPredicate::HandEmpty:
        case GoalPredicate::Holding:
            return head + (state.handEmpty() ? "the hand is empty"
                                             : "the hand holds " + scene.objects[state.held].name);
        case GoalPredicate::Empty: {
            std::string there;
            for (std::size_t i = 0; i < state.objects.size(); ++i) {
                const int o = static_cast<int>(i);
                if (scene.regions[c.region].container ? inPot(state, o)
                                                      : at(scene, state, o, c.region))
                    there += (there.empty() ? "" : ", ") + scene.objects[o].name;
            }
            return head + (c.negated
                               ? "nothing is there"
                               : there + (there.find(',') == std::string::npos ? " is there"
                                                                               : " are there"));
        }
        case GoalPredicate::Poured:
            return head + scene.objects[c.object].name +
                   (c.negated ? " was poured" : " was not poured");
        case GoalPredicate::At:
        case GoalPredicate::In:
            return head + whereText(scene, state, c.object);
    }
    return head + "not met";
}

}  // namespace

std::vector<int> quantifiedObjects(const KitchenScene& scene, const WorldState& state,
                                   const std::string& property) {
    std::vector<int> out;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (state.objects[i].status == ObjectStatus::Absent) continue;
        if (property == "object" || scene.objects[i].has(property))
            out.push_back(static_cast<int>(i));
    }
    return out;
}

bool conditionHolds(const KitchenScene& scene, const WorldState& state, const GoalCondition& c) {
    if (!c.property.empty()) {
        const std::vector<int> objects = quantifiedObjects(scene, state, c.property);
        return std::all_of(objects.begin(), objects.end(), [&](int o) {
            return atomHolds(scene, state, c.predicate, o, c.region);
        });
    }
    return atomHolds(scene, state, c.predicate, c.object, c.region) != c.negated;
}

bool goalSatisfied(const KitchenScene& scene, const WorldState& state, const Goal& goal) {
    return std::all_of(goal.conditions.begin(), goal.conditions.end(),
                       [&](const GoalCondition& c) { return conditionHolds(scene, state, c); });
}

std::string goalFailure(const KitchenScene& scene, const WorldState& state, const Goal& goal) {
    for (const GoalCondition& c : goal.conditions) {
        std::string why = conditionFailure(scene, state, c);
        if (!why.empty()) return why;
    }
    return {};
}

std::string orderFailure(const KitchenScene& scene, const std::vector<WorldState>& run,
                         const Goal& goal) {
    for (const GoalOrder& o : goal.orders) {
        for (std::size_t i = 0; i < run.size(); ++i) {
            // Strictly before: `then` holding in the same state as `first` first does is too soon.
            if (conditionHolds(scene, run[i], o.then)) {
                const std::string when =
                    i == 0 ? "at the start" : "after step " + std::to_string(i);
                return conditionText(scene, o.first) + " before " + conditionText(scene, o.then) +
                       ": " + conditionText(scene, o.then) + " holds " + when + ", before " +
                       conditionText(scene, o.first) + " ever did";
            }
            if (conditionHolds(scene, run[i], o.first)) break;
        }
    }
    return {};
}

std::string runFailure(const KitchenScene& scene, const std::vector<WorldState>& run,
                       const Goal& goal) {
    if (run.empty()) return "empty run";
    std::string why = goalFailure(scene, run.back(), goal);
    return why.empty() ? orderFailure(scene, run, goal) : why;
}

}  // namespace sb
