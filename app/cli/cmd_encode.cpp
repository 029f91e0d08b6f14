// `skillbench-cli encode`: the code a trained model gives each demonstration of a dataset.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_options.h"
#include "core/model/checkpoint.h"

namespace sb::cli {
namespace {

CommandSpec encodeSpec() {
    CommandSpec spec{"encode", "--model MODEL --data PATH [options]", "", {}, "", 0, 0};
    spec.description =
        "Prints `<demo id> <code>` per demonstration. The model's columns and pose map are\n"
        "read unless --channels or the pose options say otherwise.";
    spec.options.push_back({"model", "MODEL", "a model file written by `train`"});
    spec.options.push_back({"data", "PATH", "a folder or file of demonstrations"});
    for (OptionSpec& o : importOptionSpecs()) spec.options.push_back(std::move(o));
    return spec;
}

int encodeCommand(const ParsedArgs& args) {
    const VqCnmp model = loadModel(args.required("model"));
    ImportOptions options = importOptionsFrom(args);
    // The model's own pose map reads the data as the training did, unless told otherwise.
    const PoseMap& map = model.poseMap();
    if (map.known() && options.pose.empty()) options.pose = poseMapSpecOf(map);
    if (options.channels.empty())
        options.channels = map.known() ? sourceColumns(map) : model.channels();
    const ImportResult imported = importAndReport(args.required("data"), options, std::cerr);
    if (imported.dataset.channels != model.channels()) {
        std::string names;
        for (const std::string& c : model.channels()) {
            if (!names.empty()) names += ',';
            names += c;
        }
        throw std::runtime_error("the data's channels differ from the model's (" + names + ")");
    }
    for (const Demonstration& demo : imported.dataset.demos)
        std::cout << demo.id << ' ' << model.encode(demo).code << '\n';
    return kExitOk;
}

}  // namespace

int runEncode(const std::vector<std::string>& args) {
    return runCommand(encodeSpec(), args, encodeCommand);
}

}  // namespace sb::cli
