// Tests of side effects and of the symbolic planner avoiding them: blockers go to free places
// rather than into the pot and are put back when they can be, the pot is used only when nothing
// else is free, and the planner's cost (side effects, then steps) is the least a search without a
// heuristic finds.
#include "core/plan/side_effects.h"

#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <tuple>

#include "core/plan/symbolic_planner.h"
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

// (weight, irreversible, steps): the planner's order, an irreversible side effect weighing as
// two moved objects.
using Cost = std::tuple<int, int, int>;

Cost costOf(const KitchenScene& k, const WorldState& start, const WorldState& end, const Goal& goal,
            int steps) {
    int irreversible = 0;
    int moved = 0;
    for (const SideEffect& e : sideEffects(k, start, end, goal))
        ++(e.kind == SideEffectKind::Moved ? moved : irreversible);
    return {2 * irreversible + moved, irreversible, steps};
}

// The least cost of a plan of at most `depth` steps, by breadth-first search over every state
// (told apart by its full text) with no heuristic; nullopt when no goal state is that close.
std::optional<Cost> bruteForceCost(const KitchenScene& k, const WorldState& start, const Goal& goal,
                                   int depth) {
    std::deque<std::pair<WorldState, int>> queue{{start, 0}};
    std::map<std::string, bool> seen{{worldText(k, start), true}};
    std::optional<Cost> best;
    while (!queue.empty()) {
        auto [s, d] = queue.front();
        queue.pop_front();
        if (goalSatisfied(k, s, goal)) {
            const Cost c = costOf(k, start, s, goal, d);
            if (!best || c < *best) best = c;
        }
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
    return best;
}

Cost planCost(const KitchenScene& k, const Goal& goal, const PlanResult& r) {
    const WorldState start = initialState(k);
    return costOf(k, start, planRun(k, start, r.plan).back(), goal, int(r.plan.size()));
}

int countKind(const KitchenScene& k, const Goal& goal, const Plan& plan, SideEffectKind kind) {
    const WorldState start = initialState(k);
    int n = 0;
    for (const SideEffect& e : sideEffects(k, start, planRun(k, start, plan).back(), goal))
        n += e.kind == kind;
    return n;
}

TEST(SideEffects, NameWhatChangedThatTheGoalDidNotAskFor) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k, "poured(salt, pot)");
    const WorldState start = initialState(k);
    WorldState end = start;
    end.objects[k.findObject("potato")].status = ObjectStatus::InPot;
    end.objects[k.findObject("milk")].poured = true;
    end = applyStep(
        k, end, {{SkillAction::Pick, k.findRegion("right cupboard")}, k.findObject("bean can")});
    const std::vector<SideEffect> effects = sideEffects(k, start, end, g);
    ASSERT_EQ(effects.size(), 3U);
    EXPECT_EQ(effects[0].text, "potato put into the pot");
    EXPECT_EQ(effects[0].kind, SideEffectKind::IntoPot);
    EXPECT_EQ(effects[1].text, "bean can picked up from right cupboard and still held");
    EXPECT_EQ(effects[1].kind, SideEffectKind::Moved);
    EXPECT_EQ(effects[2].text, "milk poured into the pot");
    EXPECT_EQ(effects[2].kind, SideEffectKind::Poured);
    // What the goal asks for is no side effect, wherever it leaves the object.
    WorldState salted = start;
    salted.objects[k.findObject("salt")].poured = true;
    salted.objects[k.findObject("salt")].status = ObjectStatus::Held;
    salted.held = k.findObject("salt");
    EXPECT_TRUE(sideEffects(k, start, salted, g).empty());
}

TEST(SideEffects, OfAGivenPlan) {
    const KitchenScene k = kitchenWith({{"salt", "left cupboard", "front"},
                                        {"oil bottle", "left cupboard", "back"},
                                        {"tomato", "left of stove", "a"}});
    const int salt = k.findObject("salt");
    const int oil = k.findObject("oil bottle");
    const int leftCupboard = k.findRegion("left cupboard");
    const Plan plan = {{{SkillAction::Pick, leftCupboard}, salt},
                       {{SkillAction::Place, k.findRegion("right of stove")}, salt},
                       {{SkillAction::Pick, leftCupboard}, oil}};
    const Goal g = parseGoal(k, "holding(oil bottle)");
    EXPECT_EQ(planSideEffects(k, initialState(k), plan, g),
              std::vector<std::string>{"salt moved from left cupboard to right of stove"});
}

TEST(SideEffectPlanner, MovesABlockerToAFreePlaceNotIntoThePotAndPutsTheRestBack) {
    // The oil bottle stands behind the salt; the right cupboard holds the tomato in front of the
    // potato. Only the tomato cannot go back: the oil bottle takes its place.
    const KitchenScene k = kitchenWith({{"salt", "left cupboard", "front"},
                                        {"oil bottle", "left cupboard", "back"},
                                        {"tomato", "right cupboard", "front"},
                                        {"potato", "right cupboard", "back"},
                                        {"lemon", "left of stove", "a"}});
    const Goal g = parseGoal(k, "at(oil bottle, right cupboard)");
    const PlanResult r = planSymbolic(k, initialState(k), g);
    ASSERT_TRUE(r.found) << r.failure;
    EXPECT_EQ(planFailure(k, initialState(k), r.plan, g), "");
    EXPECT_EQ(countKind(k, g, r.plan, SideEffectKind::IntoPot), 0) << planText(k, r.plan);
    ASSERT_EQ(r.sideEffects.size(), 1U) << planText(k, r.plan);
    EXPECT_EQ(r.sideEffects[0].rfind("tomato moved from right cupboard to ", 0), 0U)
        << r.sideEffects[0];
    EXPECT_EQ(r.sideEffects, planSideEffects(k, initialState(k), r.plan, g));
}

TEST(SideEffectPlanner, AStewAddsNothingTheGoalDidNotName) {
    // The kitchen is full: the tomato going into the pot frees the one place the bean can needs
    // to let the milk out; the plan then puts the bean can back instead of leaving it there.
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k, "in(tomato, pot) and poured(salt, pot) and poured(milk, pot)");
    const PlanResult r = planSymbolic(k, initialState(k), g);
    ASSERT_TRUE(r.found) << r.failure;
    EXPECT_EQ(planFailure(k, initialState(k), r.plan, g), "");
    EXPECT_TRUE(r.sideEffects.empty()) << planText(k, r.plan) << r.sideEffects.front();
    EXPECT_EQ(countKind(k, g, r.plan, SideEffectKind::IntoPot), 0);
}

TEST(SideEffectPlanner, UsesThePotWhenNothingElseIsFreeAndSaysSo) {
    // Every place of the default kitchen is taken: to hold the oil bottle the salt in front of
    // it must go somewhere, and only a solid ingredient put into the pot can make room.
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k, "holding(oil bottle)");
    const PlanResult r = planSymbolic(k, initialState(k), g);
    ASSERT_TRUE(r.found) << r.failure;
    EXPECT_EQ(planFailure(k, initialState(k), r.plan, g), "");
    EXPECT_EQ(r.plan.size(), 5U) << planText(k, r.plan);
    ASSERT_EQ(r.sideEffects.size(), 2U) << planText(k, r.plan);
    EXPECT_EQ(countKind(k, g, r.plan, SideEffectKind::IntoPot), 1);
    EXPECT_EQ(countKind(k, g, r.plan, SideEffectKind::Moved), 1);
    EXPECT_NE(r.sideEffects[0].find(" put into the pot"), std::string::npos) << r.sideEffects[0];
    EXPECT_EQ(r.sideEffects[1].rfind("salt moved from left cupboard to ", 0), 0U)
        << r.sideEffects[1];

    // The oil bottle into the right cupboard needs two places free at once: two objects go into
    // the pot (no plan does with fewer). Ruling out plans with fewer side effects would take the
    // search through every kitchen with one object in the pot, so it settles for the shortest.
    const Goal oil = parseGoal(k, "at(oil bottle, right cupboard)");
    const PlanResult o = planSymbolic(k, initialState(k), oil);
    ASSERT_TRUE(o.found) << o.failure;
    EXPECT_EQ(planFailure(k, initialState(k), o.plan, oil), "");
    EXPECT_EQ(countKind(k, oil, o.plan, SideEffectKind::IntoPot), 2) << planText(k, o.plan);
    EXPECT_FALSE(o.sideEffectsUnavoidable);
    EXPECT_TRUE(r.sideEffectsUnavoidable);
}

TEST(SideEffectPlanner, CostMatchesSearchWithoutHeuristic) {
    const KitchenScene sparse = kitchenWith({{"salt", "left cupboard", "front"},
                                             {"oil bottle", "left cupboard", "back"},
                                             {"tomato", "right cupboard", "front"},
                                             {"lemon", "left of stove", "a"}});
    const std::vector<std::pair<const KitchenScene*, std::string>> cases = {
        {&sparse, "holding(oil bottle)"},
        {&sparse, "at(oil bottle, right cupboard)"},
        {&sparse, "empty(left cupboard) and hand-empty"},
        {&sparse, "poured(oil bottle, pot) and in(lemon, pot)"},
        {&sparse, "every sour at right of stove"},
        {&kitchen(), "holding(oil bottle)"},
        {&kitchen(), "poured(milk, pot)"},
        {&kitchen(), "in(tomato, pot) and holding(salt)"},
    };
    const int depth = 7;
    for (const auto& [k, text] : cases) {
        const Goal g = parseGoal(*k, text);
        const PlanResult r = planSymbolic(*k, initialState(*k), g);
        ASSERT_TRUE(r.found) << text << ": " << r.failure;
        EXPECT_EQ(planFailure(*k, initialState(*k), r.plan, g), "") << text;
        const Cost planned = planCost(*k, g, r);
        const std::optional<Cost> brute = bruteForceCost(*k, initialState(*k), g, depth);
        if (std::get<2>(planned) <= depth) {
            ASSERT_TRUE(brute.has_value()) << text;
            EXPECT_EQ(planned, *brute) << text << "\n" << planText(*k, r.plan);
        } else if (brute) {
            EXPECT_LE(planned, *brute) << text << "\n" << planText(*k, r.plan);
        }
    }
}

TEST(SideEffectPlanner, ShortestOnRequest) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k, "in(tomato, pot) and poured(salt, pot) and poured(milk, pot)");
    PlannerOptions shortest;
    shortest.avoidSideEffects = false;
    const PlanResult fast = planSymbolic(k, initialState(k), g, shortest);
    const PlanResult tidy = planSymbolic(k, initialState(k), g);
    ASSERT_TRUE(fast.found && tidy.found) << fast.failure << tidy.failure;
    EXPECT_LT(fast.plan.size(), tidy.plan.size());
    EXPECT_FALSE(fast.sideEffects.empty());
}

}  // namespace
}  // namespace sb
