// `skillbench-cli simulate`: executes trajectories in the kitchen and prints what happened.
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/data/ground_truth.h"
#include "core/sim/demonstrator.h"
#include "core/sim/execution.h"
#include "core/sim/trajectory.h"

namespace sb::cli {
namespace {

CommandSpec simulateSpec() {
    CommandSpec spec{
        "simulate", "[--scene FILE] --trajectory CSV [--trajectory CSV ...] [--label L ...]",
        "",         {},
        "",         0,
        0};
    spec.description =
        "Executes the trajectories one after the other and prints each trace, then the final\n"
        "symbolic state (columns t,x,y,z,qx,qy,qz,qw,gripper in the robot base frame; gripper 1\n"
        "open, 0 closed). The run starts from the initial state of --scene, else of the first\n"
        "trajectory's own scene (demo_000.scene.json beside demo_000.csv, as `generate` and\n"
        "`author` write them), else of the built-in kitchen. A trajectory with a label (--label,\n"
        "else its entry in labels.json beside it) must also have the label's effect. Stops at the\n"
        "first failure (collision, fall, effect missing) and exits with 1.";
    spec.options.push_back({"scene", "FILE",
                            "scene file (default: the trajectory's own, else the "
                            "built-in kitchen)"});
    spec.options.push_back({"trajectory", "CSV", "a trajectory to execute (repeatable)", true});
    spec.options.push_back(
        {"label", "L", "the skill a trajectory performs, one per --trajectory", true});
    spec.options.push_back({"world", "", "also print every object's status and position"});
    return spec;
}

std::filesystem::path scenePath(const ParsedArgs& args, const std::string& firstTrajectory) {
    if (args.has("scene")) return args.required("scene");
    return demoSceneOrDefault(firstTrajectory);
}

// The labels, one per trajectory: --label, or the trajectory's entry in labels.json beside it.
std::vector<std::optional<std::string>> labelsOf(const ParsedArgs& args,
                                                 const std::vector<std::string>& files) {
    const std::vector<std::string> given = args.values("label");
    if (!given.empty() && given.size() != files.size()) {
        throw UsageError("give one --label per --trajectory (" + std::to_string(files.size()) +
                         " trajectories, " + std::to_string(given.size()) + " labels)");
    }
    std::vector<std::optional<std::string>> labels(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (!given.empty()) {
            labels[i] = given[i];
            continue;
        }
        labels[i] = groundTruthBeside(files[i]);
    }
    return labels;
}

SkillSpec skillOf(const KitchenScene& scene, const std::string& label) {
    const std::optional<SkillSpec> skill = parseSkillLabel(scene, label);
    if (skill) return *skill;
    throw UsageError("label '" + label + "' is no skill of " + scene.source.string() +
                     " (known: " + skillList(scene) + ")");
}

int simulateCommand(const ParsedArgs& args) {
    const std::vector<std::string> files = args.values("trajectory");
    if (files.empty()) throw UsageError("missing required option --trajectory");
    const std::vector<std::optional<std::string>> labels = labelsOf(args, files);
    const std::filesystem::path sceneFile = scenePath(args, files.front());
    const KitchenScene scene = loadScene(sceneFile);
    std::vector<EeTrajectory> trajectories;
    for (const std::string& f : files) trajectories.push_back(loadTrajectoryCsv(f));
    std::cout << "scene: " << sceneFile.string() << "\n";

    CollisionWorld world(scene);
    WorldState state = initialState(scene);
    bool ok = true;
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
        std::cout << "== " << files[i] << " (" << trajectories[i].size() << " samples"
                  << (labels[i] ? ", labeled " + *labels[i] : std::string()) << ")\n";
        if (!ok) {
            std::cout << "skipped: an earlier trajectory failed\n";
            continue;
        }
        ExecutionTrace trace = execute(scene, world, state, trajectories[i]);
        if (labels[i]) requireEffect(scene, skillOf(scene, *labels[i]), trace);
        std::cout << traceText(scene, trace);
        state = trace.after;
        ok = trace.success;
    }
    std::cout << "== final state\n"
              << (args.has("world") ? worldText(scene, state)
                                    : symbolicText(scene, symbolicState(scene, state)));
    return ok ? kExitOk : kExitFailure;
}

}  // namespace

int runSimulate(const std::vector<std::string>& args) {
    return runCommand(simulateSpec(), args, simulateCommand);
}

}  // namespace sb::cli
