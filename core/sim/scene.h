// The kitchen scene: fixtures, regions, objects, initial placement and the robot, read from JSON.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace sb {

// A rigid pose: position plus unit quaternion. Small enough to copy freely inside world states.
struct Pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

    Eigen::Isometry3d isometry() const;
    static Pose fromIsometry(const Eigen::Isometry3d& t);
};

enum class ShapeKind { Box, Cylinder };

// Box: size is the full extent along x, y, z. Cylinder: size = (2r, 2r, height), axis along z.
struct Shape {
    ShapeKind kind = ShapeKind::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();

    double radius() const { return 0.5 * size.x(); }
    double height() const { return size.z(); }
};

using Color = std::array<float, 3>;  // linear RGB in [0, 1]

// Something that never moves. pose is the center of the shape. support: objects may rest on
// its top face (only boxes rotated about z can be supports).
struct Fixture {
    std::string name;
    Shape shape;
    Pose pose;
    Color color{0.7F, 0.7F, 0.7F};
    bool support = false;
};

enum class Approach { Front, Above };

// A named volume objects stand in: an axis-aligned rectangle in xy above a support height.
// Front-approach regions (cupboards) are entered along `inward`; an object there is blocked when
// another one stands between it and the opening. A container region (the pot) holds objects
// that are `in` it rather than `at` it.
struct Region {
    std::string name;
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    Eigen::Vector2d size = Eigen::Vector2d::Zero();
    double support = 0.0;  // z of the surface objects stand on
    double height = 0.0;   // of the volume above the support
    Approach approach = Approach::Above;
    Eigen::Vector2d inward{1.0, 0.0};  // unit, only meaningful for Approach::Front
    bool container = false;
    std::string fixture;  // container only: the fixture it is the inside of ("pot")
    std::map<std::string, Eigen::Vector2d>
        slotPositions;  // named object positions, e.g. front/back
    Eigen::Vector2d demoCenter = Eigen::Vector2d::Zero();  // where the demonstrator samples
    Eigen::Vector2d demoSize = Eigen::Vector2d::Zero();

    bool containsXy(const Eigen::Vector2d& p, double margin = 0.0) const;
    // z of the top of the volume.
    double top() const { return support + height; }
};

// A movable object. Its frame has the origin at the bottom center and z up when upright.
struct SceneObject {
    std::string name;
    Shape shape;
    Color color{0.5F, 0.5F, 0.5F};
    Eigen::Vector3d grasp = Eigen::Vector3d::Zero();  // grasp point in the object frame
    std::vector<std::string> properties;              // pourable, sour, ingredient, ...

    bool has(std::string_view property) const;
    // Half of the footprint's larger extent: how far the object reaches from its axis.
    double footprintRadius() const;
};

struct Placement {
    int object = -1;
    int region = -1;  // -1 when placed by explicit position outside any region
    Pose pose;        // world pose of the object frame; unused when held
    bool held = false;  // starts in the gripper at home (the scene of a place or pour demo)
};

// Everything but `base` and `workspace` is in the world (kitchen) frame; trajectories are in the
// robot base frame.
struct RobotSpec {
    Pose base;
    Pose home;                    // end-effector home pose, world frame
    Eigen::Vector3d workspaceMin  // axis-aligned box in the base frame
        = Eigen::Vector3d::Constant(-1.0);
    Eigen::Vector3d workspaceMax = Eigen::Vector3d::Constant(1.0);
    double reach = 1.1;  // max distance from the base origin
};

// Gripper frame: z is the approach axis (palm toward fingertips), fingers open along x. The tool
// point (TCP) is between the fingers, halfway along them. Fingers are modelled open: closing
// fingers stop at the object they hold.
struct GripperSpec {
    double opening = 0.10;                      // inner distance between the open fingers
    Eigen::Vector3d finger{0.015, 0.03, 0.06};  // x thickness, y width, z length
    Eigen::Vector3d palm{0.14, 0.04, 0.04};     // box right behind the fingers
};

struct KitchenScene {
    std::string name;
    std::filesystem::path source;
    RobotSpec robot;
    GripperSpec gripper;
    std::vector<Fixture> fixtures;
    std::vector<Region> regions;
    std::vector<SceneObject> objects;
    std::vector<Placement> initial;  // one per object, same order as objects

    int findObject(std::string_view name) const;  // -1 when unknown
    int findRegion(std::string_view name) const;
    int findFixture(std::string_view name) const;
    int potRegion() const;  // the container region, -1 if none
    Eigen::Isometry3d baseToWorld() const { return robot.base.isometry(); }
};

// Properties an object may have; anything else is an error in the scene file.
const std::vector<std::string>& knownProperties();

// Reads a scene file. Throws InputError naming the file and the field (e.g.
// "objects[2].properties[0]") for syntax errors, missing or mistyped fields, unknown regions or
// properties, overlapping objects, objects on no support, regions outside the workspace.
KitchenScene loadScene(const std::filesystem::path& file);
KitchenScene parseScene(std::string_view text, const std::filesystem::path& file);

// The scene as a scene file (the inverse of parseScene; `source` is not written).
std::string sceneJsonText(const KitchenScene& scene);

// The built-in kitchen (resources/scenes/kitchen.json).
std::filesystem::path defaultScenePath();
KitchenScene loadDefaultScene();

}  // namespace sb
