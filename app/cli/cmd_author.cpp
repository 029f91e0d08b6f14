// `skillbench-cli author`: a demonstration (and variations of it) from authored keyframes.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/robot_options.h"
#include "core/data/ground_truth.h"
#include "core/robot/arm_path.h"
#include "core/robot/robot_model.h"
#include "core/sim/demonstrator.h"
#include "core/sim/keyframes.h"
#include "core/sim/variations.h"
#include "core/util/number_text.h"

namespace sb::cli {
namespace {

CommandSpec authorSpec() {
    CommandSpec spec{"author",
                     "(--keyframes FILE.json | --from-demo CSV) [--scene F] [--variations N] "
                     "[--seed S] [--noise SIGMA] [--label L] --out DIR",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Turns the keyframes (docs/formats.md: pose, gripper and time per key) into a\n"
        "demonstration: minimum-jerk motion between the keys, checked on the robot (IK sample by\n"
        "sample, no link inside the furniture) and run in the kitchen simulator (with a label,\n"
        "it must have the label's effect). Then, with --variations, moves the objects keys are\n"
        "relative to inside their regions, adds the noise, runs each and keeps those with the\n"
        "authored effect. Adds them all to the dataset folder DIR (demo_NNN.csv and its scene\n"
        "demo_NNN.scene.json; the label in labels.json). Exits with 1 when the authored demo\n"
        "fails, or when variations were asked for and none was kept.\n"
        "--from-demo takes the keys from a recorded demonstration instead (where the tool rests\n"
        "and the gripper changes; keys near the object it grasps follow it), in its own scene\n"
        "(demo_000.scene.json) and with its label from labels.json beside it, if there are.";
    spec.options.push_back({"keyframes", "FILE", "the keyframes file"});
    spec.options.push_back({"from-demo", "CSV", "a demonstration to take the keys from"});
    spec.options.push_back({"scene", "FILE",
                            "the scene the keys are set in (default: FILE's stem + .scene.json "
                            "beside it, else the built-in kitchen)"});
    spec.options.push_back({"variations", "N", "variations to keep (default 0)"});
    spec.options.push_back({"tries", "N", "runs at most for the variations (default 5 per one)"});
    spec.options.push_back({"seed", "S", "random seed of the variations (default 1)"});
    spec.options.push_back({"noise", "SIGMA", "Gaussian noise on x, y, z in metres (default 0)"});
    spec.options.push_back({"label", "L",
                            "the skill shown, e.g. \"pick(left cupboard)\" "
                            "(default: the file's label)"});
    spec.options.push_back({"robot", "URDF", "robot file (default: the bundled UR10)"});
    spec.options.push_back(packagePathOption());
    spec.options.push_back(
        {"tip", "LINK", "last link of the chain (default: tcp, tool0 or a leaf)"});
    spec.options.push_back({"out", "DIR", "dataset folder to add the demos to"});
    return spec;
}

std::filesystem::path scenePath(const ParsedArgs& args, const std::filesystem::path& keyframes) {
    if (args.has("scene")) return args.required("scene");
    return demoSceneOrDefault(keyframes);  // pick.json -> pick.scene.json
}

// "keys[3] (t=4.50 s)" or "between keys[2] and keys[3], at t=3.80 s" for the sample at time t.
std::string placeOf(const AuthoredDemo& demo, double t) {
    for (std::size_t i = 0; i < demo.keys.size(); ++i) {
        if (std::abs(demo.keys[i].time - t) < 1e-6) {
            return "keys[" + std::to_string(i) + "] (t=" + numberText("%.2f", t) + " s)";
        }
        if (i > 0 && demo.keys[i].time > t) {
            return "between keys[" + std::to_string(i - 1) + "] and keys[" + std::to_string(i) +
                   "], at t=" + numberText("%.2f", t) + " s";
        }
    }
    return "t=" + numberText("%.2f", t) + " s";
}

// The arm must get through the motion the way a replay draws it.
void checkOnTheRobot(const ParsedArgs& args, const KitchenScene& scene, const AuthoredDemo& demo,
                     const EeTrajectory& trajectory) {
    const RobotModel robot = loadUrdf(
        args.has("robot") ? std::filesystem::path(args.required("robot")) : defaultRobotPath(),
        packagePaths(args));
    const KinematicChain chain(robot, robot.root, args.valueOr("tip", defaultTipLink(robot)));
    const ArmCollision arm(chain, scene);
    const TrajectoryIk ik =
        solveTrajectoryIk(chain, trajectory, sceneHomePosture(chain, scene, arm), {}, &arm);
    if (ik.unreachable.empty()) return;
    const double t = trajectory.samples[static_cast<std::size_t>(ik.unreachable.front())].t;
    throw std::runtime_error("the robot cannot follow " + placeOf(demo, t) + ": " +
                             ik.reasons.front() + " (" + std::to_string(ik.unreachable.size()) +
                             " of " + std::to_string(trajectory.size()) + " samples unreachable)");
}

AuthoredDemo authoredFrom(const ParsedArgs& args, const std::filesystem::path& file,
                          const KitchenScene& scene) {
    AuthoredDemo demo = args.has("from-demo")
                            ? keysFromDemonstration(scene, loadTrajectoryCsv(file),
                                                    groundTruthBeside(file).value_or(""))
                            : loadKeyframes(file, scene);
    if (args.has("label")) demo.label = args.required("label");
    checkKeyframes(demo, scene, file);
    return demo;
}

int authorCommand(const ParsedArgs& args) {
    if (args.has("keyframes") == args.has("from-demo"))
        throw UsageError("give --keyframes FILE or --from-demo CSV");
    const std::filesystem::path file =
        args.required(args.has("keyframes") ? "keyframes" : "from-demo");
    const std::filesystem::path out = args.required("out");
    VariationOptions options;
    options.count = args.intValue("variations", 0, 0, 100000);
    options.tries = args.intValue("tries", 0, 0, 10000000);
    options.seed = args.seedValue("seed", 1);
    options.noise = args.noiseValue("noise");
    const std::filesystem::path sceneFile = scenePath(args, file);
    const KitchenScene scene = loadScene(sceneFile);
    const AuthoredDemo demo = authoredFrom(args, file, scene);
    std::cout << "scene: " << sceneFile.string() << "\n"
              << "keys: " << demo.keys.size() << ", " << numberText("%.2f", demo.keys.back().time)
              << " s" << (demo.label.empty() ? std::string() : ", labeled " + demo.label) << "\n";

    CollisionWorld world(scene);
    const AuthoredRun run = runAuthored(scene, world, demo);
    std::cout << traceText(scene, run.trace);
    if (!run.trace.success) {
        throw std::runtime_error(file.string() + ": the authored demonstration fails at " +
                                 run.trace.failure);
    }
    checkOnTheRobot(args, scene, demo, run.trajectory);

    std::vector<SceneDemo> demos = {{scene, run.trajectory}};
    VariationReport report;
    if (options.count > 0) {
        const int most = options.tries > 0 ? options.tries : 5 * options.count;
        const int every = std::max(1, most / 10);
        report = makeVariations(scene, demo, run.trace, options, [every](int tries, int kept) {
            if (tries % every == 0)
                std::cerr << "variations: " << kept << " kept of " << tries << " tries\n";
        });
        std::cout << "variations: " << report.summary() << "\n";
        for (SceneDemo& v : report.kept) demos.push_back(std::move(v));
    }
    const std::vector<std::string> names = addDemosToDataset(out, demos, demo.label);
    std::cout << "wrote " << names.front() << (names.size() > 1 ? " ... " + names.back() : "")
              << " (" << names.size() << (names.size() == 1 ? " demo" : " demos") << ") to "
              << out.string() << "\n";
    if (options.count > 0 && report.kept.empty()) {
        std::cerr << "skillbench-cli author: no variation was kept: " << report.summary() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

int runAuthor(const std::vector<std::string>& args) {
    return runCommand(authorSpec(), args, authorCommand);
}

}  // namespace sb::cli
