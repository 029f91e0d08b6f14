// The goal split per object and the per-object tables of the planner's heuristic: an action moves
// one object only, so the sum over objects of each one's own shortest way (and of each one's
// fewest side effects) is a lower bound for the whole kitchen.
#include "core/plan/object_goal.h"

#include <algorithm>

namespace sb::object_goal {
namespace {

// Where one action can take the object, on its own (no blocking, no full regions).
std::vector<Abstract> abstractMoves(const KitchenScene& scene, int object, const Abstract& a) {
    const int regions = static_cast<int>(scene.regions.size());
    const int pot = scene.potRegion();
    const SceneObject& obj = scene.objects[object];
    std::vector<Abstract> out;
    if (a.location < regions && a.location != pot) {
        out.push_back({heldLocation(scene), a.poured});
    } else if (a.location == heldLocation(scene)) {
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

Abstract placeOf(int index) { return {index / 2, index % 2 == 1}; }

// Shortest ways to the object's literals from every place, by relaxing until stable (a few
// dozen states).
void fillDistances(const KitchenScene& scene, int object, ObjectGoal& g) {
    const int bitCount = static_cast<int>(g.orders.size());
    g.distance.assign(placeCount(scene) << bitCount, kInfinity);
    const auto index = [&](const Abstract& a, int bits) {
        return (placeIndex(a) << bitCount) | bits;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (int p = 0; p < placeCount(scene); ++p) {
            const Abstract a = placeOf(p);
            const bool done = literalsHold(scene, g, a);
            for (int bits = 0; bits < (1 << bitCount); ++bits) {
                int best = done ? 0 : g.distance[index(a, bits)];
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

// The fewest side effects of a place meeting the literals that the object can still reach from
// each place (orders aside), by relaxing until stable.
void fillLeastSideEffects(const KitchenScene& scene, int object, ObjectGoal& g) {
    g.leastSideEffects.assign(placeCount(scene), kNoFinalPlace);
    for (bool changed = true; changed;) {
        changed = false;
        for (int p = 0; p < placeCount(scene); ++p) {
            const Abstract a = placeOf(p);
            SideEffectCost best = g.leastSideEffects[p];
            if (literalsHold(scene, g, a)) best = std::min(best, sideEffectCost(scene, g, a));
            for (const Abstract& next : abstractMoves(scene, object, a))
                best = std::min(best, g.leastSideEffects[placeIndex(next)]);
            if (best < g.leastSideEffects[p]) {
                g.leastSideEffects[p] = best;
                changed = true;
            }
        }
    }
}

Literal literalOf(const GoalCondition& c) { return {c.predicate, c.region, c.negated}; }

void addConditions(const KitchenScene& scene, const WorldState& start, const Goal& goal,
                   std::vector<ObjectGoal>& out) {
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
}

void addLocalOrders(const Goal& goal, std::vector<ObjectGoal>& out) {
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
}

// What the goal asks of the object beyond where it may end: for side effects.
void addWishes(const KitchenScene& scene, const Goal& goal, ObjectGoal& g) {
    const int pot = scene.potRegion();
    for (const Literal& l : g.literals) {
        if (l.negated) continue;
        if (l.predicate == GoalPredicate::In ||
            (l.predicate == GoalPredicate::At && l.region == pot))
            g.wantsPot = true;
        if (l.predicate == GoalPredicate::Poured) g.wantsPoured = true;
    }
    g.mustChange = !literalsHold(scene, g, g.start);
    g.mayBeHeld = std::any_of(goal.conditions.begin(), goal.conditions.end(), [](const auto& c) {
        return c.predicate == GoalPredicate::HandEmpty && c.negated;
    });
}

int localBits(const ObjectGoal& g, std::uint32_t seen) {
    int bits = 0;
    for (std::size_t k = 0; k < g.orders.size(); ++k) {
        if (seen & (1U << g.orders[k].order)) bits |= 1 << k;
    }
    return bits;
}

}  // namespace

int heldLocation(const KitchenScene& scene) { return static_cast<int>(scene.regions.size()); }
int nowhereLocation(const KitchenScene& scene) {
    return static_cast<int>(scene.regions.size()) + 1;
}
int placeCount(const KitchenScene& scene) {
    return (static_cast<int>(scene.regions.size()) + 2) * 2;
}

Abstract abstractOf(const KitchenScene& scene, const WorldState& state, int object) {
    const ObjectState& o = state.objects[object];
    Abstract a;
    a.poured = o.poured;
    if (o.status == ObjectStatus::Held) {
        a.location = heldLocation(scene);
    } else if (o.status == ObjectStatus::InPot) {
        a.location = scene.potRegion();
    } else {
        const int r = regionOf(scene, state, object);
        a.location = r >= 0 ? r : nowhereLocation(scene);
    }
    return a;
}

bool literalHolds(const KitchenScene& scene, const Literal& l, const Abstract& a) {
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
            v = a.location == heldLocation(scene);
            break;
        default:
            break;
    }
    return v != l.negated;
}

bool literalsHold(const KitchenScene& scene, const ObjectGoal& g, const Abstract& a) {
    return std::all_of(g.literals.begin(), g.literals.end(),
                       [&](const Literal& l) { return literalHolds(scene, l, a); });
}

bool isLiteralPredicate(GoalPredicate p) {
    return p == GoalPredicate::At || p == GoalPredicate::In || p == GoalPredicate::Poured ||
           p == GoalPredicate::Holding;
}

bool goesIntoPot(const SceneObject& o) { return o.has("ingredient") && !o.has("pourable"); }

std::vector<ObjectGoal> splitGoal(const KitchenScene& scene, const WorldState& start,
                                  const Goal& goal) {
    std::vector<ObjectGoal> out(scene.objects.size());
    addConditions(scene, start, goal, out);
    addLocalOrders(goal, out);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const int object = static_cast<int>(i);
        out[i].start = abstractOf(scene, start, object);
        addWishes(scene, goal, out[i]);
        fillDistances(scene, object, out[i]);
        fillLeastSideEffects(scene, object, out[i]);
    }
    return out;
}

int objectDistance(const ObjectGoal& g, const Abstract& a, std::uint32_t seen) {
    const int bitCount = static_cast<int>(g.orders.size());
    return g.distance[(placeIndex(a) << bitCount) | localBits(g, seen)];
}

SideEffectCost sideEffectCost(const KitchenScene& scene, const ObjectGoal& g,
                              const Abstract& place) {
    SideEffectCost c;
    const int pot = scene.potRegion();
    if (place.location != g.start.location) {
        if (place.location == pot) {
            if (!g.wantsPot) ++c.irreversible;
        } else if (!g.mustChange && !(g.mayBeHeld && place.location == heldLocation(scene))) {
            ++c.moved;
        }
    }
    if (place.poured && !g.start.poured && !g.wantsPoured) ++c.irreversible;
    return c;
}

}  // namespace sb::object_goal
