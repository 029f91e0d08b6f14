// `skillbench-cli simulate`: executes trajectories in the kitchen and prints what happened.
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/sim/execution.h"
#include "core/sim/trajectory.h"

namespace sb::cli {
namespace {

CommandSpec simulateSpec() {
    CommandSpec spec{
        "simulate", "[--scene FILE] --trajectory CSV [--trajectory CSV ...]", "", {}, "", 0, 0};
    spec.description =
        "Executes the trajectories one after the other from the scene's initial state\n"
        "(columns t,x,y,z,qx,qy,qz,qw,gripper in the robot base frame; gripper 1 open, 0 closed)\n"
        "and prints each trace, then the final symbolic state. Stops at the first failure\n"
        "(collision, fall) and exits with 1.";
    spec.options.push_back({"scene", "FILE", "scene file (default: the built-in kitchen)"});
    spec.options.push_back({"trajectory", "CSV", "a trajectory to execute (repeatable)", true});
    spec.options.push_back({"world", "", "also print every object's status and position"});
    return spec;
}

int simulateCommand(const ParsedArgs& args) {
    const std::vector<std::string> files = args.values("trajectory");
    if (files.empty()) throw UsageError("missing required option --trajectory");
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    std::vector<EeTrajectory> trajectories;
    for (const std::string& f : files) trajectories.push_back(loadTrajectoryCsv(f));

    CollisionWorld world(scene);
    WorldState state = initialState(scene);
    bool ok = true;
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
        std::cout << "== " << files[i] << " (" << trajectories[i].size() << " samples)\n";
        if (!ok) {
            std::cout << "skipped: an earlier trajectory failed\n";
            continue;
        }
        const ExecutionTrace trace = execute(scene, world, state, trajectories[i]);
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
