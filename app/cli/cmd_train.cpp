// `skillbench-cli train`: trains one VQ-CNMP on a dataset and saves it.
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_options.h"
#include "core/model/checkpoint.h"
#include "core/model/model_text.h"
#include "core/model/trainer.h"

namespace sb::cli {
namespace {

CommandSpec trainSpec() {
    CommandSpec spec{"train", "--data PATH --out MODEL [options]", "", {}, "", 0, 0};
    spec.description =
        "Trains a VQ-CNMP, printing progress lines, then\n"
        "`trained: iterations=N seconds=S it_per_s=R loss=L` and one `<demo id> <code>` per\n"
        "demonstration.";
    spec.options.push_back({"data", "PATH", "a folder or file of demonstrations"});
    for (OptionSpec& o : importOptionSpecs()) spec.options.push_back(std::move(o));
    spec.options.push_back({"codes", "K", "size of the skill space (default 10)"});
    spec.options.push_back({"iterations", "N", "iteration budget (default 10000)"});
    spec.options.push_back({"seed", "S", "random seed (default 1)"});
    spec.options.push_back({"batch", "B", "demonstrations per iteration (default 8)"});
    spec.options.push_back({"lr", "X", "Adam learning rate (default 0.001)"});
    spec.options.push_back({"warmup", "N", "iterations before the k-means++ codebook init"});
    spec.options.push_back(
        {"plain-vq", "",
         "the paper's VQ: no codebook init, dead-code restart or decoder-fit assignment"});
    spec.options.push_back({"progress", "N", "iterations between progress lines (default 500)"});
    spec.options.push_back(
        {"assign", "FILE", "forced assignment: JSON {\"demo id\": code or \"label\"}"});
    spec.options.push_back({"out", "MODEL", "the model file to write"});
    return spec;
}

int trainCommand(const ParsedArgs& args) {
    const std::string out = args.required("out");
    const ImportResult imported =
        importAndReport(args.required("data"), importOptionsFrom(args), std::cerr);
    const Dataset& data = imported.dataset;
    ModelConfig model;
    model.codes = args.intValue("codes", model.codes, 1, 100000);
    TrainConfig config;
    config.iterations = args.intValue("iterations", config.iterations, 1, 2000000000);
    config.batch = args.intValue("batch", config.batch, 1, 100000);
    config.learningRate = args.positiveValue("lr", config.learningRate);
    config.warmup = args.intValue("warmup", config.warmup, 0, 2000000000);
    config.progressInterval = args.intValue("progress", 500, 1, 2000000000);
    if (args.has("plain-vq"))
        config.codebookInit = config.restartDeadCodes = config.fitAssignment = false;
    const int seed = args.intValue("seed", 1, 0, 2147483647);
    if (const auto file = args.value("assign")) {
        std::vector<std::string> warnings;
        config.assignment = loadAssignment(*file, data, model.codes, warnings);
        for (const std::string& w : warnings) std::cerr << "warning: " << w << '\n';
    }
    const TrainResult result =
        train(data, model, config, std::uint64_t(seed),
              [](const TrainProgress& p) { std::cout << formatProgress(p) << std::endl; });
    saveModel(result.model, out);
    const TrainingRecord& r = result.model.record();
    std::cout << "trained: iterations=" << r.iterations << " seconds=" << r.seconds
              << " it_per_s=" << (r.seconds > 0 ? r.iterations / r.seconds : 0.0)
              << " loss=" << r.finalLoss.total << '\n';
    for (size_t d = 0; d < data.demos.size(); ++d)
        std::cout << data.demos[d].id << ' ' << result.assignment[d] << '\n';
    return kExitOk;
}

}  // namespace

int runTrain(const std::vector<std::string>& args) {
    return runCommand(trainSpec(), args, trainCommand);
}

}  // namespace sb::cli
