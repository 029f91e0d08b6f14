// `skillbench-cli replay`: a skill's decoded mean solved by IK on a robot, printed joint by joint,
// with the samples the robot cannot reach.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/grid_options.h"
#include "app/cli/robot_options.h"
#include "core/model/checkpoint.h"
#include "core/render/skill_replay.h"
#include "core/robot/arm_path.h"
#include "core/robot/kinematics.h"
#include "core/sim/trajectory.h"

namespace sb::cli {
namespace {

CommandSpec replaySpec() {
    CommandSpec spec{"replay",
                     "--model MODEL --skill ID [--samples N] [--duration S] [--scene FILE] "
                     "[--robot URDF] [--package-path NAME=DIR ...] [--tip LINK]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Decodes the skill's mean trajectory (as `decode` does), solves IK for every sample the\n"
        "way the GUI's replay does (from the scene's home posture, each sample from the last,\n"
        "with the robot standing at the scene's base), and prints CSV: t,<chain "
        "joints>,reachable.\n"
        "A sample is reachable when IK meets it, no joint moves more than 0.5 rad from the last\n"
        "sample and no arm link is inside a fixture of the scene; an unreachable row (0) shows\n"
        "the joints of the last reachable one. Then `unreachable: N of M samples (C in\n"
        "collision)`, their indices, and the reason for the first.\n"
        "The model needs the channels x,y,z,qx,qy,qz,qw,gripper (robot base frame).\n"
        "ID is the model's code index: for DIR/skills.model written by `discover` it is the\n"
        "skill id `discover` printed; for `train`'s models and selected.model it is the code.\n"
        "Models store no time span, so t runs from 0 to --duration.\n"
        "Exits with 1 when a sample is unreachable (the table is printed all the same).";
    spec.options.push_back({"model", "MODEL", "a model file written by `train` or `discover`"});
    spec.options.push_back({"skill", "ID", "the skill (code) to replay"});
    spec.options.push_back({"samples", "N", "number of rows (default 100, as discover decodes)"});
    spec.options.push_back(
        {"duration", "S", "seconds from the first sample to the last (default 1)"});
    spec.options.push_back({"scene", "FILE", "scene file (default: the built-in kitchen)"});
    spec.options.push_back({"robot", "URDF", "robot file (default: the bundled UR10)"});
    spec.options.push_back(packagePathOption());
    spec.options.push_back(
        {"tip", "LINK", "last link of the chain (default: tcp, tool0 or a leaf)"});
    return spec;
}

void printTable(const KinematicChain& chain, const EeTrajectory& played, const TrajectoryIk& ik) {
    std::cout << "t";
    for (const std::string& name : chain.jointNames()) std::cout << ',' << name;
    std::cout << ",reachable\n";
    auto next = ik.unreachable.begin();
    char buf[32];
    for (std::size_t i = 0; i < played.size(); ++i) {
        const bool reachable = next == ik.unreachable.end() || *next != static_cast<int>(i);
        if (!reachable) ++next;
        std::snprintf(buf, sizeof buf, "%.6g", played.samples[i].t);
        std::cout << buf;
        for (int k = 0; k < chain.dof(); ++k) {
            std::snprintf(buf, sizeof buf, ",%.6f", ik.joints[i][k]);
            std::cout << buf;
        }
        std::cout << ',' << (reachable ? 1 : 0) << '\n';
    }
    std::cout << "unreachable: " << ik.unreachable.size() << " of " << played.size() << " samples ("
              << ik.collisions << " in collision)";
    for (std::size_t k = 0; k < ik.unreachable.size(); ++k)
        std::cout << (k == 0 ? ": " : ",") << ik.unreachable[k];
    std::cout << '\n';
    if (!ik.unreachable.empty())
        std::cout << "first unreachable sample " << ik.unreachable.front() << ": "
                  << ik.reasons.front() << '\n';
}

int replayCommand(const ParsedArgs& args) {
    const std::string file = args.required("model");
    args.required("skill");  // a usage error before the model is read
    const PackagePaths packages = packagePaths(args);
    const int samples = args.intValue("samples", 100, 1, 10000000);
    const double duration = args.positiveValue("duration", 1.0);
    const VqCnmp model = loadModel(file);
    const int skill = skillArgument(args, model, file);
    const EeTrajectory played = decodedSkill(model, file, skill, duration, samples);

    const RobotModel robot = loadUrdf(
        args.has("robot") ? std::filesystem::path(args.required("robot")) : defaultRobotPath(),
        packages);
    const KinematicChain chain(robot, robot.root, args.valueOr("tip", defaultTipLink(robot)));
    if (chain.dof() == 0) {
        throw std::runtime_error(robot.source.string() + ": the chain " + chain.base() + " -> " +
                                 chain.tip() + " has no moving joints to follow the skill with");
    }
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    const ArmCollision world(chain, scene);
    const TrajectoryIk ik =
        solveTrajectoryIk(chain, played, sceneHomePosture(chain, scene, world), {}, &world);
    printTable(chain, played, ik);
    return ik.unreachable.empty() ? kExitOk : kExitFailure;
}

}  // namespace

int runReplay(const std::vector<std::string>& args) {
    return runCommand(replaySpec(), args, replayCommand);
}

}  // namespace sb::cli
