// `skillbench-cli info`: one line per demonstration of a dataset or of a project's dataset.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_options.h"
#include "core/data/summary.h"
#include "core/project/project.h"

namespace sb::cli {
namespace {

CommandSpec infoSpec() {
    CommandSpec spec{"info", "--data PATH [options] | --project FILE", "", {}, "", 0, 0};
    spec.description =
        "Prints the pose map used (which columns are position, orientation, gripper, time), then\n"
        "per demonstration: id, samples, duration, then each channel as name[min,max].\n"
        "With --project the dataset is re-imported from the project's source and options.";
    spec.options.push_back({"data", "PATH", "a folder or file of demonstrations"});
    for (OptionSpec& o : importOptionSpecs()) spec.options.push_back(std::move(o));
    spec.options.push_back({"project", "FILE", "a project file written by `import`"});
    return spec;
}

int infoCommand(const ParsedArgs& args) {
    const bool fromProject = args.has("project");
    if (fromProject == args.has("data")) {
        throw UsageError("give either --data or --project");
    }
    if (fromProject && hasImportOptions(args)) {
        throw UsageError("--project already holds the import options; give them with --data only");
    }
    ImportResult result;
    if (fromProject) {
        const Project project = loadProject(args.required("project"));
        result = importAndReport(project.datasetSource, project.importOptions, std::cout);
    } else {
        result = importAndReport(args.required("data"), importOptionsFrom(args), std::cout);
    }
    std::cout << summarizeDataset(result.dataset);
    return kExitOk;
}

}  // namespace

int runInfo(const std::vector<std::string>& args) {
    return runCommand(infoSpec(), args, infoCommand);
}

}  // namespace sb::cli
