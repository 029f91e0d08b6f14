// The kitchen's state: object poses, what is held, pot contents; and its symbolic predicates.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/scene.h"

namespace sb {

enum class ObjectStatus : std::uint8_t {
    Placed,  // resting on a support
    Held,    // in the gripper
    InPot,   // inside the container region's fixture
    Absent,  // not in this world (demonstrator worlds leave out objects they do not need)
};

struct ObjectState {
    Pose pose;  // world pose of the object frame (bottom center)
    ObjectStatus status = ObjectStatus::Placed;
    bool poured = false;  // its contents went into the pot
};

// Plain data, a few hundred bytes: copy it freely to branch a plan. Indices follow
// scene.objects. Meaningful only together with the scene it was made from.
struct WorldState {
    std::vector<ObjectState> objects;
    int held = -1;    // index of the held object, -1 = hand empty
    Pose heldOffset;  // pose of the held object in the tool (TCP) frame

    bool handEmpty() const { return held < 0; }
};

// The scene's initial placement; hand empty unless a placement is held.
WorldState initialState(const KitchenScene& scene);

// The canonical held pose: grasp point at the tool point, upright, gripper at home orientation.
Pose canonicalHeldOffset(const KitchenScene& scene, int object);
// `s` with `object` held at the canonical offset, the gripper at home.
void holdAtHome(const KitchenScene& scene, WorldState& s, int object);

// The scene whose initial state is `state`: absent objects left out, a held object held at
// home (`state` must hold it at the canonical offset, as demos start), each placed object at its
// position (in the region it stands in), pot contents in the pot. What poured is not kept.
KitchenScene sceneAt(const KitchenScene& scene, const WorldState& state);

// The scene with `object` moved to a free spot in `region` (the middle of its demo area if
// free, else the free spot nearest it), or held at home when region is -1. Throws sb::Error
// naming the object and region when no spot is free.
KitchenScene placeObject(const KitchenScene& scene, int object, int region);

enum class Predicate : std::uint8_t { At, Holding, In, Poured, Blocked, HandEmpty };

// One true fact. object and region are indices (-1 where the predicate has none).
struct Fact {
    Predicate predicate = Predicate::HandEmpty;
    int object = -1;
    int region = -1;

    auto operator<=>(const Fact&) const = default;
};

// Every true fact, sorted; facts not listed are false.
struct SymbolicState {
    std::vector<Fact> facts;

    bool holds(const Fact& f) const;
};

struct SymbolicDiff {
    std::vector<Fact> added;    // true after, false before
    std::vector<Fact> removed;  // true before, false after

    bool empty() const { return added.empty() && removed.empty(); }
};

// Region whose volume holds the object's base point (containers excluded: objects there are
// `in`), -1 if none or not placed.
int regionOf(const KitchenScene& scene, const WorldState& state, int object);

// Predicates. at: placed inside the region's volume. in / poured: into the pot. blocked: another
// placed object stands between this one and the opening of its front-approach region, close
// enough sideways that the gripper's way in would meet it.
bool at(const KitchenScene& scene, const WorldState& state, int object, int region);
bool holding(const WorldState& state, int object);
bool inPot(const WorldState& state, int object);
bool poured(const WorldState& state, int object);
bool blocked(const KitchenScene& scene, const WorldState& state, int object);
// The object standing in front of `object`, or -1.
int blocker(const KitchenScene& scene, const WorldState& state, int object);

SymbolicState symbolicState(const KitchenScene& scene, const WorldState& state);
SymbolicDiff difference(const SymbolicState& before, const SymbolicState& after);

// "at(tomato, left of stove)", "holding(milk)", "in(potato, pot)", "poured(oil bottle, pot)",
// "blocked(oil bottle)", "hand-empty".
std::string factText(const KitchenScene& scene, const Fact& fact);
// One fact per line.
std::string symbolicText(const KitchenScene& scene, const SymbolicState& state);
// "+ fact" / "- fact" lines; "(no change)" when empty.
std::string diffText(const KitchenScene& scene, const SymbolicDiff& diff);
// Each object with its status and position, then the facts.
std::string worldText(const KitchenScene& scene, const WorldState& state);

}  // namespace sb
