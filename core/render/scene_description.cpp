// Building scene descriptions from the kitchen, and the cameras that frame them.
#include "core/render/scene_description.h"

#include <algorithm>
#include <cmath>

namespace sb {
namespace {

constexpr double kRegionThickness = 0.004;  // m: a patch just above its support
constexpr float kRegionAlpha = 0.25F;

Rgba opaque(const Color& c) { return {c[0], c[1], c[2], 1.0F}; }

DrawShape drawShape(const Shape& s) {
    DrawShape d;
    d.kind = s.kind == ShapeKind::Box ? DrawShapeKind::Box : DrawShapeKind::Cylinder;
    d.size = s.size;
    return d;
}

Eigen::Isometry3d translated(const Eigen::Isometry3d& frame, const Eigen::Vector3d& offset) {
    return frame * Eigen::Translation3d(offset);
}

void addRegions(SceneDescription& out, const KitchenScene& scene) {
    for (const Region& r : scene.regions) {
        if (r.container) continue;  // the pot fixture already shows it
        Drawable d;
        d.id = "region/" + r.name;
        d.shape.kind = DrawShapeKind::Box;
        d.shape.size = Eigen::Vector3d(r.size.x(), r.size.y(), kRegionThickness);
        d.pose.translation() =
            Eigen::Vector3d(r.center.x(), r.center.y(), r.support + 0.5 * kRegionThickness);
        d.color = {0.25F, 0.55F, 0.95F, kRegionAlpha};
        out.drawables.push_back(std::move(d));
    }
}

void extend(Eigen::AlignedBox3d& box, const Drawable& d) {
    const Eigen::Vector3d half = d.shape.kind == DrawShapeKind::Sphere
                                     ? Eigen::Vector3d::Constant(0.5 * d.shape.size.x())
                                     : Eigen::Vector3d(0.5 * d.shape.size);
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d c((corner & 1) ? half.x() : -half.x(),
                                (corner & 2) ? half.y() : -half.y(),
                                (corner & 4) ? half.z() : -half.z());
        box.extend(d.pose * c);
    }
}

}  // namespace

SceneDescription describeKitchen(const KitchenScene& scene, const WorldState& state) {
    SceneDescription out;
    for (const Fixture& f : scene.fixtures) {
        out.drawables.push_back(
            {"fixture/" + f.name, drawShape(f.shape), f.pose.isometry(), opaque(f.color)});
    }
    addRegions(out, scene);
    for (std::size_t i = 0; i < scene.objects.size() && i < state.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        const ObjectState& s = state.objects[i];
        if (s.status == ObjectStatus::Absent) continue;
        // The object frame sits at its bottom center; shapes are drawn about their center.
        const Eigen::Isometry3d pose =
            translated(s.pose.isometry(), Eigen::Vector3d(0.0, 0.0, 0.5 * o.shape.height()));
        out.drawables.push_back({"object/" + o.name, drawShape(o.shape), pose, opaque(o.color)});
    }
    out.focus.extend(scene.robot.base.position);
    for (const Drawable& d : out.drawables) {
        if (d.id.starts_with("region/") || d.id.starts_with("object/")) extend(out.focus, d);
    }
    out.camera = presetCamera(CameraPreset::Reset, out.focus);
    return out;
}

void addRobotLinks(SceneDescription& description, const std::vector<LinkVisual>& links) {
    for (const LinkVisual& l : links) {
        description.drawables.push_back({"robot/" + l.name, l.shape, l.pose, l.color});
    }
}

double drawnFingerGap(const GripperSpec& gripper, double opening) {
    return gripper.opening * (0.4 + 0.6 * std::clamp(opening, 0.0, 1.0));
}

void addGripper(SceneDescription& description, const KitchenScene& scene,
                const Eigen::Isometry3d& tcpWorld, double opening) {
    const GripperSpec& g = scene.gripper;
    const double gap = drawnFingerGap(g, opening);
    const double fingerX = 0.5 * (gap + g.finger.x());
    const Rgba fingerColor{0.25F, 0.25F, 0.28F, 1.0F};
    const Rgba palmColor{0.45F, 0.45F, 0.5F, 1.0F};
    auto box = [&](const char* name, const Eigen::Vector3d& size, const Eigen::Vector3d& at,
                   const Rgba& color) {
        DrawShape s;
        s.size = size;
        description.drawables.push_back(
            {std::string("gripper/") + name, s, translated(tcpWorld, at), color});
    };
    box("finger left", g.finger, Eigen::Vector3d(fingerX, 0.0, 0.0), fingerColor);
    box("finger right", g.finger, Eigen::Vector3d(-fingerX, 0.0, 0.0), fingerColor);
    box("palm", g.palm, Eigen::Vector3d(0.0, 0.0, -0.5 * (g.finger.z() + g.palm.z())), palmColor);
}

std::vector<Eigen::Vector3d> worldPath(const KitchenScene& scene, const EeTrajectory& trajectory) {
    const Eigen::Isometry3d toWorld = scene.baseToWorld();
    std::vector<Eigen::Vector3d> points;
    points.reserve(trajectory.size());
    for (const EeSample& s : trajectory.samples) points.push_back(toWorld * s.position);
    return points;
}

Eigen::AlignedBox3d sceneBounds(const SceneDescription& description) {
    Eigen::AlignedBox3d box;
    for (const Drawable& d : description.drawables) extend(box, d);
    for (const Polyline& p : description.polylines) {
        for (const Eigen::Vector3d& q : p.points) box.extend(q);
    }
    for (const Tube& t : description.tubes) {
        for (std::size_t i = 0; i < t.points.size(); ++i) {
            const double r = i < t.radii.size() ? t.radii[i] : 0.0;
            box.extend(t.points[i] + Eigen::Vector3d::Constant(r));
            box.extend(t.points[i] - Eigen::Vector3d::Constant(r));
        }
    }
    return box;
}

Eigen::AlignedBox3d framedBounds(const SceneDescription& description) {
    return description.focus.isEmpty() ? sceneBounds(description) : description.focus;
}

Camera presetCamera(CameraPreset preset, const Eigen::AlignedBox3d& bounds, double fovDegrees) {
    Camera c;
    c.fovDegrees = fovDegrees;
    if (bounds.isEmpty()) return c;
    c.center = bounds.center();
    // Far enough that a sphere around the bounds fits the vertical field of view.
    const double radius = 0.5 * bounds.diagonal().norm();
    const double distance = radius / std::sin(0.5 * fovDegrees * M_PI / 180.0);
    Eigen::Vector3d direction;  // from the center toward the eye
    switch (preset) {
        case CameraPreset::Front:
            direction = -Eigen::Vector3d::UnitX();
            break;
        case CameraPreset::Top:
            direction = Eigen::Vector3d::UnitZ();
            c.up = Eigen::Vector3d::UnitX();
            break;
        case CameraPreset::Left:
            direction = Eigen::Vector3d::UnitY();
            break;
        case CameraPreset::Right:
            direction = -Eigen::Vector3d::UnitY();
            break;
        case CameraPreset::Reset:
            // Over the robot's right shoulder and high (about 45 degrees): the gripper and the
            // counter in front of it are not hidden behind the arm, and both cupboards show.
            direction = Eigen::Vector3d(-0.7, -0.9, 1.2).normalized();
            break;
    }
    c.eye = c.center + distance * direction;
    return c;
}

}  // namespace sb
