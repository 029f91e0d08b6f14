// A* over world states. The heuristic splits the goal into conditions on single objects (an
// action moves one object only, so the sum of each object's own shortest way is admissible), and
// the same split explains most goals that cannot be met before any search.
#include "core/plan/symbolic_planner.h"

#include "core/plan/object_goal.h"
#include "core/plan/side_effects.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace sb {
namespace {

using object_goal::Abstract;
using object_goal::abstractOf;
using object_goal::kInfinity;
using object_goal::Literal;
using object_goal::literalHolds;
using object_goal::objectDistance;
using object_goal::ObjectGoal;

std::string literalText(const KitchenScene& scene, int object, const Literal& l) {
    GoalCondition c;
    c.predicate = l.predicate;
    c.object = object;
    c.region = l.predicate == GoalPredicate::Holding ? -1 : l.region;
    c.negated = l.negated;
    return conditionText(scene, c);
}

int heuristic(const KitchenScene& scene, const std::vector<ObjectGoal>& goals,
              const WorldState& state, std::uint32_t seen) {
    int h = 0;
    for (std::size_t i = 0; i < goals.size(); ++i) {
        if (goals[i].literals.empty() && goals[i].orders.empty()) continue;
        const int d = objectDistance(goals[i], abstractOf(scene, state, int(i)), seen);
        if (d >= kInfinity) return kInfinity;
        h += d;
    }
    return h;
}

// Why one object can never meet its literals, in words.
std::string objectImpossible(const KitchenScene& scene, const WorldState& state, int object,
                             const ObjectGoal& g) {
    const SceneObject& obj = scene.objects[object];
    const ObjectState& o = state.objects[object];
    const Abstract a = abstractOf(scene, state, object);
    for (const Literal& l : g.literals) {
        const std::string what = literalText(scene, object, l);
        if (literalHolds(scene, l, a)) continue;
        if (l.predicate == GoalPredicate::Poured && !l.negated && !obj.has("pourable"))
            return what + " cannot hold: " + obj.name + " is not pourable";
        if (l.predicate == GoalPredicate::Poured && l.negated)
            return what + " cannot hold: " + obj.name + " was already poured";
        if (o.status == ObjectStatus::Absent)
            return what + " cannot hold: " + obj.name + " is not in the kitchen";
        if (o.status == ObjectStatus::InPot)
            return what + " cannot hold: " + obj.name +
                   " is in the pot, and nothing can be taken out of the pot";
        if (l.predicate == GoalPredicate::In && !l.negated && !object_goal::goesIntoPot(obj))
            return what + " cannot hold: only solid ingredients go into the pot (" + obj.name +
                   " is poured instead)";
        if (a.location == object_goal::nowhereLocation(scene))
            return what + " cannot hold: " + obj.name +
                   " stands at no location it can be picked from";
    }
    std::string all;
    for (const Literal& l : g.literals)
        all += (all.empty() ? "" : ", ") + literalText(scene, object, l);
    return "no sequence of actions on " + obj.name + " meets " + (all.empty() ? "its orders" : all);
}

// Reasons found before searching: absent objects, empty quantifiers, impossible objects, more
// objects than places, two objects to hold, orders broken at the start.
std::string explainImpossible(const KitchenScene& scene, const WorldState& start, const Goal& goal,
                              const std::vector<ObjectGoal>& goals, std::uint32_t seen) {
    std::vector<GoalCondition> all = goal.conditions;
    for (const GoalOrder& o : goal.orders) all.insert(all.end(), {o.first, o.then});
    for (const GoalCondition& c : all) {
        if (!c.property.empty() && quantifiedObjects(scene, start, c.property).empty()) {
            return conditionText(scene, c) + ": the kitchen has no " +
                   (c.property == "object" ? "objects" : c.property + " object");
        }
        if (c.object >= 0 && !c.negated && start.objects[c.object].status == ObjectStatus::Absent) {
            return conditionText(scene, c) + ": " + scene.objects[c.object].name +
                   " is not in the kitchen";
        }
    }
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const Abstract a = abstractOf(scene, start, int(i));
        if (objectDistance(goals[i], a, seen) >= kInfinity)
            return objectImpossible(scene, start, int(i), goals[i]);
    }
    std::vector<std::string> held;
    std::vector<std::vector<std::string>> wanted(scene.regions.size());
    for (std::size_t i = 0; i < goals.size(); ++i) {
        for (const Literal& l : goals[i].literals) {
            if (l.negated) continue;
            if (l.predicate == GoalPredicate::Holding) held.push_back(scene.objects[i].name);
            if (l.predicate == GoalPredicate::At) wanted[l.region].push_back(scene.objects[i].name);
        }
    }
    if (held.size() > 1)
        return "the hand holds one object at a time, the goal asks for " +
               std::to_string(held.size());
    for (std::size_t r = 0; r < scene.regions.size(); ++r) {
        const std::size_t room = std::max<std::size_t>(scene.regions[r].slotPositions.size(), 1);
        if (wanted[r].size() > room) {
            std::string names;
            for (const std::string& n : wanted[r]) names += (names.empty() ? "" : ", ") + n;
            return scene.regions[r].name + " has room for " + std::to_string(room) +
                   " objects, but the goal puts " + std::to_string(wanted[r].size()) + " there (" +
                   names + ")";
        }
    }
    return orderFailure(scene, {start}, goal);
}

// Identifies a search state: each object's status, poured flag and position to the millimetre
// (places are slots, so this is the slot occupancy), and the orders seen so far.
std::string stateKey(const WorldState& s, std::uint32_t seen) {
    std::string key;
    key.reserve(s.objects.size() * 10 + 4);
    const auto put = [&](std::int32_t v) { key.append(reinterpret_cast<const char*>(&v), 4); };
    for (const ObjectState& o : s.objects) {
        key.push_back(static_cast<char>(static_cast<int>(o.status) * 2 + (o.poured ? 1 : 0)));
        if (o.status == ObjectStatus::Placed) {
            put(static_cast<std::int32_t>(std::lround(o.pose.position.x() * 1000.0)));
            put(static_cast<std::int32_t>(std::lround(o.pose.position.y() * 1000.0)));
        }
    }
    put(static_cast<std::int32_t>(seen));
    return key;
}

// Orders seen after entering `s`, or nullopt-like false when an order breaks there.
bool enterOrders(const KitchenScene& scene, const Goal& goal, const WorldState& s,
                 std::uint32_t& seen) {
    for (std::size_t k = 0; k < goal.orders.size(); ++k) {
        if (seen & (1U << k)) continue;
        if (conditionHolds(scene, s, goal.orders[k].then)) return false;
        if (conditionHolds(scene, s, goal.orders[k].first)) seen |= 1U << k;
    }
    return true;
}

std::vector<PlanStep> candidateSteps(const KitchenScene& scene, const WorldState& s) {
    std::vector<PlanStep> out;
    if (s.handEmpty()) {
        for (std::size_t i = 0; i < s.objects.size(); ++i) {
            const int r = regionOf(scene, s, int(i));
            if (r >= 0) out.push_back({{SkillAction::Pick, r}, int(i)});
        }
        return out;
    }
    for (std::size_t r = 0; r < scene.regions.size(); ++r)
        out.push_back({{SkillAction::Place, int(r)}, s.held});
    if (scene.potRegion() >= 0) out.push_back({{SkillAction::Pour, scene.potRegion()}, s.held});
    return out;
}

struct Node {
    WorldState state;
    int parent = -1;
    PlanStep step;
    int g = 0;
    std::uint32_t seen = 0;
};

struct OpenEntry {
    int f;
    int g;
    int node;
    bool operator<(const OpenEntry& o) const {  // a max-heap: smallest f, then deepest first
        return f != o.f ? f > o.f : g < o.g;
    }
};

Plan planTo(const std::vector<Node>& nodes, int n) {
    Plan plan;
    for (; nodes[n].parent >= 0; n = nodes[n].parent) plan.push_back(nodes[n].step);
    std::reverse(plan.begin(), plan.end());
    return plan;
}

}  // namespace

PlanResult planSymbolic(const KitchenScene& scene, const WorldState& start, const Goal& goal,
                        const PlannerOptions& options, std::stop_token stop) {
    PlanResult result;
    if (goal.orders.size() > 32) {
        result.failure = "the goal has more than 32 orders";
        return result;
    }
    const std::vector<ObjectGoal> goals = object_goal::splitGoal(scene, start, goal);
    Node root{start, -1, {}, 0, 0};
    enterOrders(scene, goal, start, root.seen);
    result.failure = explainImpossible(scene, start, goal, goals, root.seen);
    if (!result.failure.empty()) return result;

    std::vector<Node> nodes;
    std::unordered_map<std::string, int> bestG;  // the cheapest way found to each state
    std::unordered_set<std::string> closed;
    std::priority_queue<OpenEntry> open;
    bestG[stateKey(start, root.seen)] = 0;
    open.push({heuristic(scene, goals, start, root.seen), 0, 0});
    nodes.push_back(std::move(root));
    while (!open.empty()) {
        if (stop.stop_requested()) {
            result.failure =
                "planning stopped after " + std::to_string(result.expanded) + " states";
            return result;
        }
        const OpenEntry top = open.top();
        open.pop();
        // The heuristic is consistent, so a state's first expansion is along a cheapest way.
        if (!closed.insert(stateKey(nodes[top.node].state, nodes[top.node].seen)).second) continue;
        if (goalSatisfied(scene, nodes[top.node].state, goal)) {
            result.found = true;
            result.plan = planTo(nodes, top.node);
            result.failure.clear();
            result.sideEffects = planSideEffects(scene, start, result.plan, goal);
            return result;
        }
        if (++result.expanded > options.maxStates) {
            result.failure = "no plan found within " + std::to_string(options.maxStates) +
                             " states (the search limit)";
            return result;
        }
        const WorldState here = nodes[top.node].state;
        const std::uint32_t hereSeen = nodes[top.node].seen;
        for (const PlanStep& step : candidateSteps(scene, here)) {
            if (!preconditionFailure(scene, here, step).empty()) continue;
            Node next{applyStep(scene, here, step), top.node, step, top.g + 1, hereSeen};
            if (!enterOrders(scene, goal, next.state, next.seen)) continue;
            const int h = heuristic(scene, goals, next.state, next.seen);
            if (h >= kInfinity) continue;
            const std::string key = stateKey(next.state, next.seen);
            const auto it = bestG.find(key);
            if (it != bestG.end() && it->second <= next.g) continue;
            bestG[key] = next.g;
            open.push({next.g + h, next.g, static_cast<int>(nodes.size())});
            nodes.push_back(std::move(next));
        }
    }
    result.failure = "no plan exists: all " + std::to_string(result.expanded) +
                     " reachable states were searched";
    return result;
}

std::vector<WorldState> planRun(const KitchenScene& scene, const WorldState& start,
                                const Plan& plan) {
    std::vector<WorldState> run{start};
    for (const PlanStep& step : plan) {
        if (!preconditionFailure(scene, run.back(), step).empty()) break;
        run.push_back(applyStep(scene, run.back(), step));
    }
    return run;
}

std::string planFailure(const KitchenScene& scene, const WorldState& start, const Plan& plan,
                        const Goal& goal) {
    const std::vector<WorldState> run = planRun(scene, start, plan);
    if (run.size() <= plan.size()) {
        const std::size_t i = run.size() - 1;
        return "step " + std::to_string(i + 1) + ", " + stepText(scene, plan[i]) + ": " +
               preconditionFailure(scene, run.back(), plan[i]);
    }
    return runFailure(scene, run, goal);
}

}  // namespace sb
