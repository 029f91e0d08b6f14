// A goal split into conditions on single objects, and each object's place as the symbolic
// planner's heuristic and the side-effect count see it (the region it is at, the pot, the hand or
// nowhere, and whether it was poured). Shared by symbolic_planner.cpp and side_effects.cpp.
#pragma once

#include <climits>
#include <compare>
#include <cstdint>
#include <vector>

#include "core/plan/goal.h"
#include "core/sim/scene.h"
#include "core/sim/world_state.h"

namespace sb::object_goal {

constexpr int kInfinity = INT_MAX / 4;

// A condition on one object: the object is (or is not) at a region, in the pot, poured, held.
struct Literal {
    GoalPredicate predicate = GoalPredicate::At;  // At, In, Poured or Holding
    int region = -1;
    bool negated = false;
};

// Where the object is: a region index (the pot is its region index), heldLocation(scene) or
// nowhereLocation(scene) (placed outside every region, or absent: nothing can pick it); and
// whether it was poured.
struct Abstract {
    int location = 0;
    bool poured = false;

    bool operator==(const Abstract&) const = default;
};

int heldLocation(const KitchenScene& scene);
int nowhereLocation(const KitchenScene& scene);
// Abstract places are numbered 0 .. placeCount - 1 by placeIndex.
int placeCount(const KitchenScene& scene);
inline int placeIndex(const Abstract& a) { return a.location * 2 + (a.poured ? 1 : 0); }

// An irreversible side effect (put into the pot, poured) weighs as much as this many moved objects.
constexpr int kIrreversibleWeight = 2;

// Side effects of one object's final place, or of a whole state. Ordered by weight, then by
// irreversible ones: the planner's order.
struct SideEffectCost {
    int irreversible = 0;
    int moved = 0;

    int weight() const { return kIrreversibleWeight * irreversible + moved; }
    bool operator==(const SideEffectCost&) const = default;
    std::strong_ordering operator<=>(const SideEffectCost& o) const {
        if (weight() != o.weight()) return weight() <=> o.weight();
        return irreversible <=> o.irreversible;
    }
    SideEffectCost& operator+=(const SideEffectCost& o) {
        irreversible += o.irreversible;
        moved += o.moved;
        return *this;
    }
};
constexpr SideEffectCost kNoFinalPlace{kInfinity, kInfinity};

// An order both of whose sides are plain conditions on the same object.
struct LocalOrder {
    int order = -1;  // index into goal.orders, the bit in the planner's order mask
    Literal first;
    Literal then;
};

// Per object: its literals and local orders; what the goal asks of it beyond them (for side
// effects); the table of shortest ways to meet them from every (place, local order bits); and the
// fewest side effects of a final place that meets the literals, reachable from every place.
struct ObjectGoal {
    std::vector<Literal> literals;
    std::vector<LocalOrder> orders;
    Abstract start;             // where the object is in the start state
    bool mustChange = false;    // a literal fails at the start: wherever it ends is the goal's
    bool wantsPot = false;      // the goal puts it into the pot
    bool wantsPoured = false;   // the goal pours it
    bool mayBeHeld = false;     // the goal asks for some object held (not hand-empty)
    std::vector<int> distance;  // index: placeIndex << orders.size() | bits
    std::vector<SideEffectCost> leastSideEffects;  // index: placeIndex
};

Abstract abstractOf(const KitchenScene& scene, const WorldState& state, int object);
bool literalHolds(const KitchenScene& scene, const Literal& l, const Abstract& a);
bool literalsHold(const KitchenScene& scene, const ObjectGoal& g, const Abstract& a);
bool isLiteralPredicate(GoalPredicate p);
// Solid ingredients go into the pot; pourable ones are poured.
bool goesIntoPot(const SceneObject& o);

// The goal split per object, with its tables filled. Conditions on several objects become one
// literal per object (empty, hand-empty, every); the few that do not split (not hand-empty, not
// empty) are left to the search.
std::vector<ObjectGoal> splitGoal(const KitchenScene& scene, const WorldState& start,
                                  const Goal& goal);

// Shortest way to the object's literals from `a` with the orders `seen` so far (bit k: order k).
int objectDistance(const ObjectGoal& g, const Abstract& a, std::uint32_t seen);

// The side effects of the object ending at `place`: moved is 1 when its region (or the hand)
// differs from the start and the goal needs no change of it; irreversible counts going into the
// pot and being poured when the goal asks for neither, even for an object the goal moves.
SideEffectCost sideEffectCost(const KitchenScene& scene, const ObjectGoal& g,
                              const Abstract& place);

}  // namespace sb::object_goal
