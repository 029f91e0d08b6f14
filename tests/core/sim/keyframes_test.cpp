// Tests of authored keyframes: the file and its errors, object-relative keys, the motion and its
// run in the simulator.
#include "core/sim/keyframes.h"

#include <gtest/gtest.h>

#include "core/sim/demonstrator.h"
#include "core/util/diagnostic.h"
#include "core/util/text_file.h"
#include "sim_test_util.h"

namespace sb {
namespace {

using nlohmann::json;

std::filesystem::path pickSaltFile() {
    return std::filesystem::path(SKILLBENCH_TEST_DATA) / "keyframes" / "pick_salt.json";
}

json pickSalt() { return json::parse(readWholeFile(pickSaltFile())); }

Diagnostic errorFor(const json& doc, const KitchenScene& scene = test::kitchen()) {
    try {
        parseKeyframes(doc.dump(2), "keys.json", scene);
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "no error for " << doc.dump();
    return {};
}

TEST(Keyframes, ReadsTheExampleAndWritesItBack) {
    const KitchenScene& scene = test::kitchen();
    const AuthoredDemo demo = loadKeyframes(pickSaltFile(), scene);
    ASSERT_EQ(demo.keys.size(), 7U);
    EXPECT_EQ(demo.label, "pick(left cupboard)");
    EXPECT_EQ(demo.keys[0].position, scene.robot.home.position);
    EXPECT_EQ(demo.keys[1].object, "salt");
    EXPECT_EQ(demo.keys[2].gripper, 1.0);  // open until a key says otherwise
    EXPECT_EQ(demo.keys[3].gripper, 0.0);
    EXPECT_EQ(demo.keys[4].gripper, 0.0);
    EXPECT_TRUE(demo.keys[6].orientation.isApprox(scene.robot.home.orientation));
    const AuthoredDemo back = parseKeyframes(keyframesJsonText(demo), "back.json", scene);
    EXPECT_EQ(back.keys, demo.keys);
    EXPECT_EQ(back.label, demo.label);
}

TEST(Keyframes, ErrorsNameTheLineTheKeyAndWhatExists) {
    const KitchenScene& scene = test::kitchen();
    try {
        parseKeyframes("{\"format\": \"skillbench-keyframes\",\n \"keys\": [,]}", "k.json", scene);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.diagnostic().line, 2);
        EXPECT_GT(e.diagnostic().column, 0);
    }
    json doc = pickSalt();
    doc["keys"][2]["object"] = "salz";
    Diagnostic d = errorFor(doc);
    EXPECT_EQ(d.field, "keys[2].object");
    EXPECT_NE(d.message.find("unknown object 'salz' (the scene has: tomato, potato"),
              std::string::npos)
        << d.message;
    doc = pickSalt();
    doc["keys"][2].erase("object");
    doc["keys"][2]["region"] = "sink";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "keys[2].region");
    EXPECT_NE(d.message.find("left cupboard, right cupboard"), std::string::npos) << d.message;
    doc = pickSalt();
    doc["keys"][3]["time"] = 4.5;
    d = errorFor(doc);
    EXPECT_EQ(d.field, "keys[3].time");
    EXPECT_NE(d.message.find("later than the key before"), std::string::npos) << d.message;
    doc = pickSalt();
    doc["keys"][0]["time"] = 1;
    EXPECT_EQ(errorFor(doc).field, "keys[0].time");
    doc = pickSalt();
    doc["keys"][3]["gripper"] = "half";
    EXPECT_EQ(errorFor(doc).field, "keys[3].gripper");
    doc = pickSalt();
    doc["keys"][3]["gripper"] = 1.5;
    EXPECT_EQ(errorFor(doc).field, "keys[3].gripper");
    doc = pickSalt();
    doc["keys"][1]["position"] = {0.1, 0.2};
    EXPECT_EQ(errorFor(doc).field, "keys[1].position");
    doc = pickSalt();
    doc["label"] = "stir(pot)";
    d = errorFor(doc);
    EXPECT_EQ(d.field, "label");
    EXPECT_NE(d.message.find("known: pick(left cupboard)"), std::string::npos) << d.message;
    doc = pickSalt();
    doc["keys"] = json::array({doc["keys"][0]});
    EXPECT_EQ(errorFor(doc).field, "keys");
    doc = pickSalt();
    doc["format"] = "skillbench-scene";
    EXPECT_EQ(errorFor(doc).field, "format");
}

TEST(Keyframes, AKeyCannotFollowAHeldObject) {
    json scene = test::kitchenJson();
    for (json& p : scene["placement"]) {
        if (p["object"] == "salt") p = {{"object", "salt"}, {"held", true}};
    }
    const KitchenScene holding = test::parseEdited(scene);
    const Diagnostic d = errorFor(pickSalt(), holding);
    EXPECT_EQ(d.field, "keys[1].object");
    EXPECT_NE(d.message.find("'salt' is held at the start"), std::string::npos) << d.message;
    // With something held, the first key's gripper is closed unless it says otherwise.
    json keys = pickSalt();
    for (json& k : keys["keys"]) k.erase("object");
    keys["keys"][0].erase("gripper");
    keys.erase("label");
    EXPECT_EQ(parseKeyframes(keys.dump(), "k.json", holding).keys[0].gripper, 0.0);
}

TEST(Keyframes, RelativeKeysFollowTheirObjectAndTheMotionRunsToItsEffect) {
    const KitchenScene& scene = test::kitchen();
    const AuthoredDemo demo = loadKeyframes(pickSaltFile(), scene);
    WorldState start = initialState(scene);
    const int salt = scene.findObject("salt");
    const Eigen::Vector3d grasp = keyPose(scene, start, demo.keys[2]).translation();
    EXPECT_LT((grasp - (start.objects[salt].pose.position + scene.objects[salt].grasp)).norm(),
              1e-12);
    start.objects[salt].pose.position.y() += 0.02;
    EXPECT_NEAR(keyPose(scene, start, demo.keys[2]).translation().y() - grasp.y(), 0.02, 1e-12);
    EXPECT_EQ(keyPose(scene, start, demo.keys[0]).translation(), scene.robot.home.position);

    const EeTrajectory traj = authoredTrajectory(scene, initialState(scene), demo);
    ASSERT_EQ(traj.size(), 201U);  // 10 s at 20 Hz
    EXPECT_NEAR(traj.samples.back().t, 10.0, 1e-9);
    // Base frame: the base stands 0.9 m above the world origin.
    EXPECT_NEAR(traj.samples.front().position.z(), scene.robot.home.position.z() - 0.9, 1e-9);

    CollisionWorld world(scene);
    const AuthoredRun run = runAuthored(scene, world, demo);
    EXPECT_TRUE(run.trace.success) << run.trace.failure;
    EXPECT_TRUE(symbolicState(scene, run.trace.after).holds({Predicate::Holding, salt, -1}));

    // Without closing the gripper the label's effect is missing, and the run says so.
    AuthoredDemo open = demo;
    for (Keyframe& k : open.keys) k.gripper = 1.0;
    const AuthoredRun failed = runAuthored(scene, world, open);
    EXPECT_FALSE(failed.trace.success);
    EXPECT_NE(failed.trace.failure.find("pick(left cupboard) did not happen"), std::string::npos);
}

// A recorded demo turned into keys moves nearly as recorded and still has its effect, over the
// ten skills of the demonstrator; a pick's keys near its object follow that object.
TEST(Keyframes, KeysFromADemonstrationReplayItToItsEffect) {
    const KitchenScene& kitchen = test::kitchen();
    int picks = 0;
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
        for (const GeneratedDemo& d : generateDemos(kitchen, kitchenSkills(kitchen), 1, seed)) {
            const KitchenScene own = sceneAt(kitchen, d.start);
            const AuthoredDemo keys = keysFromDemonstration(own, d.trajectory, d.label);
            EXPECT_GE(keys.keys.size(), 5U) << d.label;
            EXPECT_LE(keys.keys.size(), 12U) << d.label;
            CollisionWorld world(own);
            const AuthoredRun run = runAuthored(own, world, keys);
            EXPECT_TRUE(run.trace.success)
                << d.label << " seed " << seed << ": " << run.trace.failure;
            ASSERT_EQ(run.trajectory.size(), d.trajectory.size()) << d.label;
            double worst = 0.0;
            for (std::size_t i = 0; i < d.trajectory.size(); ++i) {
                worst = std::max(
                    worst,
                    (run.trajectory.samples[i].position - d.trajectory.samples[i].position).norm());
            }
            EXPECT_LT(worst, 0.005) << d.label << " seed " << seed;
            if (d.skill.action != SkillAction::Pick) continue;
            ++picks;
            const std::string& object = kitchen.objects[static_cast<std::size_t>(d.object)].name;
            const auto follows =
                std::count_if(keys.keys.begin(), keys.keys.end(),
                              [&](const Keyframe& k) { return k.object == object; });
            EXPECT_GE(follows, 2) << d.label;
        }
    }
    EXPECT_EQ(picks, 12);
    EXPECT_THROW(keysFromDemonstration(kitchen, EeTrajectory{}), Error);
}

}  // namespace
}  // namespace sb
