// `skillbench-cli render-grid`: the snapshot grid and environment frame a VLM would be shown for
// one skill of a model, written as PNG files.
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/grid_options.h"
#include "core/model/checkpoint.h"
#include "core/render/kitchen_replay.h"
#include "core/render/snapshot_grid.h"
#include "core/sim/demonstrator.h"

namespace sb::cli {
namespace {

CommandSpec renderGridSpec() {
    CommandSpec spec{"render-grid",
                     "--model MODEL --skill ID [--scene FILE] [--robot URDF] "
                     "[--package-path NAME=DIR ...] [--grid RxC] [--view V] [--size WxH] "
                     "[--duration S] --out FILE.png [--environment FILE.png]",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Decodes the skill's mean (as `replay` does), plays it in the kitchen from the world a\n"
        "replay starts from, and writes the R x C snapshot grid to --out and one frame of the\n"
        "whole environment to --environment (default: FILE-environment.png beside --out).\n"
        "The model needs the channels x,y,z,qx,qy,qz,qw,gripper (robot base frame).";
    spec.options.push_back({"model", "MODEL", "a model file written by `train` or `discover`"});
    spec.options.push_back({"skill", "ID", "the skill (code) to render"});
    for (const OptionSpec& o : sharedGridOptions()) spec.options.push_back(o);
    spec.options.push_back({"out", "FILE.png", "where the grid is written (PNG or JPEG)"});
    spec.options.push_back({"environment", "FILE.png", "where the environment frame is written"});
    return spec;
}

int renderGridCommand(const ParsedArgs& args) {
    const std::string file = args.required("model");
    args.required("skill");  // a usage error before the model is read
    const std::filesystem::path out = args.required("out");
    const SkillRenderSettings settings = sharedGridSettings(args);
    const VqCnmp model = loadModel(file);
    const int skill = skillArgument(args, model, file);
    const EeTrajectory played = decodedSkill(model, file, skill, settings.duration);
    const KitchenReplay replay(settings.scene, replayStart(settings.scene, played), played, {},
                               settings.robot);
    if (!replay.hasRobot())
        std::cerr << "warning: the grid shows the gripper marker, not an arm: "
                  << replay.armProblem() << "\n";
    const SnapshotGrid grid = renderSnapshotGrid(replay, settings.grid);
    std::filesystem::path environment = args.valueOr("environment", "");
    if (environment.empty())
        environment = out.parent_path() / (out.stem().string() + "-environment.png");
    writeImage(grid.image, out);
    writeImage(grid.environment, environment);
    std::cout << "grid: " << out.string() << " (" << grid.image.cols << "x" << grid.image.rows
              << ")\nenvironment: " << environment.string() << " (" << grid.environment.cols << "x"
              << grid.environment.rows << ")\n";
    return kExitOk;
}

}  // namespace

int runRenderGrid(const std::vector<std::string>& args) {
    return runCommand(renderGridSpec(), args, renderGridCommand);
}

}  // namespace sb::cli
