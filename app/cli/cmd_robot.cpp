// `skillbench-cli robot`: loads a URDF and prints its links, joints, mesh errors, FK and IK.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/robot_options.h"
#include "core/robot/kinematics.h"

namespace sb::cli {
namespace {

CommandSpec robotSpec() {
    CommandSpec spec{"robot",
                     "[--urdf FILE] [--package-path NAME=DIR ...] [--base LINK] [--tip LINK] "
                     "[--joints q1,...] [--ik x,y,z,qx,qy,qz,qw]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Prints the robot's links, joints with limits, mesh load errors per link, and the pose\n"
        "of the tip for the given joint values (default all zero, clamped to the limits).\n"
        "--ik solves for a tip pose in the base frame (quaternion x,y,z,w) and prints the\n"
        "joints and the residual; exits with 1 when no solution is found.";
    spec.options.push_back({"urdf", "FILE", "robot file (default: the bundled UR10)"});
    spec.options.push_back(packagePathOption());
    spec.options.push_back({"base", "LINK", "first link of the chain (default: the root)"});
    spec.options.push_back(
        {"tip", "LINK", "last link of the chain (default: tcp, tool0 or a leaf)"});
    spec.options.push_back({"joints", "LIST", "joint values of the chain, comma separated"});
    spec.options.push_back({"ik", "POSE", "x,y,z,qx,qy,qz,qw of the tip to solve for"});
    return spec;
}

std::vector<double> numbers(const ParsedArgs& args, const std::string& name) {
    std::vector<double> out;
    for (const std::string& item : args.list(name)) {
        std::size_t used = 0;
        try {
            out.push_back(std::stod(item, &used));
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size()) throw UsageError("--" + name + ": '" + item + "' is not a number");
    }
    return out;
}

const char* typeName(JointType t) {
    switch (t) {
        case JointType::Revolute:
            return "revolute";
        case JointType::Continuous:
            return "continuous";
        case JointType::Prismatic:
            return "prismatic";
        case JointType::Fixed:
            break;
    }
    return "fixed";
}

std::string poseText(const Eigen::Isometry3d& t) {
    const Eigen::Quaterniond q(t.linear());
    char buf[160];
    std::snprintf(
        buf, sizeof buf, "position %.6f %.6f %.6f  orientation (xyzw) %.6f %.6f %.6f %.6f",
        t.translation().x(), t.translation().y(), t.translation().z(), q.x(), q.y(), q.z(), q.w());
    return buf;
}

std::string jointsText(const Eigen::VectorXd& q) {
    std::string s;
    char buf[32];
    for (int i = 0; i < q.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s%.6f", i ? "," : "", q[i]);
        s += buf;
    }
    return s;
}

void printModel(const RobotModel& robot) {
    std::cout << "robot " << robot.name << " (" << robot.source.string()
              << "): " << robot.links.size() << " links, " << robot.joints.size() << " joints\n";
    std::cout << "links:\n";
    for (const Link& l : robot.links) {
        std::cout << "  " << l.name << "  " << l.visuals.size() << " visual(s)\n";
        for (const std::string& w : l.warnings) std::cout << "    warning: " << w << "\n";
    }
    std::cout << "joints:\n";
    for (const Joint& j : robot.joints) {
        std::cout << "  " << j.name << "  " << typeName(j.type) << "  " << j.parent << " -> "
                  << j.child;
        if (j.type == JointType::Revolute || j.type == JointType::Prismatic) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "  limits [%g, %g] %s", j.limits.lower, j.limits.upper,
                          j.type == JointType::Revolute ? "rad" : "m");
            std::cout << buf;
        }
        if (j.mimic) {
            std::cout << "  mimics " << j.mimic->joint << " (x" << j.mimic->multiplier << " + "
                      << j.mimic->offset << ")";
        }
        std::cout << "\n";
    }
    const std::vector<std::string> errors = robot.loadErrors();
    std::cout << "mesh errors: " << (errors.empty() ? "none" : std::to_string(errors.size()))
              << "\n";
    for (const std::string& e : errors) std::cout << "  " << e << "\n";
}

int robotCommand(const ParsedArgs& args) {
    const PackagePaths packages = packagePaths(args);
    const std::filesystem::path file =
        args.has("urdf") ? std::filesystem::path(args.required("urdf")) : defaultRobotPath();
    const RobotModel robot = loadUrdf(file, packages);
    printModel(robot);

    const KinematicChain chain(robot, args.valueOr("base", robot.root),
                               args.valueOr("tip", defaultTipLink(robot)));
    std::cout << "chain " << chain.base() << " -> " << chain.tip() << ": " << chain.dof()
              << " joints";
    for (const std::string& n : chain.jointNames()) std::cout << " " << n;
    std::cout << "\n";
    Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.dof());
    if (args.has("joints")) {
        const std::vector<double> v = numbers(args, "joints");
        if (static_cast<int>(v.size()) != chain.dof()) {
            throw UsageError("--joints: the chain has " + std::to_string(chain.dof()) +
                             " joints, got " + std::to_string(v.size()) + " values");
        }
        q = Eigen::Map<const Eigen::VectorXd>(v.data(), chain.dof());
    }
    q = chain.clamp(q);
    std::cout << "joints: " << jointsText(q) << "\n";
    std::cout << "fk " << chain.tip() << ": " << poseText(chain.forward(q)) << "\n";
    if (!args.has("ik")) return kExitOk;

    const std::vector<double> p = numbers(args, "ik");
    if (p.size() != 7) throw UsageError("--ik wants 7 values x,y,z,qx,qy,qz,qw");
    const Eigen::Quaterniond rot(p[6], p[3], p[4], p[5]);
    if (rot.norm() < 1e-9) throw UsageError("--ik: the quaternion is zero");
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    target.linear() = rot.normalized().toRotationMatrix();
    const IkResult r = solveIk(chain, target, q);
    std::cout << "ik: " << (r.success ? "solved" : "no solution") << " after " << r.attempts
              << " attempt(s)\n";
    std::cout << "ik joints: " << jointsText(r.q) << "\n";
    char buf[128];
    std::snprintf(buf, sizeof buf, "ik residual: position %.3g m, orientation %.3g deg\n",
                  r.positionError, r.orientationError * 180.0 / M_PI);
    std::cout << buf;
    return r.success ? kExitOk : kExitFailure;
}

}  // namespace

int runRobot(const std::vector<std::string>& args) {
    return runCommand(robotSpec(), args, robotCommand);
}

}  // namespace sb::cli
