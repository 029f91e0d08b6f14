// Writing scenes back to scene files, and the scene a world state stands for (a demo's sidecar).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/sim/collision.h"
#include "core/sim/scene.h"
#include "core/sim/world_state.h"
#include "core/util/diagnostic.h"

namespace sb {
namespace {

using json = nlohmann::ordered_json;

json vec(const Eigen::VectorXd& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
}

json poseJson(const Pose& p) {
    const Eigen::Quaterniond& q = p.orientation;
    return {{"position", vec(p.position)}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

double yawDegrees(const Eigen::Quaterniond& q) {
    const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x()) * 180.0 / M_PI;
}

std::string hexColor(const Color& c) {
    char text[8];
    const auto byte = [](float v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0F, 1.0F) * 255.0F));
    };
    std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
    return text;
}

// One line per fixture, region, object and placement, like the scene files people write.
std::string layout(const json& doc) {
    std::string out = "{\n";
    bool first = true;
    for (const auto& [key, value] : doc.items()) {
        out += std::string(first ? "" : ",\n") + "  " + json(key).dump() + ": ";
        first = false;
        if (!value.is_array() || value.empty() || !value.front().is_object()) {
            out += value.dump();
            continue;
        }
        out += "[\n";
        for (std::size_t i = 0; i < value.size(); ++i) {
            out += "    " + value[i].dump() + (i + 1 < value.size() ? ",\n" : "\n");
        }
        out += "  ]";
    }
    return out + "\n}\n";
}

void addShape(json& j, const Shape& s) {
    if (s.kind == ShapeKind::Box) {
        j["shape"] = "box";
        j["size"] = vec(s.size);
    } else {
        j["shape"] = "cylinder";
        j["radius"] = s.radius();
        j["height"] = s.height();
    }
}

json fixtureJson(const Fixture& f) {
    json j = {{"name", f.name}};
    addShape(j, f.shape);
    j.update(poseJson(f.pose));
    j["color"] = hexColor(f.color);
    if (f.support) j["support"] = true;
    return j;
}

json regionJson(const Region& r) {
    json j = {
        {"name", r.name},      {"center", vec(r.center)},
        {"size", vec(r.size)}, {"support", r.support},
        {"height", r.height},  {"approach", r.approach == Approach::Front ? "front" : "above"}};
    if (r.approach == Approach::Front) j["inward"] = vec(r.inward);
    if (r.container) j["container"] = r.fixture;
    if (!r.slotPositions.empty()) {
        json slots = json::object();
        for (const auto& [name, xy] : r.slotPositions) slots[name] = vec(xy);
        j["slots"] = slots;
    }
    j["demoArea"] = {{"center", vec(r.demoCenter)}, {"size", vec(r.demoSize)}};
    return j;
}

json objectJson(const SceneObject& o) {
    json j = {{"name", o.name}};
    addShape(j, o.shape);
    j["color"] = hexColor(o.color);
    j["grasp"] = vec(o.grasp);
    j["properties"] = o.properties;
    return j;
}

json placementJson(const KitchenScene& scene, const Placement& p) {
    json j = {{"object", scene.objects[p.object].name}};
    if (p.held) {
        j["held"] = true;
        return j;
    }
    if (p.region >= 0 && std::abs(p.pose.position.z() - scene.regions[p.region].support) < 1e-6) {
        j["region"] = scene.regions[p.region].name;
        j["position"] = vec(p.pose.position.head<2>());
    } else {
        j["position"] = vec(p.pose.position);
    }
    j["yaw"] = yawDegrees(p.pose.orientation);
    return j;
}

}  // namespace

std::string sceneJsonText(const KitchenScene& scene) {
    const RobotSpec& r = scene.robot;
    const GripperSpec& g = scene.gripper;
    json doc = {{"format", "skillbench-scene"}, {"version", 1}, {"name", scene.name}};
    doc["robot"] = {
        {"base", poseJson(r.base)},
        {"home", poseJson(r.home)},
        {"workspace",
         {{"min", vec(r.workspaceMin)}, {"max", vec(r.workspaceMax)}, {"reach", r.reach}}}};
    doc["gripper"] = {{"opening", g.opening}, {"finger", vec(g.finger)}, {"palm", vec(g.palm)}};
    json& fixtures = doc["fixtures"] = json::array();
    for (const Fixture& f : scene.fixtures) fixtures.push_back(fixtureJson(f));
    json& regions = doc["regions"] = json::array();
    for (const Region& reg : scene.regions) regions.push_back(regionJson(reg));
    json& objects = doc["objects"] = json::array();
    for (const SceneObject& o : scene.objects) objects.push_back(objectJson(o));
    json& placement = doc["placement"] = json::array();
    for (const Placement& p : scene.initial) placement.push_back(placementJson(scene, p));
    return layout(doc);
}

KitchenScene sceneAt(const KitchenScene& scene, const WorldState& state) {
    KitchenScene out = scene;
    out.objects.clear();
    out.initial.clear();
    const int pot = scene.potRegion();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectState& o = state.objects[i];
        if (o.status == ObjectStatus::Absent) continue;
        Placement p;
        p.object = static_cast<int>(out.objects.size());
        p.pose = o.pose;
        p.held = o.status == ObjectStatus::Held;
        p.region =
            o.status == ObjectStatus::InPot ? pot : regionOf(scene, state, static_cast<int>(i));
        out.objects.push_back(scene.objects[i]);
        out.initial.push_back(p);
    }
    return out;
}

KitchenScene placeObject(const KitchenScene& scene, int object, int region) {
    KitchenScene out = scene;
    Placement& p = out.initial[static_cast<std::size_t>(object)];
    if (region < 0) {
        for (Placement& other : out.initial) other.held = false;
        p.held = true;
        p.region = -1;
        return out;
    }
    CollisionWorld world(out);
    for (const Placement& other : out.initial) {
        if (other.object != object && !other.held) world.setObject(other.object, &other.pose);
    }
    const Region& r = scene.regions[static_cast<std::size_t>(region)];
    p.held = false;
    p.region = region;
    p.pose.orientation = Eigen::Quaterniond::Identity();
    // Spots on a 1 cm grid over the region, nearest the middle of the demo area first.
    std::vector<Eigen::Vector2d> spots;
    for (double x = -0.5 * r.size.x(); x <= 0.5 * r.size.x(); x += 0.01) {
        for (double y = -0.5 * r.size.y(); y <= 0.5 * r.size.y(); y += 0.01) {
            spots.push_back(r.center + Eigen::Vector2d(x, y));
        }
    }
    std::stable_sort(spots.begin(), spots.end(), [&](const auto& a, const auto& b) {
        return (a - r.demoCenter).squaredNorm() < (b - r.demoCenter).squaredNorm();
    });
    spots.insert(spots.begin(), r.demoCenter);
    const int pot = scene.potRegion();
    for (const Eigen::Vector2d& xy : spots) {
        p.pose.position = Eigen::Vector3d(xy.x(), xy.y(), r.support);
        if (region == pot || !world.objectHit(object, p.pose.isometry())) return out;
    }
    throw Error("no free spot for " + scene.objects[static_cast<std::size_t>(object)].name +
                " in " + r.name);
}

}  // namespace sb
