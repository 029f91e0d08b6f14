// Scene consistency: supports, overlaps, workspace, gripper fit.
#include "core/sim/scene_validate.h"

#include <cmath>
#include <sstream>

#include "core/util/diagnostic.h"
#include "core/sim/collision.h"

namespace sb {
namespace {

std::string vecText(const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(3);
    s << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
    return s.str();
}

[[noreturn]] void fail(const KitchenScene& scene, const std::string& field,
                       const std::string& message) {
    failAt(scene.source, 0, 0, message, field);
}

// Point in the footprint of a box fixture rotated about z.
bool inFootprint(const Fixture& f, const Eigen::Vector2d& xy) {
    const Eigen::Vector3d local =
        f.pose.orientation.conjugate() * (Eigen::Vector3d(xy.x(), xy.y(), 0.0) - f.pose.position);
    return std::abs(local.x()) <= 0.5 * f.shape.size.x() &&
           std::abs(local.y()) <= 0.5 * f.shape.size.y();
}

bool onlyYaw(const Eigen::Quaterniond& q) {
    return (q * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() < 1e-6;
}

void checkWorkspace(const KitchenScene& scene, const std::string& field, const std::string& what,
                    const Eigen::Vector3d& world, bool checkReach) {
    const Eigen::Vector3d p = scene.baseToWorld().inverse() * world;
    const RobotSpec& r = scene.robot;
    const bool inBox =
        (p.array() >= r.workspaceMin.array()).all() && (p.array() <= r.workspaceMax.array()).all();
    if (!inBox) {
        fail(scene, field,
             what + " lies outside the robot workspace box: " + vecText(p) + " in the base frame");
    }
    if (checkReach && p.norm() > r.reach) {
        fail(scene, field,
             what + " is out of the robot's reach: " + vecText(p) + " is " +
                 std::to_string(p.norm()) + " m from the base");
    }
}

void checkRegions(const KitchenScene& scene) {
    for (std::size_t i = 0; i < scene.regions.size(); ++i) {
        const Region& r = scene.regions[i];
        const std::string field = "regions[" + std::to_string(i) + "]";
        for (int c = 0; c < 8; ++c) {
            const double sx = (c & 1) ? 0.5 : -0.5, sy = (c & 2) ? 0.5 : -0.5;
            const Eigen::Vector3d corner(r.center.x() + sx * r.size.x(),
                                         r.center.y() + sy * r.size.y(),
                                         (c & 4) ? r.top() : r.support);
            checkWorkspace(scene, field, "region '" + r.name + "' corner " + vecText(corner),
                           corner, (c & 4) == 0);
        }
        const Eigen::Vector2d half = 0.5 * r.demoSize;
        if (!r.containsXy(r.demoCenter + half) || !r.containsXy(r.demoCenter - half)) {
            fail(scene, field + ".demoArea", "demo area of '" + r.name + "' exceeds the region");
        }
    }
    checkWorkspace(scene, "robot.home", "the home pose", scene.robot.home.position, true);
}

void checkFixtures(const KitchenScene& scene) {
    for (std::size_t i = 0; i < scene.fixtures.size(); ++i) {
        const Fixture& f = scene.fixtures[i];
        if (f.support && !onlyYaw(f.pose.orientation)) {
            fail(scene, "fixtures[" + std::to_string(i) + "].orientation",
                 "support fixture '" + f.name + "' may only be rotated about z");
        }
    }
}

void checkObjectShapes(const KitchenScene& scene) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        const std::string field = "objects[" + std::to_string(i) + "]";
        const Eigen::Vector3d half = 0.5 * o.shape.size;
        const bool inside = std::abs(o.grasp.x()) <= half.x() &&
                            std::abs(o.grasp.y()) <= half.y() && o.grasp.z() > 0.0 &&
                            o.grasp.z() < o.shape.height();
        if (!inside) fail(scene, field + ".grasp", "grasp point lies outside '" + o.name + "'");
        const double width = std::min(o.shape.size.x(), o.shape.size.y());
        if (width > scene.gripper.opening - 0.01) {
            fail(scene, field,
                 "'" + o.name + "' is too wide for the open gripper (" + std::to_string(width) +
                     " m)");
        }
        // The palm sits behind the fingers: an object deeper than half the finger length
        // would touch it before its grasp point reaches the tool point.
        const double depth =
            o.shape.kind == ShapeKind::Cylinder ? o.shape.radius() : 0.5 * o.shape.size.x();
        if (depth > 0.5 * scene.gripper.finger.z() - 0.005) {
            fail(scene, field, "'" + o.name + "' is too deep for the gripper fingers");
        }
        if (o.grasp.z() < 0.5 * scene.gripper.palm.y() + 0.005) {
            fail(scene, field + ".grasp",
                 "grasp point of '" + o.name + "' is too low: the palm would touch the support");
        }
    }
}

void checkPlacements(const KitchenScene& scene) {
    CollisionWorld world(scene);
    const int pot = scene.potRegion();
    for (const Placement& p : scene.initial) {
        const std::string field = "placement (object '" + scene.objects[p.object].name + "')";
        const Eigen::Vector3d at = p.pose.position;
        if (p.held) continue;  // in the gripper at home: takes no space in the kitchen
        if (!onlyYaw(p.pose.orientation)) fail(scene, field, "objects must stand upright");
        if (pot >= 0 && p.region == pot) continue;  // inside the pot: takes no space
        const std::optional<double> support = supportBelow(scene, at.head<2>(), at.z());
        if (!support || at.z() - *support > 0.005) {
            fail(scene, field, "stands on no support at " + vecText(at));
        }
        if (auto hit = world.objectHit(p.object, p.pose.isometry())) {
            fail(scene, field,
                 "overlaps " +
                     std::string(hit->kind == CollisionHit::Kind::Object ? "object '"
                                                                         : "fixture '") +
                     hit->name + "'");
        }
        world.setObject(p.object, &p.pose);
    }
}

}  // namespace

std::optional<double> supportBelow(const KitchenScene& scene, const Eigen::Vector2d& xy, double z,
                                   double tolerance) {
    std::optional<double> best;
    for (const Fixture& f : scene.fixtures) {
        if (!f.support || !inFootprint(f, xy)) continue;
        const double top = f.pose.position.z() + 0.5 * f.shape.size.z();
        if (top <= z + tolerance && (!best || top > *best)) best = top;
    }
    return best;
}

bool overContainer(const KitchenScene& scene, const Region& container, const Eigen::Vector2d& xy,
                   double margin) {
    const int fi = scene.findFixture(container.fixture);
    if (fi < 0) return false;
    const Fixture& f = scene.fixtures[fi];
    const double inner = f.shape.kind == ShapeKind::Cylinder
                             ? f.shape.radius()
                             : 0.5 * std::min(f.shape.size.x(), f.shape.size.y());
    return (xy - f.pose.position.head<2>()).norm() <= inner - margin;
}

void validateScene(const KitchenScene& scene) {
    checkFixtures(scene);
    checkRegions(scene);
    checkObjectShapes(scene);
    checkPlacements(scene);
}

}  // namespace sb
