// Posing a robot's link visuals by walking its joint tree.
#include "core/render/robot_visuals.h"

#include <optional>

#include "core/robot/kinematics.h"

namespace sb {
namespace {

constexpr Rgba kWarningColor{1.0F, 0.45F, 0.0F, 1.0F};  // links whose mesh could not be loaded

double jointValue(const Joint& joint, const JointValues& values) {
    const auto valueOf = [&](const std::string& name) {
        const auto it = values.find(name);
        return it == values.end() ? 0.0 : it->second;
    };
    if (joint.mimic)
        return joint.mimic->multiplier * valueOf(joint.mimic->joint) + joint.mimic->offset;
    return valueOf(joint.name);
}

std::optional<DrawShape> drawShape(const Visual& v) {
    DrawShape shape;
    switch (v.kind) {
        case GeometryKind::Box:
            shape.kind = DrawShapeKind::Box;
            shape.size = v.size;
            break;
        case GeometryKind::Cylinder:
            shape.kind = DrawShapeKind::Cylinder;
            shape.size = Eigen::Vector3d(2.0 * v.radius, 2.0 * v.radius, v.length);
            break;
        case GeometryKind::Sphere:
            shape.kind = DrawShapeKind::Sphere;
            shape.size = Eigen::Vector3d::Constant(2.0 * v.radius);
            break;
        case GeometryKind::Mesh:
            if (!v.mesh) return std::nullopt;
            shape.kind = DrawShapeKind::Mesh;
            shape.mesh = v.mesh;
            shape.size = v.scale;
            break;
    }
    return shape;
}

}  // namespace

std::vector<Eigen::Isometry3d> robotLinkFrames(const RobotModel& robot, const JointValues& values) {
    const std::size_t n = robot.links.size();
    std::vector<Eigen::Isometry3d> frames(n, Eigen::Isometry3d::Identity());
    std::vector<bool> done(n, false);
    // Iterative, parent first: a link's frame needs its parent's. loadUrdf rejects cycles.
    for (std::size_t start = 0; start < n; ++start) {
        std::vector<int> pending;
        for (int l = static_cast<int>(start); l >= 0 && !done[static_cast<std::size_t>(l)];) {
            pending.push_back(l);
            const int j = robot.parentJoint(robot.links[static_cast<std::size_t>(l)].name);
            l = j < 0 ? -1 : robot.findLink(robot.joints[static_cast<std::size_t>(j)].parent);
        }
        for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
            const auto l = static_cast<std::size_t>(*it);
            const int j = robot.parentJoint(robot.links[l].name);
            if (j >= 0) {
                const Joint& joint = robot.joints[static_cast<std::size_t>(j)];
                const int parent = robot.findLink(joint.parent);
                frames[l] = frames[static_cast<std::size_t>(parent)] * joint.origin *
                            jointMotion(joint.type, joint.axis, jointValue(joint, values));
            }
            done[l] = true;
        }
    }
    return frames;
}

std::vector<LinkVisual> robotLinkVisuals(const RobotModel& robot, const JointValues& values,
                                         const Eigen::Isometry3d& base) {
    const std::vector<Eigen::Isometry3d> frames = robotLinkFrames(robot, values);
    std::vector<LinkVisual> out;
    for (std::size_t l = 0; l < robot.links.size(); ++l) {
        const Link& link = robot.links[l];
        for (std::size_t i = 0; i < link.visuals.size(); ++i) {
            const Visual& v = link.visuals[i];
            const std::optional<DrawShape> shape = drawShape(v);
            if (!shape) continue;
            const Rgba color = v.meshFailed ? kWarningColor : Rgba(v.color);
            out.push_back(
                {link.name + "/" + std::to_string(i), *shape, base * frames[l] * v.origin, color});
        }
    }
    return out;
}

}  // namespace sb
