// Handles, key marks and the picking and dragging geometry of the authoring view.
#include "core/render/authoring_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace sb {
namespace {

constexpr double kArrowLength = 0.14;  // m from the target
constexpr double kArrowRadius = 0.005;
constexpr double kPickRadius = 0.015;  // how near the ray must pass an arrow to pick it
constexpr double kKnobOffset = 0.09;   // m back along the gripper axis, clear of the arrows
constexpr double kKnobDiameter = 0.03;

const Handle kMoves[3] = {Handle::MoveX, Handle::MoveY, Handle::MoveZ};
const Handle kTurns[3] = {Handle::TurnX, Handle::TurnY, Handle::TurnZ};
const char* const kAxisNames[3] = {"x", "y", "z"};

Rgba axisColour(int axis, bool bright) {
    const float lo = bright ? 0.35F : 0.1F, hi = bright ? 1.0F : 0.85F;
    Rgba c{lo, lo, lo, 1.0F};
    c[static_cast<std::size_t>(axis)] = hi;
    return c;
}

// Ray parameter of the point nearest the segment a-b, if within `radius` of it.
std::optional<double> rayNearSegment(const Ray& ray, const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b, double radius) {
    const Eigen::Vector3d u = b - a, w0 = ray.origin - a;
    const double uu = u.squaredNorm(), ud = u.dot(ray.direction);
    const double denom = uu - ud * ud;
    if (denom < 1e-12) return std::nullopt;
    double s = (uu * ray.direction.dot(-w0) + ud * u.dot(w0)) / denom;  // along the ray
    double t = (u.dot(w0) + ud * s) / uu;                               // along the segment
    t = std::clamp(t, 0.0, 1.0);
    s = std::max(0.0, (a + t * u - ray.origin).dot(ray.direction));
    const double d = (ray.origin + s * ray.direction - (a + t * u)).norm();
    if (d > radius) return std::nullopt;
    return s;
}

std::optional<double> rayNearPoint(const Ray& ray, const Eigen::Vector3d& p, double radius) {
    const double s = (p - ray.origin).dot(ray.direction);
    if (s < 0.0 || (ray.origin + s * ray.direction - p).norm() > radius) return std::nullopt;
    return s;
}

// Position along the line p + a s nearest the ray; nullopt when they are parallel.
std::optional<double> lineParameter(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Ray& ray) {
    const Eigen::Vector3d w0 = p - ray.origin;
    const double b = a.dot(ray.direction);
    const double denom = 1.0 - b * b;
    if (denom < 0.03) return std::nullopt;  // the axis points within 10 degrees of the view
    return (b * ray.direction.dot(w0) - a.dot(w0)) / denom;
}

std::optional<Eigen::Vector3d> planeHit(const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                                        const Ray& ray) {
    const double dn = ray.direction.dot(n);
    if (std::abs(dn) < 0.05) return std::nullopt;  // the plane is seen edge-on
    const double s = (p - ray.origin).dot(n) / dn;
    if (s < 0.0) return std::nullopt;
    return ray.origin + s * ray.direction;
}

}  // namespace

Ray cameraRay(const Camera& camera, double aspect, const Eigen::Vector2d& ndc) {
    const Eigen::Vector3d forward = (camera.center - camera.eye).normalized();
    const Eigen::Vector3d right = forward.cross(camera.up).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    const double h = std::tan(0.5 * camera.fovDegrees * M_PI / 180.0);
    Ray ray;
    ray.origin = camera.eye;
    ray.direction = (forward + ndc.x() * h * aspect * right + ndc.y() * h * up).normalized();
    return ray;
}

Handle handleAt(const Ray& ray, const Eigen::Isometry3d& target) {
    // Knobs first: they are small, so a pointer on one means it, even over an arrow.
    for (const bool knobs : {true, false}) {
        Handle best = Handle::None;
        double nearest = std::numeric_limits<double>::infinity();
        const Eigen::Vector3d p = target.translation();
        for (int a = 0; a < 3; ++a) {
            const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
            const std::optional<double> hit =
                knobs ? rayNearPoint(ray, p - kKnobOffset * (target.linear() * axis),
                                     0.6 * kKnobDiameter)
                      : rayNearSegment(ray, p + 0.03 * axis, p + kArrowLength * axis, kPickRadius);
            if (hit && *hit < nearest) {
                nearest = *hit;
                best = knobs ? kTurns[a] : kMoves[a];
            }
        }
        if (best != Handle::None) return best;
    }
    return Handle::None;
}

Eigen::Isometry3d draggedTarget(Handle handle, const Eigen::Isometry3d& start, const Ray& from,
                                const Ray& to) {
    Eigen::Isometry3d out = start;
    const Eigen::Vector3d p = start.translation();
    for (int a = 0; a < 3; ++a) {
        if (handle == kMoves[a]) {
            const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
            const auto s0 = lineParameter(p, axis, from), s1 = lineParameter(p, axis, to);
            if (s0 && s1) out.translation() += (*s1 - *s0) * axis;
        } else if (handle == kTurns[a]) {
            const Eigen::Vector3d axis = start.linear() * Eigen::Vector3d::Unit(a);
            const auto h0 = planeHit(p, axis, from), h1 = planeHit(p, axis, to);
            if (!h0 || !h1) return out;
            const Eigen::Vector3d u = *h0 - p, v = *h1 - p;
            const double angle = std::atan2(axis.dot(u.cross(v)), u.dot(v));
            out.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * start.linear();
        }
    }
    return out;
}

void addHandles(SceneDescription& description, const Eigen::Isometry3d& target, Handle active) {
    const Eigen::Vector3d p = target.translation();
    for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
        Drawable arrow;
        arrow.id = std::string("handle/move-") + kAxisNames[a];
        arrow.shape.kind = DrawShapeKind::Cylinder;
        arrow.shape.size = Eigen::Vector3d(2 * kArrowRadius, 2 * kArrowRadius, kArrowLength - 0.03);
        arrow.pose.linear() =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
        arrow.pose.translation() = p + (0.5 * (kArrowLength + 0.03)) * axis;
        arrow.color = axisColour(a, active == kMoves[a]);
        description.drawables.push_back(arrow);
        Drawable tip = arrow;
        tip.id = std::string("handle/tip-") + kAxisNames[a];
        tip.shape.kind = DrawShapeKind::Sphere;
        tip.shape.size = Eigen::Vector3d::Constant(4 * kArrowRadius);
        tip.pose.translation() = p + kArrowLength * axis;
        description.drawables.push_back(tip);
        Drawable knob;
        knob.id = std::string("handle/turn-") + kAxisNames[a];
        knob.shape.kind = DrawShapeKind::Sphere;
        knob.shape.size = Eigen::Vector3d::Constant(kKnobDiameter);
        knob.pose.translation() = p - kKnobOffset * (target.linear() * axis);
        knob.color = axisColour(a, active == kTurns[a]);
        knob.color[3] = 0.7F;
        description.drawables.push_back(knob);
    }
}

void addKeyMarks(SceneDescription& description, const std::vector<Eigen::Vector3d>& keys,
                 int selected) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
        Drawable mark;
        mark.id = "key/" + std::to_string(i);
        mark.shape.kind = DrawShapeKind::Sphere;
        const bool chosen = static_cast<int>(i) == selected;
        mark.shape.size = Eigen::Vector3d::Constant(chosen ? 0.03 : 0.018);
        mark.pose.translation() = keys[i];
        mark.color = chosen ? Rgba{1.0F, 0.8F, 0.1F, 1.0F} : Rgba{0.95F, 0.55F, 0.1F, 1.0F};
        description.drawables.push_back(mark);
    }
    if (keys.size() >= 2) {
        description.polylines.push_back({"keys", keys, {0.95F, 0.55F, 0.1F, 1.0F}, 2.0F});
    }
}

void paintBlocked(std::vector<LinkVisual>& links) {
    for (LinkVisual& l : links) l.color = {0.85F, 0.15F, 0.12F, 1.0F};
}

}  // namespace sb
