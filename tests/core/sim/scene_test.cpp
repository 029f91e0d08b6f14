// Tests of the kitchen scene file reader and every scene error it reports.
#include "core/sim/scene.h"

#include <gtest/gtest.h>

#include "core/util/diagnostic.h"
#include "core/sim/world_state.h"
#include "sim_test_util.h"

namespace sb {
namespace {

using nlohmann::json;

// The diagnostic thrown for this document; fails the test if nothing was thrown.
Diagnostic errorFor(const json& doc) {
    try {
        test::parseEdited(doc);
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "no error for the edited scene";
    return {};
}

TEST(Scene, DefaultKitchenHasThePapersContents) {
    const KitchenScene& s = test::kitchen();
    EXPECT_EQ(s.name, "kitchen");
    for (const char* o :
         {"tomato", "potato", "lemon", "pepper", "salt", "oil bottle", "bean can", "milk"}) {
        EXPECT_GE(s.findObject(o), 0) << o;
    }
    for (const char* r :
         {"left cupboard", "right cupboard", "left of stove", "right of stove", "pot"}) {
        EXPECT_GE(s.findRegion(r), 0) << r;
    }
    for (const char* f :
         {"counter", "stove", "pot", "left cupboard shelf", "right cupboard back"}) {
        EXPECT_GE(s.findFixture(f), 0) << f;
    }
    EXPECT_EQ(s.regions[s.potRegion()].name, "pot");
    EXPECT_EQ(s.initial.size(), s.objects.size());
    EXPECT_TRUE(s.objects[s.findObject("lemon")].has("sour"));
    EXPECT_TRUE(s.objects[s.findObject("oil bottle")].has("pourable"));
    EXPECT_FALSE(s.objects[s.findObject("tomato")].has("pourable"));
    const Region& left = s.regions[s.findRegion("left cupboard")];
    EXPECT_EQ(left.approach, Approach::Front);
    EXPECT_EQ(left.slotPositions.count("front"), 1U);
    EXPECT_EQ(left.slotPositions.count("back"), 1U);
    EXPECT_NEAR(s.robot.base.position.z(), 0.90, 1e-12);
    EXPECT_NEAR(s.robot.home.orientation.norm(), 1.0, 1e-12);
}

TEST(Scene, EverythingTheRobotMustReachIsWellInsideItsReach) {
    // The bundled UR10 reaches about 1.3 m; regions stay within 1.1 m of its base.
    const KitchenScene& s = test::kitchen();
    const Eigen::Isometry3d toBase = s.baseToWorld().inverse();
    for (const Region& r : s.regions) {
        for (double sx : {-0.5, 0.5}) {
            for (double sy : {-0.5, 0.5}) {
                const Eigen::Vector3d c(r.center.x() + sx * r.size.x(),
                                        r.center.y() + sy * r.size.y(), r.support);
                EXPECT_LT((toBase * c).norm(), 1.1) << r.name;
            }
        }
    }
}

TEST(Scene, ColorsAcceptHexAndTriples) {
    json doc = test::kitchenJson();
    doc["fixtures"][0]["color"] = {0.25, 0.5, 1.0};
    doc["fixtures"][1]["color"] = "#ff0080";
    const KitchenScene s = test::parseEdited(doc);
    EXPECT_FLOAT_EQ(s.fixtures[0].color[1], 0.5F);
    EXPECT_FLOAT_EQ(s.fixtures[1].color[0], 1.0F);
    EXPECT_NEAR(s.fixtures[1].color[2], 128.0F / 255.0F, 1e-6);
}

TEST(Scene, SyntaxErrorGivesLineAndColumn) {
    try {
        parseScene("{\n  \"format\": \"skillbench-scene\",\n  \"version\" 1\n}\n", "bad.json");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().file, "bad.json");
        EXPECT_EQ(e.diagnostic().line, 3);
        EXPECT_GT(e.diagnostic().column, 0);
    }
}

TEST(Scene, UnknownRegionNamesTheField) {
    json doc = test::kitchenJson();
    doc["placement"][0]["region"] = "left cupbord";
    const Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "placement[0].region");
    EXPECT_NE(d.message.find("unknown region 'left cupbord'"), std::string::npos) << d.message;
    EXPECT_EQ(d.file, "edited.json");
}

TEST(Scene, UnknownPropertyNamesTheFieldAndTheKnownOnes) {
    json doc = test::kitchenJson();
    doc["objects"][2]["properties"] = {"sour", "sweet"};
    const Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "objects[2].properties[1]");
    EXPECT_NE(d.message.find("unknown property 'sweet'"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("pourable"), std::string::npos) << d.message;
}

TEST(Scene, OverlappingObjectsAreAnError) {
    json doc = test::kitchenJson();
    for (json& p : doc["placement"]) {
        if (p["object"] == "lemon") p["slot"] = "a";  // tomato stands there
    }
    const Diagnostic d = errorFor(doc);
    EXPECT_NE(d.field.find("lemon"), std::string::npos) << d.field;
    EXPECT_NE(d.message.find("overlaps object 'tomato'"), std::string::npos) << d.message;
}

TEST(Scene, ObjectInsideAFixtureIsAnError) {
    json doc = test::kitchenJson();
    for (json& p : doc["placement"]) {
        if (p["object"] == "salt") p["position"] = {0.50, 0.43}, p.erase("slot");
    }
    const Diagnostic d = errorFor(doc);
    EXPECT_NE(d.message.find("overlaps fixture 'left cupboard inner wall'"), std::string::npos)
        << d.message;
}

TEST(Scene, ObjectOnNoSupportIsAnError) {
    json doc = test::kitchenJson();
    for (json& p : doc["placement"]) {
        if (p["object"] == "tomato") p = {{"object", "tomato"}, {"position", {0.30, 0.0, 1.00}}};
    }
    const Diagnostic d = errorFor(doc);
    EXPECT_NE(d.field.find("tomato"), std::string::npos) << d.field;
    EXPECT_NE(d.message.find("no support"), std::string::npos) << d.message;
}

TEST(Scene, ExplicitPositionOnASupportIsFine) {
    json doc = test::kitchenJson();
    for (json& p : doc["placement"]) {
        if (p["object"] == "tomato") p = {{"object", "tomato"}, {"position", {0.30, 0.0, 0.90}}};
    }
    const KitchenScene s = test::parseEdited(doc);
    EXPECT_EQ(s.initial[s.findObject("tomato")].region, -1);
}

TEST(Scene, RegionOutsideTheWorkspaceIsAnError) {
    json doc = test::kitchenJson();
    doc["regions"][2]["center"] = {1.5, 0.27};
    doc["regions"][2].erase("slots");
    doc["regions"][2].erase("demoArea");
    doc["placement"][4] = {
        {"object", "tomato"}, {"region", "right of stove"}, {"position", {0.6, -0.32}}};
    doc["placement"][5] = {
        {"object", "lemon"}, {"region", "right of stove"}, {"position", {0.6, -0.22}}};
    const Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "regions[2]");
    EXPECT_NE(d.message.find("outside the robot workspace"), std::string::npos) << d.message;
}

TEST(Scene, RegionBeyondReachIsAnError) {
    json doc = test::kitchenJson();
    doc["robot"]["workspace"]["reach"] = 0.8;
    const Diagnostic d = errorFor(doc);
    EXPECT_NE(d.message.find("out of the robot's reach"), std::string::npos) << d.message;
}

TEST(Scene, MissingAndMistypedFieldsAreNamed) {
    json doc = test::kitchenJson();
    doc["objects"][1].erase("grasp");
    Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "objects[1].grasp");
    EXPECT_EQ(d.message, "missing field");

    doc = test::kitchenJson();
    doc["fixtures"][0]["size"] = "big";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "fixtures[0].size");
    EXPECT_NE(d.message.find("array of 3 numbers"), std::string::npos);

    doc = test::kitchenJson();
    doc["objects"][0]["shape"] = "sphere";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "objects[0].shape");

    doc = test::kitchenJson();
    doc["placement"][0]["slot"] = "middle";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "placement[0].slot");

    doc = test::kitchenJson();
    doc["regions"][0]["approach"] = "sideways";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "regions[0].approach");

    doc = test::kitchenJson();
    doc["format"] = "something-else";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "format");
}

TEST(Scene, DuplicatesAndUnplacedObjectsAreErrors) {
    json doc = test::kitchenJson();
    doc["objects"][1]["name"] = "tomato";
    Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "objects[1].name");
    EXPECT_NE(d.message.find("duplicate object"), std::string::npos);

    doc = test::kitchenJson();
    doc["placement"].erase(doc["placement"].begin());
    d = errorFor(doc);
    EXPECT_NE(d.message.find("'salt' has no placement"), std::string::npos) << d.message;
}

TEST(Scene, ObjectTooWideForTheGripperIsAnError) {
    json doc = test::kitchenJson();
    doc["objects"][0]["radius"] = 0.05;
    const Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "objects[0]");
    EXPECT_NE(d.message.find("too wide"), std::string::npos) << d.message;
}

TEST(Scene, WrittenSceneReadsBackTheSame) {
    const KitchenScene& scene = test::kitchen();
    const std::string text = sceneJsonText(scene);
    const KitchenScene back = parseScene(text, "written.json");
    EXPECT_EQ(sceneJsonText(back), text);
    ASSERT_EQ(back.fixtures.size(), scene.fixtures.size());
    ASSERT_EQ(back.regions.size(), scene.regions.size());
    ASSERT_EQ(back.initial.size(), scene.initial.size());
    for (std::size_t i = 0; i < scene.initial.size(); ++i) {
        EXPECT_EQ(back.initial[i].region, scene.initial[i].region);
        EXPECT_LT((back.initial[i].pose.position - scene.initial[i].pose.position).norm(), 1e-12);
    }
    for (std::size_t i = 0; i < scene.regions.size(); ++i) {
        EXPECT_EQ(back.regions[i].slotPositions, scene.regions[i].slotPositions);
        EXPECT_EQ(back.regions[i].demoSize, scene.regions[i].demoSize);
        EXPECT_EQ(back.regions[i].container, scene.regions[i].container);
    }
    EXPECT_EQ(back.fixtures[0].color, scene.fixtures[0].color);
    EXPECT_EQ(back.objects.back().properties, scene.objects.back().properties);
}

TEST(Scene, AHeldPlacementStartsInTheGripperAtHome) {
    json doc = test::kitchenJson();
    doc["placement"][0] = {{"object", "salt"}, {"held", true}};
    const KitchenScene scene = test::parseEdited(doc);
    const int salt = scene.findObject("salt");
    const WorldState s = initialState(scene);
    EXPECT_EQ(s.held, salt);
    EXPECT_EQ(s.objects[salt].status, ObjectStatus::Held);
    const Eigen::Vector3d grasp = s.objects[salt].pose.position + scene.objects[salt].grasp;
    EXPECT_LT((grasp - scene.robot.home.position).norm(), 1e-9);
    EXPECT_TRUE(symbolicState(scene, s).holds({Predicate::Holding, salt, -1}));
    // And it is written back as held.
    EXPECT_EQ(initialState(parseScene(sceneJsonText(scene), "w.json")).held, salt);

    doc["placement"][1] = {{"object", "tomato"}, {"held", true}};
    const Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "placement[1].held");
    EXPECT_NE(d.message.find("'salt' is held already"), std::string::npos) << d.message;
}

TEST(Scene, SceneAtAWorldKeepsWhereObjectsStoodAndLeavesOutAbsentOnes) {
    const KitchenScene& kitchen = test::kitchen();
    WorldState s = initialState(kitchen);
    const int salt = kitchen.findObject("salt"), tomato = kitchen.findObject("tomato");
    s.objects[tomato].status = ObjectStatus::Absent;
    holdAtHome(kitchen, s, salt);
    const int lemon = kitchen.findObject("lemon");
    s.objects[lemon].pose.position.x() += 0.01;
    const KitchenScene at = parseScene(sceneJsonText(sceneAt(kitchen, s)), "at.json");
    EXPECT_EQ(at.objects.size(), kitchen.objects.size() - 1);
    EXPECT_LT(at.findObject("tomato"), 0);
    const WorldState back = initialState(at);
    EXPECT_EQ(back.held, at.findObject("salt"));
    EXPECT_LT((back.objects[at.findObject("lemon")].pose.position - s.objects[lemon].pose.position)
                  .norm(),
              1e-12);
    EXPECT_EQ(at.initial[at.findObject("lemon")].region, kitchen.findRegion("left of stove"));
}

TEST(Scene, MissingFileIsAnInputError) {
    EXPECT_THROW(loadScene("/nonexistent/kitchen.json"), InputError);
}

}  // namespace
}  // namespace sb
