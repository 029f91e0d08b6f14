// Goals for the planners: conditions on the kitchen's symbolic state, in text and JSON form
// (docs/goals.md), and checks of a state or a sequence of states against them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/scene.h"
#include "core/sim/world_state.h"

namespace sb {

enum class GoalPredicate : std::uint8_t { At, In, Poured, Empty, Holding, HandEmpty };

// One condition: at(o, loc), in(o, pot), poured(o, pot), empty(loc), holding(o), hand-empty,
// possibly negated; or, when `property` is set, the quantified form "every <property> at/in/
// poured into <loc>" over the objects in the kitchen having it ("object" matches all).
struct GoalCondition {
    GoalPredicate predicate = GoalPredicate::HandEmpty;
    int object = -1;       // -1 for empty, hand-empty and quantified conditions
    std::string property;  // non-empty: quantified
    int region = -1;       // -1 for holding and hand-empty
    bool negated = false;  // never set on quantified conditions

    bool operator==(const GoalCondition&) const = default;
};

// `first before then`: some state of the run where `first` holds comes strictly before the
// first state where `then` holds. It does not ask for `then` to hold at the end.
struct GoalOrder {
    GoalCondition first;
    GoalCondition then;

    bool operator==(const GoalOrder&) const = default;
};

// All conditions must hold in the final state; all orders over the run.
struct Goal {
    std::vector<GoalCondition> conditions;
    std::vector<GoalOrder> orders;

    bool operator==(const Goal&) const = default;
};

// Parses "at(tomato, pot) and every sour at left of stove and ...". Throws InputError naming
// `source`, line and column, and what was expected; unknown objects, locations and properties
// list the known ones.
Goal parseGoal(const KitchenScene& scene, std::string_view text,
               const std::filesystem::path& source = "goal");

// JSON form (docs/goals.md): {"conditions": [...], "orders": [...]}, or a string in the text
// form. Throws InputError naming `file` and the field under `field`.
Goal goalFromJson(const KitchenScene& scene, const nlohmann::json& json,
                  const std::filesystem::path& file = "goal", const std::string& field = "goal");
nlohmann::json goalToJson(const KitchenScene& scene, const Goal& goal);

// The text form; parseGoal reads it back to the same goal.
std::string goalText(const KitchenScene& scene, const Goal& goal);
std::string conditionText(const KitchenScene& scene, const GoalCondition& condition);

// Objects a quantified condition ranges over in this state (present, having the property).
std::vector<int> quantifiedObjects(const KitchenScene& scene, const WorldState& state,
                                   const std::string& property);

bool conditionHolds(const KitchenScene& scene, const WorldState& state,
                    const GoalCondition& condition);
// The conditions hold in this state. Orders need the whole run: see runFailure.
bool goalSatisfied(const KitchenScene& scene, const WorldState& state, const Goal& goal);
// The first condition not met and why ("every pourable at right cupboard: milk is at left
// cupboard"); empty when all hold.
std::string goalFailure(const KitchenScene& scene, const WorldState& state, const Goal& goal);
// The first order the run (initial state first) breaks; empty when none.
std::string orderFailure(const KitchenScene& scene, const std::vector<WorldState>& run,
                         const Goal& goal);
// goalFailure of the last state, else orderFailure; "empty run" for no states.
std::string runFailure(const KitchenScene& scene, const std::vector<WorldState>& run,
                       const Goal& goal);

}  // namespace sb
