// `skillbench-cli decode`: the trajectory (mean and sigma per channel) of one skill code, CSV.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/model/checkpoint.h"
#include "core/model/model_text.h"

namespace sb::cli {
namespace {

CommandSpec decodeSpec() {
    CommandSpec spec{"decode", "--model MODEL --code K [--samples N]", "", {}, "", 0, 0};
    spec.description =
        "Prints CSV: t,<columns>,sigma_<channels>, N rows at evenly spaced normalized times.\n"
        "The mean is in the data's own columns and units (the model's pose map); sigma is per\n"
        "pose channel (x,y,z in metres in the robot base frame, qx..qw, gripper 0..1).";
    spec.options.push_back({"model", "MODEL", "a model file written by `train`"});
    spec.options.push_back({"code", "K", "the codebook vector to decode"});
    spec.options.push_back({"samples", "N", "number of rows (default 100)"});
    return spec;
}

int decodeCommand(const ParsedArgs& args) {
    const VqCnmp model = loadModel(args.required("model"));
    args.required("code");
    const int code = args.intValue("code", 0, 0, model.codes() - 1);
    const int samples = args.intValue("samples", 100, 1, 10000000);
    std::cout << decodingToCsv(model, model.decode(code, VqCnmp::evenTimes(samples)));
    return kExitOk;
}

}  // namespace

int runDecode(const std::vector<std::string>& args) {
    return runCommand(decodeSpec(), args, decodeCommand);
}

}  // namespace sb::cli
