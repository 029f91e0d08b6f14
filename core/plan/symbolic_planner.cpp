// A* over world states. The heuristic splits the goal into conditions on single objects (an
// action moves one object only, so the sum of each object's own shortest way is admissible), and
// the same split explains most goals that cannot be met before any search.
#include "core/plan/symbolic_planner.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace sb {
namespace {

constexpr int kInfinity = INT_MAX / 4;

// A condition on one object: the object is (or is not) at a region, in the pot, poured, held.
struct Literal {
    GoalPredicate predicate = GoalPredicate::At;  // At, In, Poured or Holding
    int region = -1;
    bool negated = false;
};

// The object as the heuristic sees it: where it is (a region index, kHeld or kNowhere), and
// whether it was poured. The pot is its region index.
struct Abstract {
    int location = 0;
    bool poured = false;
};

constexpr int kHeldOffset = 0;     // location = regions + kHeldOffset
constexpr int kNowhereOffset = 1;  // placed outside every region: nothing can pick it

bool literalHolds(const KitchenScene& scene, const Literal& l, const Abstract& a) {
    const int regions = static_cast<int>(scene.regions.size());
    bool v = false;
    switch (l.predicate) {
        case GoalPredicate::At:
            v = a.location == l.region;
            break;
        case GoalPredicate::In:
            v = a.location == scene.potRegion();
            break;
        case GoalPredicate::Poured:
            v = a.poured;
            break;
        case GoalPredicate::Holding:
            v = a.location == regions + kHeldOffset;
            break;
        default:
            break;
    }
    return v != l.negated;
}

// An order both of whose sides are plain conditions on the same object.
struct LocalOrder {
    int order = -1;  // index into goal.orders, the bit in Node::seen
    Literal first;
    Literal then;
};

// Per object: its literals, its local orders, and the table of shortest ways to meet them from
// every (abstract state, local order bits).
struct ObjectGoal {
    std::vector<Literal> literals;
    std::vector<LocalOrder> orders;
    std::vector<int> distance;  // index: (location * 2 + poured) << orders.size() | bits
};

bool isLiteralPredicate(GoalPredicate p) {
    return p == GoalPredicate::At || p == GoalPredicate::In || p == GoalPredicate::Poured ||
           p == GoalPredicate::Holding;
}

Abstract abstractOf(const KitchenScene& scene, const WorldState& state, int object) {
    const ObjectState& o = state.objects[object];
    const int regions = static_cast<int>(scene.regions.size());
    Abstract a;
    a.poured = o.poured;
    if (o.status == ObjectStatus::Held) {
        a.location = regions + kHeldOffset;
    } else if (o.status == ObjectStatus::InPot) {
        a.location = scene.potRegion();
    } else {
        const int r = regionOf(scene, state, object);
        a.location = r >= 0 ? r : regions + kNowhereOffset;
    }
    return a;
}

bool goesIntoPot(const SceneObject& o) { return o.has("ingredient") && !o.has("pourable"); }

// Where one action can take the object, on its own (no blocking, no full regions).
std::vector<Abstract> abstractMoves(const KitchenScene& scene, int object, const Abstract& a) {
    const int regions = static_cast<int>(scene.regions.size());
    const int pot = scene.potRegion();
    const SceneObject& obj = scene.objects[object];
    std::vector<Abstract> out;
    if (a.location < regions && a.location != pot) {
        out.push_back({regions + kHeldOffset, a.poured});
    } else if (a.location == regions + kHeldOffset) {
        for (int r = 0; r < regions; ++r) {
            if (r != pot || goesIntoPot(obj)) out.push_back({r, a.poured});
        }
        if (pot >= 0 && obj.has("pourable") && !a.poured) out.push_back({a.location, true});
    }
    return out;
}

// Order bits after entering `a`, or -1 when a local order breaks there.
int enterBits(const KitchenScene& scene, const ObjectGoal& g, const Abstract& a, int bits) {
    for (std::size_t k = 0; k < g.orders.size(); ++k) {
        if (bits & (1 << k)) continue;
        if (literalHolds(scene, g.orders[k].then, a)) return -1;
        if (literalHolds(scene, g.orders[k].first, a)) bits |= 1 << k;
    }
    return bits;
}

// Shortest ways to the object's literals from every abstract state, by relaxing until stable
// (a few dozen states).
void fillDistances(const KitchenScene& scene, int object, ObjectGoal& g) {
    const int locations = static_cast<int>(scene.regions.size()) + 2;
    const int bitCount = static_cast<int>(g.orders.size());
    const int size = (locations * 2) << bitCount;
    g.distance.assign(size, kInfinity);
    const auto index = [&](const Abstract& a, int bits) {
        return ((a.location * 2 + (a.poured ? 1 : 0)) << bitCount) | bits;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (int loc = 0; loc < locations; ++loc) {
            for (int p = 0; p < 2; ++p) {
                const Abstract a{loc, p == 1};
                for (int bits = 0; bits < (1 << bitCount); ++bits) {
                    int best = g.distance[index(a, bits)];
                    const bool done =
                        std::all_of(g.literals.begin(), g.literals.end(),
                                    [&](const Literal& l) { return literalHolds(scene, l, a); });
                    if (done) best = 0;
                    for (const Abstract& next : abstractMoves(scene, object, a)) {
                        const int nb = enterBits(scene, g, next, bits);
                        if (nb >= 0) best = std::min(best, 1 + g.distance[index(next, nb)]);
                    }
                    if (best < g.distance[index(a, bits)]) {
                        g.distance[index(a, bits)] = best;
                        changed = true;
                    }
                }
            }
        }
    }
}

Literal literalOf(const GoalCondition& c) { return {c.predicate, c.region, c.negated}; }

std::string literalText(const KitchenScene& scene, int object, const Literal& l) {
    GoalCondition c;
    c.predicate = l.predicate;
    c.object = object;
    c.region = l.predicate == GoalPredicate::Holding ? -1 : l.region;
    c.negated = l.negated;
    return conditionText(scene, c);
}

// The goal split per object. Conditions on several objects become one literal per object
// (empty, hand-empty, every); the few that do not split (not hand-empty, not empty) are left to
// the search.
std::vector<ObjectGoal> splitGoal(const KitchenScene& scene, const WorldState& start,
                                  const Goal& goal) {
    std::vector<ObjectGoal> out(scene.objects.size());
    const int pot = scene.potRegion();
    std::vector<int> present;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (start.objects[i].status != ObjectStatus::Absent) present.push_back(int(i));
    }
    for (const GoalCondition& c : goal.conditions) {
        if (!c.property.empty()) {
            for (const int o : quantifiedObjects(scene, start, c.property))
                out[o].literals.push_back(literalOf(c));
        } else if (c.predicate == GoalPredicate::HandEmpty && !c.negated) {
            for (const int o : present)
                out[o].literals.push_back({GoalPredicate::Holding, -1, true});
        } else if (c.predicate == GoalPredicate::Empty && !c.negated) {
            for (const int o : present) {
                if (c.region == pot) {
                    out[o].literals.push_back({GoalPredicate::In, pot, true});
                } else {
                    out[o].literals.push_back({GoalPredicate::At, c.region, true});
                }
            }
        } else if (isLiteralPredicate(c.predicate)) {
            out[c.object].literals.push_back(literalOf(c));
        }
    }
    for (std::size_t k = 0; k < goal.orders.size(); ++k) {
        const GoalOrder& o = goal.orders[k];
        const bool local = o.first.property.empty() && o.then.property.empty() &&
                           isLiteralPredicate(o.first.predicate) &&
                           isLiteralPredicate(o.then.predicate) && o.first.object == o.then.object;
        if (local && out[o.first.object].orders.size() < 8) {
            out[o.first.object].orders.push_back(
                {static_cast<int>(k), literalOf(o.first), literalOf(o.then)});
        }
    }
    for (std::size_t i = 0; i < out.size(); ++i) fillDistances(scene, static_cast<int>(i), out[i]);
    return out;
}

int localBits(const ObjectGoal& g, std::uint32_t seen) {
    int bits = 0;
    for (std::size_t k = 0; k < g.orders.size(); ++k) {
        if (seen & (1U << g.orders[k].order)) bits |= 1 << k;
    }
    return bits;
}

int objectDistance(const ObjectGoal& g, const Abstract& a, std::uint32_t seen) {
    const int bitCount = static_cast<int>(g.orders.size());
    return g.distance[((a.location * 2 + (a.poured ? 1 : 0)) << bitCount) | localBits(g, seen)];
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
        if (l.predicate == GoalPredicate::In && !l.negated && !goesIntoPot(obj))
            return what + " cannot hold: only solid ingredients go into the pot (" + obj.name +
                   " is poured instead)";
        if (a.location == int(scene.regions.size()) + kNowhereOffset)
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
    const std::vector<ObjectGoal> goals = splitGoal(scene, start, goal);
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
