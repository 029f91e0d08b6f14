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
        "Prints `<demo id> <code>` per demonstration. The model's channels are read unless\n"
        "--channels says otherwise.";
    spec.options.push_back({"model", "MODEL", "a model file written by `train`"});
    spec.options.push_back({"data", "PATH", "a folder or file of demonstrations"});
    for (OptionSpec& o : importOptionSpecs()) spec.options.push_back(std::move(o));
    return spec;
}

int encodeCommand(const ParsedArgs& args) {
    const VqCnmp model = loadModel(args.required("model"));
    ImportOptions options = importOptionsFrom(args);
    if (options.channels.empty()) options.channels = model.channels();
    const ImportResult imported = importAndReport(args.required("data"), options);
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
