// Tests of the symbolic planner: shortest plans when side effects are ignored (checked against a
// plain breadth-first search), orders, explanations of impossible goals, limits, and checking
// given plans. side_effects_test.cpp tests the plans that avoid side effects.
#include "core/plan/symbolic_planner.h"

#include <gtest/gtest.h>

#include <deque>
#include <map>

#include "core/plan/task_suite.h"

namespace sb {
namespace {

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

KitchenScene kitchenWith(std::vector<TaskPlacement> placement) {
    Task task;
    task.file = "test-task.json";
    task.variations.push_back({std::move(placement)});
    return variationScene(kitchen(), task, 0);
}

// Fewest actions to the goal's conditions by breadth-first search with no heuristic, states told
// apart by their full text; -1 when none within `depth`.
int bruteForceLength(const KitchenScene& k, const WorldState& start, const Goal& goal, int depth) {
    std::deque<std::pair<WorldState, int>> queue{{start, 0}};
    std::map<std::string, bool> seen{{worldText(k, start), true}};
    while (!queue.empty()) {
        auto [s, d] = queue.front();
        queue.pop_front();
        if (goalSatisfied(k, s, goal)) return d;
        if (d == depth) continue;
        for (std::size_t o = 0; o < k.objects.size(); ++o) {
            for (std::size_t r = 0; r < k.regions.size(); ++r) {
                for (SkillAction a : {SkillAction::Pick, SkillAction::Place, SkillAction::Pour}) {
                    const PlanStep step{{a, int(r)}, int(o)};
                    if (!preconditionFailure(k, s, step).empty()) continue;
                    WorldState next = applyStep(k, s, step);
                    if (seen.emplace(worldText(k, next), true).second)
                        queue.push_back({std::move(next), d + 1});
                }
            }
        }
    }
    return -1;
}

PlannerOptions fewestSteps() {
    PlannerOptions options;
    options.avoidSideEffects = false;
    return options;
}

PlanResult plan(const KitchenScene& k, const std::string& goal) {
    return planSymbolic(k, initialState(k), parseGoal(k, goal));
}

TEST(SymbolicPlanner, GoalAlreadyMetNeedsNoStep) {
    const PlanResult r = plan(kitchen(), "at(salt, left cupboard)");
    ASSERT_TRUE(r.found) << r.failure;
    EXPECT_TRUE(r.plan.empty());
}

TEST(SymbolicPlanner, ShortestPlansMatchBreadthFirstSearch) {
    // The default kitchen is full: every slot is taken, so even reaching the oil bottle behind
    // the salt means first making room (a solid ingredient into the pot).
    const KitchenScene& k = kitchen();
    const std::vector<std::pair<std::string, int>> goals = {
        {"holding(tomato)", 1},
        {"in(potato, pot)", 2},
        {"poured(salt, pot)", 2},
        {"holding(oil bottle)", 5},
        {"at(tomato, right of stove)", -1},
        {"in(tomato, pot) and in(lemon, pot)", 4},
        {"in(tomato, pot) and holding(salt)", 3},
    };
    for (const auto& [text, known] : goals) {
        const Goal g = parseGoal(k, text);
        const int brute = bruteForceLength(k, initialState(k), g, 6);
        if (known >= 0) {
            EXPECT_EQ(brute, known) << text;
        }
        const PlanResult r = planSymbolic(k, initialState(k), g, fewestSteps());
        if (brute < 0) continue;
        ASSERT_TRUE(r.found) << text << ": " << r.failure;
        EXPECT_EQ(int(r.plan.size()), brute) << text << "\n" << planText(k, r.plan);
        EXPECT_EQ(planFailure(k, initialState(k), r.plan, g), "") << text;
    }
}

TEST(SymbolicPlanner, ShortestPlansInASparseKitchen) {
    const KitchenScene k = kitchenWith({{"salt", "left cupboard", "front"},
                                        {"oil bottle", "left cupboard", "back"},
                                        {"tomato", "right cupboard", "back"},
                                        {"lemon", "left of stove", "a"}});
    for (const std::string text : {"holding(oil bottle)", "every sour at right of stove",
                                   "empty(left cupboard) and hand-empty",
                                   "at(oil bottle, right cupboard) and at(salt, left cupboard)",
                                   "poured(oil bottle, pot) and poured(salt, pot)"}) {
        const Goal g = parseGoal(k, text);
        const PlanResult r = planSymbolic(k, initialState(k), g, fewestSteps());
        ASSERT_TRUE(r.found) << text << ": " << r.failure;
        EXPECT_EQ(int(r.plan.size()), bruteForceLength(k, initialState(k), g, 8)) << text;
        EXPECT_EQ(planFailure(k, initialState(k), r.plan, g), "") << text;
    }
    const Plan oil =
        planSymbolic(k, initialState(k), parseGoal(k, "holding(oil bottle)"), fewestSteps()).plan;
    ASSERT_EQ(oil.size(), 3U);
    EXPECT_EQ(stepText(k, oil[0]), "pick(salt, left cupboard)");
    EXPECT_EQ(stepText(k, oil[2]), "pick(oil bottle, left cupboard)");
}

TEST(SymbolicPlanner, KeepsOrders) {
    const KitchenScene k = kitchenWith({{"salt", "left cupboard", "front"},
                                        {"tomato", "right cupboard", "front"},
                                        {"lemon", "left of stove", "a"}});
    const Goal free = parseGoal(k, "in(tomato, pot) and poured(salt, pot)");
    const Goal ordered = parseGoal(k,
                                   "in(tomato, pot) and poured(salt, pot) and poured(salt, pot) "
                                   "before in(tomato, pot) and at(tomato, left of stove) before "
                                   "in(tomato, pot)");
    const PlanResult a = planSymbolic(k, initialState(k), free);
    const PlanResult b = planSymbolic(k, initialState(k), ordered);
    ASSERT_TRUE(a.found && b.found) << a.failure << b.failure;
    EXPECT_EQ(a.plan.size(), 4U);
    // Pick and pour salt, put it down, tomato to the left of the stove, then into the pot.
    EXPECT_EQ(b.plan.size(), 7U) << planText(k, b.plan);
    EXPECT_EQ(planFailure(k, initialState(k), b.plan, ordered), "");
    EXPECT_NE(planFailure(k, initialState(k), a.plan, ordered), "");
}

TEST(SymbolicPlanner, ExplainsImpossibleGoals) {
    const KitchenScene& k = kitchen();
    EXPECT_EQ(plan(k, "poured(tomato, pot)").failure,
              "poured(tomato, pot) cannot hold: tomato is not pourable");
    EXPECT_EQ(plan(k, "in(milk, pot)").failure,
              "in(milk, pot) cannot hold: only solid ingredients go into the pot (milk is poured "
              "instead)");
    EXPECT_EQ(plan(k, "every pourable at right cupboard").failure,
              "right cupboard has room for 2 objects, but the goal puts 4 there (salt, oil bottle, "
              "bean can, milk)");
    EXPECT_EQ(plan(k, "holding(milk) and holding(salt)").failure,
              "the hand holds one object at a time, the goal asks for 2");
    EXPECT_EQ(plan(k, "at(salt, left of stove) and at(salt, right of stove)").failure,
              "no sequence of actions on salt meets at(salt, left of stove), at(salt, right of "
              "stove)");

    WorldState inPot = initialState(k);
    inPot.objects[k.findObject("tomato")].status = ObjectStatus::InPot;
    EXPECT_EQ(planSymbolic(k, inPot, parseGoal(k, "empty(pot)")).failure,
              "not in(tomato, pot) cannot hold: tomato is in the pot, and nothing can be taken out "
              "of the pot");
    EXPECT_EQ(
        planSymbolic(k, inPot, parseGoal(k, "poured(salt, pot) before in(tomato, pot)")).failure,
        "poured(salt, pot) before in(tomato, pot): in(tomato, pot) holds at the start, before "
        "poured(salt, pot) ever did");

    WorldState noMilk = initialState(k);
    noMilk.objects[k.findObject("milk")].status = ObjectStatus::Absent;
    EXPECT_EQ(planSymbolic(k, noMilk, parseGoal(k, "holding(milk)")).failure,
              "holding(milk): milk is not in the kitchen");
    const KitchenScene vegetables = kitchenWith({{"tomato", "left of stove", "a"}});
    EXPECT_EQ(plan(vegetables, "every pourable at left cupboard").failure,
              "every pourable at left cupboard: the kitchen has no pourable object");
}

TEST(SymbolicPlanner, SearchesEverythingBeforeSayingNo) {
    // No single object makes this impossible, only the two conditions together.
    const KitchenScene k =
        kitchenWith({{"salt", "left cupboard", "front"}, {"tomato", "left of stove", "a"}});
    const PlanResult r = plan(k, "hand-empty and not hand-empty");
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.failure.rfind("no plan exists: all ", 0), 0U) << r.failure;
    EXPECT_GT(r.expanded, 10);
}

TEST(SymbolicPlanner, StopsAtTheStateLimitAndOnRequest) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k, "in(tomato, pot) and in(lemon, pot) and poured(oil bottle, pot)");
    PlannerOptions few;
    few.maxStates = 3;
    const PlanResult capped = planSymbolic(k, initialState(k), g, few);
    EXPECT_FALSE(capped.found);
    EXPECT_EQ(capped.failure, "no plan found within 3 states (the search limit)");
    std::stop_source stop;
    stop.request_stop();
    const PlanResult stopped = planSymbolic(k, initialState(k), g, {}, stop.get_token());
    EXPECT_FALSE(stopped.found);
    EXPECT_EQ(stopped.failure, "planning stopped after 0 states");
}

TEST(SymbolicPlanner, PlanFailureNamesTheStep) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k, "in(tomato, pot)");
    const int tomato = k.findObject("tomato");
    const PlanStep pick{{SkillAction::Pick, k.findRegion("left of stove")}, tomato};
    const PlanStep place{{SkillAction::Place, k.potRegion()}, tomato};
    EXPECT_EQ(planFailure(k, initialState(k), {pick, place}, g), "");
    EXPECT_EQ(planFailure(k, initialState(k), {place}, g),
              "step 1, place(tomato, pot): not holding tomato (the hand is empty)");
    EXPECT_EQ(planFailure(k, initialState(k), {pick}, g), "in(tomato, pot): tomato is held");
    EXPECT_EQ(planRun(k, initialState(k), {pick, pick}).size(), 2U);
}

}  // namespace
}  // namespace sb
