// URDF through urdfdom into RobotModel, mesh URI resolution, and per-link mesh errors.
#include "core/robot/robot_model.h"

#include <console_bridge/console.h>

#include <urdf_parser/urdf_parser.h>
#include <cstdlib>
#include <mutex>
#include <sstream>

#include "core/util/diagnostic.h"
#include "core/util/text_file.h"
#include "core/util/resources.h"

namespace sb {
namespace {

// urdfdom reports why a file is rejected only through console_bridge; this collects the errors
// of one parse so they can go into the InputError instead of onto stderr.
class CollectingHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
    }
    std::vector<std::string> messages;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    return t;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Meshes written on case-insensitive file systems often differ in case from the files on disk.
std::filesystem::path caseInsensitiveMatch(const std::filesystem::path& file) {
    std::error_code ec;
    const std::string wanted = lower(file.filename().string());
    for (const auto& entry : std::filesystem::directory_iterator(file.parent_path(), ec)) {
        if (lower(entry.path().filename().string()) == wanted) return entry.path();
    }
    return {};
}

void loadVisualMesh(Visual& v, Link& link, const std::filesystem::path& urdfDir,
                    const PackagePaths& packages) {
    const auto fail = [&](const std::string& why) {
        link.errors.push_back("mesh '" + v.meshUri + "': " + why);
        v.mesh = std::make_shared<const TriangleMesh>(boxMesh(Eigen::Vector3f::Constant(0.05F)));
        v.meshFailed = true;
    };
    try {
        v.meshFile = resolveMeshUri(v.meshUri, urdfDir, packages);
    } catch (const InputError& e) {
        fail(e.diagnostic().message);
        return;
    }
    std::error_code ec;
    if (!std::filesystem::exists(v.meshFile, ec)) {
        const std::filesystem::path other = caseInsensitiveMatch(v.meshFile);
        if (!other.empty()) {
            link.warnings.push_back("mesh '" + v.meshUri + "' not found; using '" +
                                    other.filename().string() + "' (differs in case)");
            v.meshFile = other;
        }
    }
    try {
        v.mesh = cachedMesh(v.meshFile);
    } catch (const InputError& e) {
        fail(e.diagnostic().text());
    }
}

Visual convertVisual(const urdf::Visual& in, const urdf::ModelInterface& model, Link& link,
                     const std::filesystem::path& urdfDir, const PackagePaths& packages) {
    Visual v;
    v.name = in.name;
    v.origin = toIsometry(in.origin);
    v.material = in.material_name;
    urdf::MaterialConstSharedPtr material = in.material;
    if (!material && !in.material_name.empty()) material = model.getMaterial(in.material_name);
    if (material) {
        v.color = {material->color.r, material->color.g, material->color.b, material->color.a};
    }
    if (!in.geometry) {
        link.errors.push_back("visual without geometry");
        return v;
    }
    switch (in.geometry->type) {
        case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(*in.geometry);
            v.kind = GeometryKind::Box;
            v.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
            break;
        }
        case urdf::Geometry::CYLINDER: {
            const auto& cyl = static_cast<const urdf::Cylinder&>(*in.geometry);
            v.kind = GeometryKind::Cylinder;
            v.radius = cyl.radius;
            v.length = cyl.length;
            break;
        }
        case urdf::Geometry::SPHERE:
            v.kind = GeometryKind::Sphere;
            v.radius = static_cast<const urdf::Sphere&>(*in.geometry).radius;
            break;
        case urdf::Geometry::MESH: {
            const auto& mesh = static_cast<const urdf::Mesh&>(*in.geometry);
            v.kind = GeometryKind::Mesh;
            v.meshUri = mesh.filename;
            v.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
            loadVisualMesh(v, link, urdfDir, packages);
            break;
        }
    }
    return v;
}

JointType convertJointType(const urdf::Joint& j, Link& child) {
    switch (j.type) {
        case urdf::Joint::REVOLUTE:
            return JointType::Revolute;
        case urdf::Joint::CONTINUOUS:
            return JointType::Continuous;
        case urdf::Joint::PRISMATIC:
            return JointType::Prismatic;
        case urdf::Joint::FIXED:
            return JointType::Fixed;
        default:
            child.warnings.push_back("joint '" + j.name +
                                     "': floating and planar joints are treated as fixed");
            return JointType::Fixed;
    }
}

}  // namespace

int RobotModel::findLink(std::string_view n) const {
    for (std::size_t i = 0; i < links.size(); ++i) {
        if (links[i].name == n) return static_cast<int>(i);
    }
    return -1;
}

int RobotModel::findJoint(std::string_view n) const {
    for (std::size_t i = 0; i < joints.size(); ++i) {
        if (joints[i].name == n) return static_cast<int>(i);
    }
    return -1;
}

int RobotModel::parentJoint(std::string_view link) const {
    for (std::size_t i = 0; i < joints.size(); ++i) {
        if (joints[i].child == link) return static_cast<int>(i);
    }
    return -1;
}

std::vector<std::string> RobotModel::loadErrors() const {
    std::vector<std::string> out;
    for (const Link& l : links) {
        for (const std::string& e : l.errors) out.push_back("link " + l.name + ": " + e);
    }
    return out;
}

namespace {

// No file to name: the caller puts the message on the link whose mesh it is.
[[noreturn]] void uriError(const std::string& message) {
    throw InputError(Diagnostic{Severity::Error, {}, 0, 0, "", message});
}

}  // namespace

std::filesystem::path resolveMeshUri(const std::string& uri, const std::filesystem::path& urdfDir,
                                     const PackagePaths& packages) {
    const std::string packageScheme = "package://";
    const std::string fileScheme = "file://";
    if (uri.rfind(packageScheme, 0) == 0) {
        const std::string rest = uri.substr(packageScheme.size());
        const std::size_t slash = rest.find('/');
        const std::string name = rest.substr(0, slash);
        const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
        if (auto it = packages.find(name); it != packages.end()) return it->second / inside;
        if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
            std::stringstream list(env);
            std::string dir;
            while (std::getline(list, dir, ':')) {
                std::error_code ec;
                if (!dir.empty() &&
                    std::filesystem::is_directory(std::filesystem::path(dir) / name, ec)) {
                    return std::filesystem::path(dir) / name / inside;
                }
            }
        }
        uriError("unknown package '" + name +
                 "': not among the package paths given, nor a folder under ROS_PACKAGE_PATH");
    }
    if (uri.rfind(fileScheme, 0) == 0) return uri.substr(fileScheme.size());
    if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos) {
        uriError("unsupported URI scheme '" + uri.substr(0, scheme) +
                 "': only package://, file:// and file paths are read");
    }
    const std::filesystem::path p(uri);
    return p.is_absolute() ? p : urdfDir / p;
}

namespace {

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text,
                                               const std::filesystem::path& file) {
    urdf::ModelInterfaceSharedPtr model;
    std::vector<std::string> messages;
    {
        // console_bridge's handler is global; serialise parses that swap it.
        static std::mutex mutex;
        std::lock_guard<std::mutex> lock(mutex);
        CollectingHandler handler;
        console_bridge::useOutputHandler(&handler);
        model = urdf::parseURDF(text);
        console_bridge::restorePreviousOutputHandler();
        messages = std::move(handler.messages);
    }
    if (!model) {
        std::string why;
        for (const std::string& m : messages) why += (why.empty() ? "" : "; ") + m;
        failAt(file, 0, 0, "not a valid URDF: " + (why.empty() ? "parse failed" : why));
    }
    return model;
}

Joint convertJoint(const urdf::Joint& j, Link& child, const std::filesystem::path& file) {
    Joint joint;
    joint.name = j.name;
    joint.type = convertJointType(j, child);
    joint.parent = j.parent_link_name;
    joint.child = j.child_link_name;
    joint.origin = toIsometry(j.parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (joint.type != JointType::Fixed && axis.norm() < 1e-12) {
        failAt(file, 0, 0, "joint '" + joint.name + "': zero axis", "axis");
    }
    joint.axis = axis.norm() > 0 ? axis.normalized() : Eigen::Vector3d::UnitX();
    if (j.limits) {
        joint.limits = {j.limits->lower, j.limits->upper, j.limits->velocity, j.limits->effort};
    }
    if (j.mimic) joint.mimic = Mimic{j.mimic->joint_name, j.mimic->multiplier, j.mimic->offset};
    return joint;
}

}  // namespace

RobotModel parseUrdf(const std::string& text, const std::filesystem::path& file,
                     const PackagePaths& packages) {
    const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(text, file);
    RobotModel robot;
    robot.name = model->getName();
    robot.source = file;
    robot.root = model->getRoot() ? model->getRoot()->name : "";
    const std::filesystem::path urdfDir = file.parent_path();
    std::vector<urdf::LinkSharedPtr> links;
    model->getLinks(links);
    // Root first, then breadth first, so a link list reads from the base outward.
    std::map<std::string, urdf::LinkSharedPtr> byName;
    for (const auto& l : links) byName[l->name] = l;
    std::vector<std::string> order{robot.root};
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (const auto& child : byName.at(order[i])->child_links) order.push_back(child->name);
    }
    for (const std::string& name : order) {
        const urdf::Link& in = *byName.at(name);
        Link link;
        link.name = name;
        for (const auto& v : in.visual_array) {
            if (v) link.visuals.push_back(convertVisual(*v, *model, link, urdfDir, packages));
        }
        robot.links.push_back(std::move(link));
    }
    for (const std::string& name : order) {
        const urdf::JointSharedPtr j = byName.at(name)->parent_joint;
        if (j) {
            Link& child = robot.links[static_cast<std::size_t>(robot.findLink(name))];
            robot.joints.push_back(convertJoint(*j, child, file));
        }
    }
    for (const Joint& j : robot.joints) {
        if (j.mimic && robot.findJoint(j.mimic->joint) < 0) {
            failAt(file, 0, 0,
                   "joint '" + j.name + "' mimics unknown joint '" + j.mimic->joint + "'", "mimic");
        }
    }
    return robot;
}

RobotModel loadUrdf(const std::filesystem::path& file, const PackagePaths& packages) {
    return parseUrdf(readWholeFile(file), file, packages);
}

void addPackagesUnder(const std::filesystem::path& root, PackagePaths& packages) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(root, ec)) {
        if (entry.is_directory(ec))
            packages.emplace(entry.path().filename().string(), entry.path());
    }
}

std::filesystem::path defaultRobotPath() { return resourcePath("robots/ur10/ur10.urdf"); }

}  // namespace sb
