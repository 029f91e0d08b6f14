// A* over world states for the plan with the fewest side effects, then the fewest steps. The
// heuristic splits the goal into conditions on single objects (object_goal.h), and the same split
// explains most goals that cannot be met before any search.
#include "core/plan/symbolic_planner.h"

#include "core/plan/object_goal.h"
#include "core/plan/side_effects.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <queue>
#include <tuple>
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
using object_goal::SideEffectCost;

std::string literalText(const KitchenScene& scene, int object, const Literal& l) {
    GoalCondition c;
    c.predicate = l.predicate;
    c.object = object;
    c.region = l.predicate == GoalPredicate::Holding ? -1 : l.region;
    c.negated = l.negated;
    return conditionText(scene, c);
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

// A plan's cost: the side effects of its final state and its steps.
struct Cost {
    SideEffectCost effects;
    int steps = 0;
};

struct Node {
    WorldState state;
    int parent = -1;
    PlanStep step;
    int g = 0;
    std::uint32_t seen = 0;
};

struct OpenEntry {
    Cost f;
    int g = 0;
    int node = 0;
    bool complete = false;  // f is the exact cost of ending the plan at this node
};

// The open list's order (a max-heap): least f, side effects first or steps first; then deepest.
struct Later {
    bool stepsFirst = false;
    bool operator()(const OpenEntry& a, const OpenEntry& b) const {
        const auto key = [&](const Cost& c) {
            const int w = c.effects.weight();
            const int irreversible = c.effects.irreversible;
            return stepsFirst ? std::tuple(c.steps, w, irreversible)
                              : std::tuple(w, irreversible, c.steps);
        };
        if (key(a.f) != key(b.f)) return key(a.f) > key(b.f);
        return a.g != b.g ? a.g < b.g : a.complete < b.complete;
    }
};

Plan planTo(const std::vector<Node>& nodes, int n) {
    Plan plan;
    for (; nodes[n].parent >= 0; n = nodes[n].parent) plan.push_back(nodes[n].step);
    std::reverse(plan.begin(), plan.end());
    return plan;
}

// A* on Cost. The estimate adds to g the per-object bounds of object_goal.h: the steps still
// needed, and the side effects of the best final place each object can still reach. Both only
// grow along an action (it moves one object, whose reachable places can only shrink), so the
// estimate is consistent and a state's first expansion is along its cheapest way. A goal state's
// true side effects can exceed its bound (a blocker not yet put back): it then goes back on the
// open list as a complete plan with its exact cost, and the search goes on from it.
class Search {
public:
    Search(const KitchenScene& scene, const Goal& goal, const PlannerOptions& options,
           const std::vector<ObjectGoal>& goals, bool stepsFirst)
        : scene_(scene), goal_(goal), options_(options), goals_(goals), open_(Later{stepsFirst}) {}

    // At most `limit` expansions; limitReached() tells that failure from the others.
    PlanResult run(Node root, int limit, std::stop_token stop);
    bool limitReached() const { return limitReached_; }

private:
    // A lower bound on the cost from `s` to the end of a plan; steps >= kInfinity when none.
    Cost estimate(const WorldState& s, std::uint32_t seen) const;
    SideEffectCost sideEffectsOf(const WorldState& s) const;
    void expand(int node);

    const KitchenScene& scene_;
    const Goal& goal_;
    const PlannerOptions& options_;
    const std::vector<ObjectGoal>& goals_;
    std::vector<Node> nodes_;
    std::unordered_map<std::string, int> bestG_;  // the cheapest way found to each state
    std::unordered_set<std::string> closed_;
    std::priority_queue<OpenEntry, std::vector<OpenEntry>, Later> open_;
    bool limitReached_ = false;
};

Cost Search::estimate(const WorldState& s, std::uint32_t seen) const {
    Cost h;
    for (std::size_t i = 0; i < goals_.size(); ++i) {
        const ObjectGoal& g = goals_[i];
        const Abstract a = abstractOf(scene_, s, int(i));
        if (!g.literals.empty() || !g.orders.empty()) {
            const int d = objectDistance(g, a, seen);
            if (d >= kInfinity) return {{}, kInfinity};
            h.steps += d;
        }
        // Finite where the distance is: a place meeting the literals is reachable.
        if (options_.avoidSideEffects) h.effects += g.leastSideEffects[object_goal::placeIndex(a)];
    }
    return h;
}

SideEffectCost Search::sideEffectsOf(const WorldState& s) const {
    SideEffectCost c;
    if (!options_.avoidSideEffects) return c;
    for (std::size_t i = 0; i < goals_.size(); ++i)
        c += object_goal::sideEffectCost(scene_, goals_[i], abstractOf(scene_, s, int(i)));
    return c;
}

void Search::expand(int node) {
    const WorldState here = nodes_[node].state;
    const std::uint32_t hereSeen = nodes_[node].seen;
    const int g = nodes_[node].g + 1;
    for (const PlanStep& step : candidateSteps(scene_, here)) {
        if (!preconditionFailure(scene_, here, step).empty()) continue;
        Node next{applyStep(scene_, here, step), node, step, g, hereSeen};
        if (!enterOrders(scene_, goal_, next.state, next.seen)) continue;
        const Cost h = estimate(next.state, next.seen);
        if (h.steps >= kInfinity) continue;
        const std::string key = stateKey(next.state, next.seen);
        const auto it = bestG_.find(key);
        if (it != bestG_.end() && it->second <= g) continue;
        bestG_[key] = g;
        open_.push({{h.effects, g + h.steps}, g, static_cast<int>(nodes_.size()), false});
        nodes_.push_back(std::move(next));
    }
}

PlanResult Search::run(Node root, int limit, std::stop_token stop) {
    PlanResult result;
    bestG_[stateKey(root.state, root.seen)] = 0;
    const Cost h = estimate(root.state, root.seen);
    open_.push({h, 0, 0, false});
    nodes_.push_back(std::move(root));
    const auto found = [&](int node) {
        result.found = true;
        result.plan = planTo(nodes_, node);
        return result;
    };
    while (!open_.empty()) {
        if (stop.stop_requested()) {
            result.failure =
                "planning stopped after " + std::to_string(result.expanded) + " states";
            return result;
        }
        const OpenEntry top = open_.top();
        open_.pop();
        if (top.complete) return found(top.node);
        const Node& n = nodes_[top.node];
        if (!closed_.insert(stateKey(n.state, n.seen)).second) continue;
        if (goalSatisfied(scene_, n.state, goal_)) {
            const SideEffectCost effects = sideEffectsOf(n.state);
            // Its bound is exact: no open entry can end cheaper.
            if (effects == top.f.effects) return found(top.node);
            open_.push({{effects, n.g}, n.g, top.node, true});
        }
        if (++result.expanded > limit) {
            limitReached_ = true;
            result.failure =
                "no plan found within " + std::to_string(limit) + " states (the search limit)";
            return result;
        }
        expand(top.node);
    }
    result.failure = "no plan exists: all " + std::to_string(result.expanded) +
                     " reachable states were searched";
    return result;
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
    const bool settle = options.avoidSideEffects && options.sideEffectStates < options.maxStates;
    Search fewest(scene, goal, options, goals, false);
    result = fewest.run(root, settle ? options.sideEffectStates : options.maxStates, stop);
    if (settle && fewest.limitReached()) {
        const int spent = result.expanded;
        result = Search(scene, goal, options, goals, true)
                     .run(std::move(root), options.maxStates - spent, stop);
        result.expanded += spent;
        result.sideEffectsUnavoidable = false;
    }
    if (result.found) result.sideEffects = planSideEffects(scene, start, result.plan, goal);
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
