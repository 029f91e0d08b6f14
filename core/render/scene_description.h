// What a 3D view draws: shapes with poses and colors, polylines, tubes and a camera. Both the
// Qt3D view and the offscreen renderer draw this description, so they show the same thing.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/robot/triangle_mesh.h"
#include "core/sim/scene.h"
#include "core/sim/trajectory.h"
#include "core/sim/world_state.h"

namespace sb {

using Rgba = std::array<float, 4>;  // linear RGB plus opacity, all in [0, 1]

enum class DrawShapeKind { Box, Cylinder, Sphere, Mesh };

// Box: size is the full extent. Cylinder: size = (2r, 2r, height), axis along z, centered.
// Sphere: size.x() is the diameter. Mesh: vertices in the drawable's frame, scaled by size.
struct DrawShape {
    DrawShapeKind kind = DrawShapeKind::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Ones();
    std::shared_ptr<const TriangleMesh> mesh;  // Mesh only; shared so copies stay cheap

    bool operator==(const DrawShape& other) const {
        return kind == other.kind && size == other.size && mesh == other.mesh;
    }
};

// One solid thing. ids are stable across frames of a replay, so a renderer can keep what it
// built for an id and only move it.
struct Drawable {
    std::string id;  // "fixture/stove", "object/tomato", "region/pot", "gripper/palm", "robot/..."
    DrawShape shape;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world frame, shape center
    Rgba color{0.7F, 0.7F, 0.7F, 1.0F};
};

// A thin line through world points; width in pixels is a hint (GL lines may be 1 px).
struct Polyline {
    std::string id;
    std::vector<Eigen::Vector3d> points;
    Rgba color{0.2F, 0.2F, 0.2F, 1.0F};
    float width = 1.0F;
};

// A tube around a path with a radius per point: a thick mean line or a sigma band.
struct Tube {
    std::string id;
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radii;  // same size as points
    Rgba color{0.2F, 0.4F, 0.9F, 1.0F};
};

struct Camera {
    Eigen::Vector3d eye{2.0, -2.0, 2.0};
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    double fovDegrees = 45.0;
};

struct SceneDescription {
    std::vector<Drawable> drawables;
    std::vector<Polyline> polylines;
    std::vector<Tube> tubes;
    Camera camera;
    Eigen::AlignedBox3d focus;  // what camera presets frame; empty: everything
};

// A robot link's visual, as the robot model will give it (world pose).
struct LinkVisual {
    std::string name;
    DrawShape shape;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Rgba color{0.8F, 0.8F, 0.8F, 1.0F};
};

// Fixtures, objects (absent ones left out) and regions (flat translucent patches on their
// support) of the kitchen in this state. The focus is the robot base, the regions and the
// objects (not the whole counter), and the camera frames it obliquely.
SceneDescription describeKitchen(const KitchenScene& scene, const WorldState& state);

// Appends the robot's link visuals as drawables "robot/<name>".
void addRobotLinks(SceneDescription& description, const std::vector<LinkVisual>& links);

// The gap drawn between the fingers at gripper value `opening` in [0, 1] (0 = closed): closed
// fingers are drawn part-open, since they stop at whatever they hold.
double drawnFingerGap(const GripperSpec& gripper, double opening);

// The gripper (palm and two fingers, opened by `opening` in [0, 1]) at a TCP pose in the world
// frame, as drawables "gripper/...": stands in for the robot until it is drawn.
void addGripper(SceneDescription& description, const KitchenScene& scene,
                const Eigen::Isometry3d& tcpWorld, double opening);

// The TCP path of a base-frame trajectory, in the world frame.
std::vector<Eigen::Vector3d> worldPath(const KitchenScene& scene, const EeTrajectory& trajectory);

enum class CameraPreset { Front, Top, Left, Right, Reset };

// Axis-aligned bounds of every drawable, polyline and tube; empty if there is nothing.
Eigen::AlignedBox3d sceneBounds(const SceneDescription& description);
// The focus if set, otherwise the bounds.
Eigen::AlignedBox3d framedBounds(const SceneDescription& description);

// A camera that frames the bounds from a side (front looks along +y, as the robot does from its
// base at the front of the kitchen), from above, or from the default oblique view (Reset).
Camera presetCamera(CameraPreset preset, const Eigen::AlignedBox3d& bounds,
                    double fovDegrees = 45.0);

// Triangles for any shape, in its own frame (centered, unscaled sizes applied). Curved shapes
// use `segments` around their axis.
TriangleMesh triangulate(const DrawShape& shape, int segments = 24);
// Triangles of a tube; empty if it has fewer than two points.
TriangleMesh triangulate(const Tube& tube, int segments = 12);

}  // namespace sb
