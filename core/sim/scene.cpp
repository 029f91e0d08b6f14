// Reading kitchen scene files: JSON fields to KitchenScene, with errors that name the field.
#include "core/sim/scene.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/sim/json_fields.h"
#include "core/sim/scene_validate.h"
#include "core/util/diagnostic.h"
#include "core/util/resources.h"
#include "core/util/text_file.h"

namespace sb {

Eigen::Isometry3d Pose::isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = orientation.toRotationMatrix();
    t.translation() = position;
    return t;
}

Pose Pose::fromIsometry(const Eigen::Isometry3d& t) {
    Pose p;
    p.position = t.translation();
    p.orientation = Eigen::Quaterniond(t.linear()).normalized();
    return p;
}

bool Region::containsXy(const Eigen::Vector2d& p, double margin) const {
    const Eigen::Vector2d d = (p - center).cwiseAbs();
    return d.x() <= 0.5 * size.x() - margin && d.y() <= 0.5 * size.y() - margin;
}

bool SceneObject::has(std::string_view property) const {
    return std::find(properties.begin(), properties.end(), property) != properties.end();
}

double SceneObject::footprintRadius() const {
    if (shape.kind == ShapeKind::Cylinder) return shape.radius();
    return 0.5 * std::hypot(shape.size.x(), shape.size.y());
}

namespace {

template <typename T>
int indexByName(const std::vector<T>& items, std::string_view name) {
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].name == name) return static_cast<int>(i);
    }
    return -1;
}

}  // namespace

int KitchenScene::findObject(std::string_view n) const { return indexByName(objects, n); }
int KitchenScene::findRegion(std::string_view n) const { return indexByName(regions, n); }
int KitchenScene::findFixture(std::string_view n) const { return indexByName(fixtures, n); }

int KitchenScene::potRegion() const {
    for (std::size_t i = 0; i < regions.size(); ++i) {
        if (regions[i].container) return static_cast<int>(i);
    }
    return -1;
}

const std::vector<std::string>& knownProperties() {
    static const std::vector<std::string> kProperties = {
        "pourable", "sour", "ingredient", "vegetable", "fruit", "spice", "liquid"};
    return kProperties;
}

namespace {

using nlohmann::json;

template <typename T>
void requireUniqueName(const JsonFields& f, const std::vector<T>& seen, const std::string& name,
                       const char* what) {
    if (name.empty()) f.fail("name", "must not be empty");
    if (indexByName(seen, name) >= 0)
        f.fail("name", std::string("duplicate ") + what + " '" + name + "'");
}

void readRobot(const JsonFields& f, KitchenScene& scene) {
    scene.robot.base = poseField(f.child("base"));
    scene.robot.home = poseField(f.child("home"));
    const JsonFields ws = f.child("workspace");
    scene.robot.workspaceMin = ws.vec3("min");
    scene.robot.workspaceMax = ws.vec3("max");
    if ((scene.robot.workspaceMax - scene.robot.workspaceMin).minCoeff() <= 0.0) {
        ws.fail("max", "every coordinate must be greater than the one in min");
    }
    scene.robot.reach = ws.positive("reach");
}

void readGripper(const JsonFields& f, KitchenScene& scene) {
    scene.gripper.opening = f.positive("opening");
    scene.gripper.finger = f.positiveVec3("finger");
    scene.gripper.palm = f.positiveVec3("palm");
}

Fixture readFixture(const JsonFields& f, const KitchenScene& scene) {
    Fixture fx;
    fx.name = f.text("name");
    requireUniqueName(f, scene.fixtures, fx.name, "fixture");
    fx.shape = shapeField(f);
    fx.pose = poseField(f);
    fx.color = colorField(f, "color", fx.color);
    fx.support = f.flagOr("support", false);
    if (fx.support && fx.shape.kind != ShapeKind::Box) {
        f.fail("support", "only box fixtures can be supports");
    }
    return fx;
}

Approach readApproach(const JsonFields& f) {
    const std::string a = f.text("approach");
    if (a == "front") return Approach::Front;
    if (a == "above") return Approach::Above;
    f.fail("approach", "unknown approach '" + a + "' (known: front, above)");
}

Region readRegion(const JsonFields& f, const KitchenScene& scene) {
    Region r;
    r.name = f.text("name");
    requireUniqueName(f, scene.regions, r.name, "region");
    r.center = f.vec2("center");
    r.size = f.vec2("size");
    if (r.size.minCoeff() <= 0.0) f.fail("size", "every extent must be greater than 0");
    r.support = f.number("support");
    r.height = f.positive("height");
    r.approach = readApproach(f);
    if (r.approach == Approach::Front) {
        r.inward = f.vec2("inward");
        if (r.inward.norm() < 1e-9) f.fail("inward", "must not be zero");
        r.inward.normalize();
    }
    if (f.has("container")) {
        r.fixture = f.text("container");
        r.container = true;
        if (scene.findFixture(r.fixture) < 0) {
            f.fail("container", "unknown fixture '" + r.fixture + "'");
        }
    }
    if (f.has("slots")) {
        const json& slotsJson = f.at("slots");
        if (!slotsJson.is_object()) f.fail("slots", "expected an object of name: [x, y]");
        const JsonFields sf(slotsJson, f.where("slots"), f.file());
        for (const auto& item : slotsJson.items()) {
            const Eigen::Vector2d p = sf.vec2(item.key());
            if (!r.containsXy(p)) sf.fail(item.key(), "slot lies outside the region");
            r.slotPositions[item.key()] = p;
        }
    }
    r.demoCenter = r.center;
    r.demoSize = (r.size.array() - 0.06).max(0.0).matrix();
    if (f.has("demoArea")) {
        const JsonFields d = f.child("demoArea");
        r.demoCenter = d.vec2("center");
        r.demoSize = d.vec2("size");
        if (r.demoSize.minCoeff() < 0.0) d.fail("size", "extents must not be negative");
    }
    return r;
}

SceneObject readObject(const JsonFields& f, const KitchenScene& scene) {
    SceneObject o;
    o.name = f.text("name");
    requireUniqueName(f, scene.objects, o.name, "object");
    o.shape = shapeField(f);
    o.color = colorField(f, "color", o.color);
    o.grasp = f.vec3("grasp");
    if (f.has("properties")) {
        const json& props = f.at("properties");
        if (!props.is_array()) f.fail("properties", "expected an array of strings");
        const auto& known = knownProperties();
        for (std::size_t i = 0; i < props.size(); ++i) {
            const std::string key = "properties[" + std::to_string(i) + "]";
            if (!props[i].is_string()) f.fail(key, "expected a string");
            const std::string p = props[i].get<std::string>();
            if (std::find(known.begin(), known.end(), p) == known.end()) {
                std::string list;
                for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                f.fail(key, "unknown property '" + p + "' (known: " + list + ")");
            }
            o.properties.push_back(p);
        }
    }
    return o;
}

// A placement names a region and a slot or an [x, y] inside it (z = the region's support), or
// gives a full [x, y, z] with no region, or says the object starts held.
Placement readPlacement(const JsonFields& f, const KitchenScene& scene) {
    Placement p;
    const std::string name = f.text("object");
    p.object = scene.findObject(name);
    if (p.object < 0) f.fail("object", "unknown object '" + name + "'");
    p.held = f.flagOr("held", false);
    if (p.held) return p;
    p.pose.orientation = yawRotation(f.numberOr("yaw", 0.0));
    if (!f.has("region")) {
        p.pose.position = f.vec3("position");
        return p;
    }
    const std::string regionName = f.text("region");
    p.region = scene.findRegion(regionName);
    if (p.region < 0) f.fail("region", "unknown region '" + regionName + "'");
    const Region& r = scene.regions[p.region];
    Eigen::Vector2d xy;
    if (f.has("slot")) {
        const std::string slot = f.text("slot");
        const auto it = r.slotPositions.find(slot);
        if (it == r.slotPositions.end())
            f.fail("slot", "region '" + r.name + "' has no slot '" + slot + "'");
        xy = it->second;
    } else {
        xy = f.vec2("position");
        if (!r.containsXy(xy)) f.fail("position", "lies outside region '" + r.name + "'");
    }
    p.pose.position = Eigen::Vector3d(xy.x(), xy.y(), r.support);
    return p;
}

}  // namespace

KitchenScene parseScene(std::string_view text, const std::filesystem::path& file) {
    const json doc = parseJson(text, file);
    const JsonFields root(doc, "", file);
    if (root.text("format") != "skillbench-scene") {
        root.fail("format", "expected \"skillbench-scene\"");
    }
    if (root.number("version") != 1) root.fail("version", "unsupported version (this reads 1)");
    KitchenScene scene;
    scene.source = file;
    scene.name = root.text("name");
    readRobot(root.child("robot"), scene);
    if (root.has("gripper")) readGripper(root.child("gripper"), scene);
    root.forEach("fixtures",
                 [&](const JsonFields& f) { scene.fixtures.push_back(readFixture(f, scene)); });
    root.forEach("regions",
                 [&](const JsonFields& f) { scene.regions.push_back(readRegion(f, scene)); });
    root.forEach("objects",
                 [&](const JsonFields& f) { scene.objects.push_back(readObject(f, scene)); });
    std::vector<Placement> placed(scene.objects.size());
    root.forEach("placement", [&](const JsonFields& f) {
        Placement p = readPlacement(f, scene);
        if (placed[p.object].object >= 0) {
            f.fail("object", "'" + scene.objects[p.object].name + "' is placed twice");
        }
        for (const Placement& other : placed) {
            if (p.held && other.held) {
                f.fail("held", "'" + scene.objects[other.object].name +
                                   "' is held already; the gripper holds one object");
            }
        }
        placed[p.object] = p;
    });
    for (std::size_t i = 0; i < placed.size(); ++i) {
        if (placed[i].object < 0) {
            root.fail("placement", "object '" + scene.objects[i].name + "' has no placement");
        }
    }
    scene.initial = std::move(placed);
    validateScene(scene);
    return scene;
}

KitchenScene loadScene(const std::filesystem::path& file) {
    return parseScene(readWholeFile(file), file);
}

std::filesystem::path defaultScenePath() { return resourcePath("scenes/kitchen.json"); }

KitchenScene loadDefaultScene() { return loadScene(defaultScenePath()); }

}  // namespace sb
