// Tests of the world state and every symbolic predicate.
#include "core/sim/world_state.h"

#include <gtest/gtest.h>

#include <type_traits>

#include "sim_test_util.h"

namespace sb {
namespace {

class WorldStateTest : public ::testing::Test {
protected:
    const KitchenScene& scene = test::kitchen();
    WorldState state = initialState(scene);
    int obj(const char* name) const { return scene.findObject(name); }
    int region(const char* name) const { return scene.findRegion(name); }
    Fact fact(Predicate p, const char* o = nullptr, const char* r = nullptr) const {
        return {p, o ? obj(o) : -1, r ? region(r) : -1};
    }
};

TEST_F(WorldStateTest, InitialPlacementGivesAtFacts) {
    EXPECT_TRUE(at(scene, state, obj("salt"), region("left cupboard")));
    EXPECT_TRUE(at(scene, state, obj("milk"), region("right cupboard")));
    EXPECT_TRUE(at(scene, state, obj("tomato"), region("left of stove")));
    EXPECT_TRUE(at(scene, state, obj("pepper"), region("right of stove")));
    EXPECT_FALSE(at(scene, state, obj("tomato"), region("right of stove")));
    EXPECT_TRUE(state.handEmpty());
}

TEST_F(WorldStateTest, BackObjectIsBlockedByTheFrontOne) {
    EXPECT_TRUE(blocked(scene, state, obj("oil bottle")));
    EXPECT_EQ(blocker(scene, state, obj("oil bottle")), obj("salt"));
    EXPECT_FALSE(blocked(scene, state, obj("salt")));
    EXPECT_TRUE(blocked(scene, state, obj("milk")));
    // Counter regions are reached from above: nothing there is blocked.
    EXPECT_FALSE(blocked(scene, state, obj("lemon")));
    // Moved aside (out of the gripper's corridor), the front object no longer blocks.
    state.objects[obj("salt")].status = ObjectStatus::Absent;
    EXPECT_FALSE(blocked(scene, state, obj("oil bottle")));
}

TEST_F(WorldStateTest, HoldingInPouredAndHandEmpty) {
    const int tomato = obj("tomato"), oil = obj("oil bottle");
    state.held = oil;
    state.objects[oil].status = ObjectStatus::Held;
    state.objects[oil].poured = true;
    state.objects[tomato].status = ObjectStatus::InPot;
    EXPECT_TRUE(holding(state, oil));
    EXPECT_FALSE(holding(state, tomato));
    EXPECT_FALSE(state.handEmpty());
    EXPECT_TRUE(inPot(state, tomato));
    EXPECT_TRUE(poured(state, oil));
    // Held or in the pot: at no region.
    EXPECT_EQ(regionOf(scene, state, oil), -1);
    EXPECT_EQ(regionOf(scene, state, tomato), -1);
    // The salt is no longer in front of anything.
    EXPECT_FALSE(blocked(scene, state, obj("salt")));

    const SymbolicState s = symbolicState(scene, state);
    EXPECT_TRUE(s.holds(fact(Predicate::Holding, "oil bottle")));
    EXPECT_TRUE(s.holds(fact(Predicate::Poured, "oil bottle", "pot")));
    EXPECT_TRUE(s.holds(fact(Predicate::In, "tomato", "pot")));
    EXPECT_FALSE(s.holds(fact(Predicate::HandEmpty)));
    EXPECT_FALSE(s.holds(fact(Predicate::At, "tomato", "left of stove")));
}

TEST_F(WorldStateTest, SymbolicTextAndDifference) {
    const SymbolicState before = symbolicState(scene, state);
    EXPECT_TRUE(before.holds(fact(Predicate::HandEmpty)));
    const std::string text = symbolicText(scene, before);
    EXPECT_NE(text.find("at(tomato, left of stove)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("blocked(oil bottle)\n"), std::string::npos) << text;
    EXPECT_NE(text.find("hand-empty\n"), std::string::npos) << text;

    WorldState after = state;  // copies are independent
    const int salt = obj("salt");
    after.held = salt;
    after.objects[salt].status = ObjectStatus::Held;
    EXPECT_EQ(state.objects[salt].status, ObjectStatus::Placed);

    const SymbolicDiff d = difference(before, symbolicState(scene, after));
    const std::string dt = diffText(scene, d);
    EXPECT_NE(dt.find("+ holding(salt)"), std::string::npos) << dt;
    EXPECT_NE(dt.find("- at(salt, left cupboard)"), std::string::npos) << dt;
    EXPECT_NE(dt.find("- blocked(oil bottle)"), std::string::npos) << dt;
    EXPECT_NE(dt.find("- hand-empty"), std::string::npos) << dt;
    EXPECT_EQ(d.added.size(), 1U);
    EXPECT_EQ(d.removed.size(), 3U);
    EXPECT_TRUE(difference(before, before).empty());
}

TEST_F(WorldStateTest, WorldTextListsEveryObject) {
    const std::string text = worldText(scene, state);
    for (const SceneObject& o : scene.objects) {
        EXPECT_NE(text.find(o.name + ": placed at ("), std::string::npos) << o.name;
    }
}

TEST_F(WorldStateTest, CopyIsCheap) {
    static_assert(std::is_nothrow_move_constructible_v<WorldState>);
    EXPECT_LT(sizeof(ObjectState) * state.objects.size(), 1024U);
}

}  // namespace
}  // namespace sb
