// A robot read from URDF: links with their visual geometry, joints, and per-link load errors.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/robot/triangle_mesh.h"

namespace sb {

enum class GeometryKind { Box, Cylinder, Sphere, Mesh };

// One visual element of a link. Box: size is the full extent. Cylinder: radius and length,
// axis along z. Sphere: radius. Mesh: the URI as written, the file it resolved to, its scale.
struct Visual {
    std::string name;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
    GeometryKind kind = GeometryKind::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    double radius = 0.0;
    double length = 0.0;
    std::string meshUri;
    std::filesystem::path meshFile;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    std::shared_ptr<const TriangleMesh> mesh;  // Mesh kind; a stand-in box when it failed
    bool meshFailed = false;                   // the mesh failed to load; see the link's errors
    std::string material;
    std::array<float, 4> color{0.7F, 0.7F, 0.7F, 1.0F};  // RGBA
};

// Like RViz2, a link whose mesh cannot be loaded keeps the error instead of failing the robot.
struct Link {
    std::string name;
    std::vector<Visual> visuals;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;  // e.g. a mesh found only by a case-insensitive match
};

enum class JointType { Revolute, Continuous, Prismatic, Fixed };

struct JointLimits {
    double lower = 0.0;
    double upper = 0.0;
    double velocity = 0.0;
    double effort = 0.0;
};

// value = multiplier * value(joint) + offset
struct Mimic {
    std::string joint;
    double multiplier = 1.0;
    double offset = 0.0;
};

struct Joint {
    std::string name;
    JointType type = JointType::Fixed;
    std::string parent;
    std::string child;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in the parent's
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit, in the joint frame
    JointLimits limits;  // meaningful for revolute and prismatic joints
    std::optional<Mimic> mimic;
};

struct RobotModel {
    std::string name;
    std::filesystem::path source;
    std::string root;  // the link no joint has as child
    std::vector<Link> links;
    std::vector<Joint> joints;

    int findLink(std::string_view name) const;   // -1 when unknown
    int findJoint(std::string_view name) const;  // -1 when unknown
    // The joint whose child is `link`, -1 for the root.
    int parentJoint(std::string_view link) const;
    // Every error of every link, as "link NAME: message".
    std::vector<std::string> loadErrors() const;
};

// Package name -> the folder that holds it (package://NAME/x resolves to DIR/x).
using PackagePaths = std::map<std::string, std::filesystem::path>;

// Adds every folder directly inside `root` as the package of its name, the way ROS_PACKAGE_PATH
// entries are searched. A package already in `packages` keeps its folder, so roots added first
// win. A root that cannot be read adds nothing.
void addPackagesUnder(const std::filesystem::path& root, PackagePaths& packages);

// Resolves a mesh URI: package://NAME/... through `packages`, then ROS_PACKAGE_PATH (a folder
// NAME under one of its entries); file://, absolute paths, and paths relative to `urdfDir`.
// Throws InputError naming the package when it is not found, or the scheme of another URI
// (http://, model://).
std::filesystem::path resolveMeshUri(const std::string& uri, const std::filesystem::path& urdfDir,
                                     const PackagePaths& packages);

// Reads a URDF. Throws InputError naming the file for XML and structure errors (missing link,
// joint cycle, two roots). A mesh that cannot be found (unknown package, unreadable URI, missing
// file) or loaded is an error on its link, naming the URI, with a stand-in box drawn instead;
// the rest of the robot loads.
RobotModel loadUrdf(const std::filesystem::path& file, const PackagePaths& packages = {});
RobotModel parseUrdf(const std::string& text, const std::filesystem::path& file,
                     const PackagePaths& packages = {});

// The bundled UR10 with its gripper (resources/robots/ur10/ur10.urdf).
std::filesystem::path defaultRobotPath();

}  // namespace sb
