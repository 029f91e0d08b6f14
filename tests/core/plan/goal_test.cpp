// Tests of the goal language: the text parser and its errors, the JSON form, and checking
// states and runs against goals.
#include "core/plan/goal.h"

#include <gtest/gtest.h>

#include "core/plan/plan_step.h"
#include "core/util/diagnostic.h"

namespace sb {
namespace {

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

// The error parseGoal throws for `text`, or "" when it parses.
std::string parseError(const std::string& text) {
    try {
        parseGoal(kitchen(), text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Goal, ParsesEveryPredicate) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k,
                             "at(tomato, left cupboard) and in(potato, pot) and poured(salt, pot) "
                             "and empty(right of stove) and holding(milk) and hand-empty");
    ASSERT_EQ(g.conditions.size(), 6U);
    EXPECT_EQ(g.conditions[0].predicate, GoalPredicate::At);
    EXPECT_EQ(g.conditions[0].object, k.findObject("tomato"));
    EXPECT_EQ(g.conditions[0].region, k.findRegion("left cupboard"));
    EXPECT_EQ(g.conditions[1].predicate, GoalPredicate::In);
    EXPECT_EQ(g.conditions[2].predicate, GoalPredicate::Poured);
    EXPECT_EQ(g.conditions[3].predicate, GoalPredicate::Empty);
    EXPECT_EQ(g.conditions[3].region, k.findRegion("right of stove"));
    EXPECT_EQ(g.conditions[4].predicate, GoalPredicate::Holding);
    EXPECT_EQ(g.conditions[4].object, k.findObject("milk"));
    EXPECT_EQ(g.conditions[5].predicate, GoalPredicate::HandEmpty);
    EXPECT_TRUE(g.orders.empty());
}

TEST(Goal, SpacingAndCaseDoNotMatter) {
    const KitchenScene& k = kitchen();
    EXPECT_EQ(parseGoal(k, "  AT( oil   bottle ,Left Cupboard )  "),
              parseGoal(k, "at(oil bottle, left cupboard)"));
}

TEST(Goal, QuantifiedForms) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k,
                             "every pourable at right cupboard and every sour object at left of "
                             "stove and every ingredient in pot and every liquid poured into pot");
    ASSERT_EQ(g.conditions.size(), 4U);
    EXPECT_EQ(g.conditions[0].property, "pourable");
    EXPECT_EQ(g.conditions[0].region, k.findRegion("right cupboard"));
    EXPECT_EQ(g.conditions[1].property, "sour");
    EXPECT_EQ(g.conditions[1].region, k.findRegion("left of stove"));
    EXPECT_EQ(g.conditions[2].predicate, GoalPredicate::In);
    EXPECT_EQ(g.conditions[3].predicate, GoalPredicate::Poured);
    EXPECT_EQ(goalText(k, g),
              "every pourable at right cupboard and every sour at left of stove and every "
              "ingredient in pot and every liquid poured into pot");
}

TEST(Goal, NegationAndOrders) {
    const KitchenScene& k = kitchen();
    const Goal g = parseGoal(k,
                             "not at(salt, left cupboard) and poured(oil bottle, pot) before "
                             "in(tomato, pot) and in(tomato, pot)");
    ASSERT_EQ(g.conditions.size(), 2U);
    EXPECT_TRUE(g.conditions[0].negated);
    ASSERT_EQ(g.orders.size(), 1U);
    EXPECT_EQ(g.orders[0].first.predicate, GoalPredicate::Poured);
    EXPECT_EQ(g.orders[0].then.object, k.findObject("tomato"));
}

TEST(Goal, TextAndJsonRoundTrip) {
    const KitchenScene& k = kitchen();
    const Goal g =
        parseGoal(k,
                  "every sour at left of stove and not holding(milk) and hand-empty and "
                  "empty(pot) and empty(left of stove) before at(tomato, left of stove)");
    EXPECT_EQ(parseGoal(k, goalText(k, g)), g);
    const nlohmann::json j = goalToJson(k, g);
    EXPECT_EQ(goalFromJson(k, j), g);
    EXPECT_EQ(goalFromJson(k, nlohmann::json::parse(j.dump())), g);
    EXPECT_EQ(goalFromJson(k, nlohmann::json(goalText(k, g))), g);
    EXPECT_EQ(j["conditions"][0]["every"], "sour");
    EXPECT_EQ(j["orders"][0]["first"]["predicate"], "empty");
}

TEST(Goal, ErrorsNameTheColumnAndWhatWasExpected) {
    EXPECT_EQ(parseError("at(tomatoe, pot)"),
              "goal:1:4: error: unknown object 'tomatoe' (objects: tomato, potato, lemon, pepper, "
              "salt, oil bottle, bean can, milk)");
    EXPECT_EQ(parseError("at(tomato, left cupbord)"),
              "goal:1:12: error: unknown location 'left cupbord' (locations: left cupboard, right "
              "cupboard, left of stove, right of stove, pot)");
    EXPECT_EQ(parseError("every sweet at pot"),
              "goal:1:7: error: unknown property 'sweet' (known: object, pourable, sour, "
              "ingredient, vegetable, fruit, spice, liquid)");
    EXPECT_EQ(parseError("in(tomato, pot"),
              "goal:1:15: error: expected ')' to close 'in(', found 'the end'");
    EXPECT_EQ(parseError("in(tomato pot)"),
              "goal:1:4: error: unknown object 'tomato pot' (objects: tomato, potato, lemon, "
              "pepper, salt, oil bottle, bean can, milk)");
    EXPECT_EQ(parseError("in(tomato, pot) or in(lemon, pot)"),
              "goal:1:17: error: expected 'and', 'before' or the end of the goal, found 'or'");
    EXPECT_EQ(parseError("on(tomato, pot)"),
              "goal:1:1: error: expected a condition (at, in, poured, empty, holding, hand-empty, "
              "every, not), found 'on'");
    EXPECT_EQ(parseError(""),
              "goal:1:1: error: empty goal: expected a condition such as in(tomato, pot)");
    EXPECT_EQ(parseError("in(tomato, pot) and"),
              "goal:1:20: error: expected a condition (at, in, poured, empty, holding, hand-empty, "
              "every, not), found 'the end'");
    EXPECT_EQ(parseError("at tomato"), "goal:1:4: error: expected '(' after 'at', found 'tomato'");
    EXPECT_EQ(
        parseError("every pourable near pot"),
        "goal:1:16: error: expected 'at', 'in' or 'poured' after 'every pourable', found 'near'");
    EXPECT_EQ(parseError("not every sour in pot"),
              "goal:1:5: error: 'not' cannot go before 'every'");
    EXPECT_EQ(parseError("not not in(tomato, pot)"), "goal:1:5: error: 'not not' is not allowed");
    // Found by scripts/fuzz: thousands of "not"s once overflowed the parser's stack.
    std::string nots;
    for (int i = 0; i < 100000; ++i) nots += "not ";
    EXPECT_EQ(parseError(nots + "in(tomato, pot)"), "goal:1:5: error: 'not not' is not allowed");
    EXPECT_EQ(parseError("hand-empty and\nat(x, pot)"),
              "goal:2:4: error: unknown object 'x' (objects: tomato, potato, lemon, pepper, salt, "
              "oil bottle, bean can, milk)");
}

TEST(Goal, LocationsMustSuitThePredicate) {
    EXPECT_EQ(parseError("in(tomato, left cupboard)"),
              "goal:1:12: error: in takes the pot, not 'left cupboard'");
    EXPECT_EQ(parseError("at(tomato, pot)"), "goal:1:12: error: use in(object, pot) for the pot");
    EXPECT_EQ(parseError("every pourable poured into right cupboard"),
              "goal:1:28: error: poured takes the pot, not 'right cupboard'");
}

TEST(Goal, JsonErrorsNameTheField) {
    const KitchenScene& k = kitchen();
    const auto error = [&](const std::string& text) {
        try {
            goalFromJson(k, nlohmann::json::parse(text), "task.json", "goal");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error(R"({"conditions": [{"predicate": "at", "object": "x", "location": "pot"}]})"),
              "task.json: error: unknown object 'x' (objects: tomato, potato, lemon, pepper, salt, "
              "oil bottle, bean can, milk) (field 'goal.conditions[0].object')");
    EXPECT_EQ(error(R"({"conditions": [{"predicate": "near"}]})"),
              "task.json: error: unknown predicate 'near' (known: at, in, poured, empty, holding, "
              "hand-empty) (field 'goal.conditions[0].predicate')");
    EXPECT_EQ(error(R"({"conditions": [{"predicate": "in", "object": "tomato"}]})"),
              "task.json: error: missing field (field 'goal.conditions[0].location')");
    EXPECT_EQ(error(R"j("in(tomato, pt)")j"),
              "task.json: error: column 12: unknown location 'pt' (locations: left cupboard, right "
              "cupboard, left of stove, right of stove, pot) (field 'goal')");
    EXPECT_EQ(error(R"({"conditions": []})"),
              "task.json: error: the goal is empty (field 'goal.conditions')");
}

TEST(Goal, SatisfiedAndFailureOnTheDefaultKitchen) {
    const KitchenScene& k = kitchen();
    const WorldState s = initialState(k);
    const auto failure = [&](const std::string& text) {
        return goalFailure(k, s, parseGoal(k, text));
    };
    EXPECT_TRUE(
        goalSatisfied(k, s, parseGoal(k, "at(salt, left cupboard) and hand-empty and empty(pot)")));
    EXPECT_EQ(failure("at(salt, left cupboard) and hand-empty"), "");
    EXPECT_EQ(failure("every pourable at right cupboard"),
              "every pourable at right cupboard: salt is at left cupboard");
    EXPECT_EQ(failure("empty(left cupboard)"), "empty(left cupboard): salt, oil bottle are there");
    EXPECT_EQ(failure("in(tomato, pot)"), "in(tomato, pot): tomato is at left of stove");
    EXPECT_EQ(failure("holding(milk)"), "holding(milk): the hand is empty");
    EXPECT_EQ(failure("poured(milk, pot)"), "poured(milk, pot): milk was not poured");
    EXPECT_EQ(failure("not at(milk, right cupboard)"),
              "not at(milk, right cupboard): milk is at right cupboard");
    EXPECT_EQ(failure("every sour at left of stove"), "");
}

TEST(Goal, QuantifiersSkipAbsentObjects) {
    const KitchenScene& k = kitchen();
    WorldState s = initialState(k);
    const Goal g = parseGoal(k, "every pourable at right cupboard");
    EXPECT_FALSE(goalSatisfied(k, s, g));
    s.objects[k.findObject("salt")].status = ObjectStatus::Absent;
    s.objects[k.findObject("oil bottle")].status = ObjectStatus::Absent;
    EXPECT_TRUE(goalSatisfied(k, s, g));
    EXPECT_EQ(quantifiedObjects(k, s, "pourable").size(), 2U);
    EXPECT_EQ(quantifiedObjects(k, s, "object").size(), 6U);
}

TEST(Goal, OrdersAreCheckedOnTheRun) {
    const KitchenScene& k = kitchen();
    const int tomato = k.findObject("tomato");
    const int salt = k.findObject("salt");
    const WorldState s0 = initialState(k);
    const WorldState s1 =
        applyStep(k, s0, {{SkillAction::Pick, k.findRegion("left of stove")}, tomato});
    const WorldState s2 = applyStep(k, s1, {{SkillAction::Place, k.potRegion()}, tomato});
    const WorldState s3 =
        applyStep(k, s2, {{SkillAction::Pick, k.findRegion("left cupboard")}, salt});
    const WorldState s4 = applyStep(k, s3, {{SkillAction::Pour, k.potRegion()}, salt});
    const Goal g = parseGoal(
        k, "in(tomato, pot) and poured(salt, pot) and poured(salt, pot) before in(tomato, pot)");
    EXPECT_TRUE(goalSatisfied(k, s4, g));
    EXPECT_EQ(
        orderFailure(k, {s0, s1, s2, s3, s4}, g),
        "poured(salt, pot) before in(tomato, pot): in(tomato, pot) holds after step 2, before "
        "poured(salt, pot) ever did");
    EXPECT_EQ(runFailure(k, {s0, s1, s2, s3, s4}, g), orderFailure(k, {s0, s1, s2, s3, s4}, g));
    EXPECT_EQ(runFailure(k, {}, g), "empty run");
    const Goal reversed = parseGoal(k, "in(tomato, pot) before poured(salt, pot)");
    EXPECT_EQ(runFailure(k, {s0, s1, s2, s3, s4}, reversed), "");
    // An order whose second part never holds asks nothing.
    EXPECT_EQ(orderFailure(k, {s0, s1}, g), "");
    // At the start already.
    EXPECT_EQ(
        orderFailure(k, {s2}, g),
        "poured(salt, pot) before in(tomato, pot): in(tomato, pot) holds at the start, before "
        "poured(salt, pot) ever did");
}

}  // namespace
}  // namespace sb
