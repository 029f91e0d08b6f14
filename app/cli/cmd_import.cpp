// `skillbench-cli import`: reads demonstrations and saves them as a new project file.
#include <filesystem>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_options.h"
#include "core/data/ground_truth.h"
#include "core/project/project.h"

namespace sb::cli {
namespace {

CommandSpec importSpec() {
    CommandSpec spec{"import", "--data PATH [options] --out PROJECT", "", {}, "", 0, 0};
    spec.description =
        "PATH is a folder (every .csv/.tsv/.json file in it) or one .csv/.json/.npy file.\n"
        "Files that cannot be read are skipped and listed on stderr.";
    spec.options.push_back({"data", "PATH", "the demonstrations to import"});
    for (OptionSpec& o : importOptionSpecs()) spec.options.push_back(std::move(o));
    spec.options.push_back({"truth", "FILE", "ground-truth labels (JSON), for evaluation only"});
    spec.options.push_back({"out", "PROJECT", "the project file to write"});
    return spec;
}

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (const std::string& item : items) s += (s.empty() ? "" : ",") + item;
    return s;
}

int importCommand(const ParsedArgs& args) {
    namespace fs = std::filesystem;
    const fs::path data = fs::absolute(args.required("data"));
    const fs::path out = args.required("out");
    Project project;
    project.datasetSource = data;
    project.importOptions = importOptionsFrom(args);
    if (auto truth = args.value("truth")) {
        project.groundTruth = fs::absolute(*truth);
        loadGroundTruth(project.groundTruth);  // fail now rather than at evaluation time
    }
    const ImportResult result = importAndReport(data, project.importOptions, std::cerr);
    // The project keeps the map as it was decided, so reopening reads the columns alike.
    project.importOptions.pose = poseMapSpecOf(result.dataset.poseMap);
    saveProject(project, out);
    const Dataset& ds = result.dataset;
    std::cout << "imported " << ds.demos.size() << " demonstrations, " << ds.channelCount()
              << " channels (" << joined(ds.channels) << ") -> " << out.string() << '\n';
    return kExitOk;
}

}  // namespace

int runImport(const std::vector<std::string>& args) {
    return runCommand(importSpec(), args, importCommand);
}

}  // namespace sb::cli
