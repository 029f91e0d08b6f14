// `skillbench-cli label`: a label proposal for every skill of a model, from the offline labeler
// or a VLM, printed one line per skill and optionally written as the labels export.
#include <iostream>
#include <optional>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/grid_options.h"
#include "core/model/checkpoint.h"
#include "core/project/labels.h"
#include "core/util/atomic_file.h"
#include "core/util/number_text.h"
#include "core/vlm/skill_labeling.h"

namespace sb::cli {
namespace {

CommandSpec labelSpec() {
    CommandSpec spec{"label",
                     "--model MODEL [--provider offline|openai|gemini] [--base-url URL] "
                     "[--vlm-model NAME] [--grid RxC] [--timeout S] [--out labels.json] ...",
                     "",
                     {},
                     "",
                     0,
                     0};
    spec.description =
        "Proposes a label for every skill (code) of the model and prints one line per skill:\n"
        "`<id> <label or -> <confidence> <source>`. The provider defaults to offline without\n"
        "--base-url and to openai with it. API keys come from OPENAI_API_KEY or GEMINI_API_KEY\n"
        "only. --out writes the labels export (human labels empty, the proposals filled).\n"
        "A skill whose VLM answer fails is reported on stderr and the others go on; a refused\n"
        "key or an unreachable server ends the run. Exits with 1 when a skill got no proposal.\n"
        "The model needs the channels x,y,z,qx,qy,qz,qw,gripper (robot base frame).";
    spec.options.push_back({"model", "MODEL", "a model file written by `train` or `discover`"});
    spec.options.push_back({"provider", "P", "offline, openai or gemini"});
    spec.options.push_back({"base-url", "URL", "the VLM server (default: the provider's)"});
    spec.options.push_back({"vlm-model", "NAME", "the VLM's model name"});
    spec.options.push_back({"timeout", "S", "seconds per VLM request (default 120)"});
    for (const OptionSpec& o : sharedGridOptions()) spec.options.push_back(o);
    spec.options.push_back({"out", "FILE", "where the labels export JSON is written"});
    return spec;
}

// nullopt for offline.
std::optional<ProviderConfig> providerConfig(const ParsedArgs& args) {
    const std::string name = args.valueOr("provider", args.has("base-url") ? "openai" : "offline");
    if (name == "offline") return std::nullopt;
    ProviderConfig config;
    try {
        config.kind = providerFromName(name);
    } catch (const Error&) {
        throw UsageError("--provider " + name + ": expected offline, openai or gemini");
    }
    config.baseUrl = args.valueOr("base-url", "");
    config.model = args.valueOr("vlm-model", "");
    config.timeoutSeconds = args.positiveValue("timeout", 120.0);
    config.apiKey = resolveApiKey(config.kind, "");
    return config;
}

void printProposal(const LabelProposal& p) {
    const std::string label = p.action.empty() ? "-" : p.text;
    const std::string source = p.model.empty() ? p.provider : p.provider + ":" + p.model;
    std::cout << p.skillId << ' ' << label << ' ' << numberText("%.2f", p.confidence) << ' '
              << source << '\n';
}

int labelCommand(const ParsedArgs& args) {
    const std::string file = args.required("model");
    LabelingOptions options;
    options.vlm = providerConfig(args);
    const SkillRenderSettings settings = sharedGridSettings(args);
    options.grid = settings.grid;
    options.robot = settings.robot;
    const VqCnmp model = loadModel(file);
    std::vector<LabelProposal> proposals;
    int failed = 0;
    for (int code = 0; code < model.codes(); ++code) {
        const EeTrajectory played = decodedSkill(model, file, code, settings.duration);
        try {
            proposals.push_back(proposeLabel(settings.scene, code, played, options));
            printProposal(proposals.back());
        } catch (const VlmError& e) {
            // One bad answer costs one skill; a refused key or an unreachable server would
            // fail every skill the same way, so those end the run.
            const bool fatal = e.kind() == VlmErrorKind::Auth || e.kind() == VlmErrorKind::Network;
            ++failed;
            std::cerr << "skill " << code << ": " << e.what() << '\n';
            if (fatal) break;
        }
    }
    if (args.has("out") && !proposals.empty()) {
        const std::string out = args.required("out");
        writeFileAtomically(out, labelsExportJson({}, proposals).dump(4) + "\n");
        std::cout << "wrote " << out << '\n';
    }
    if (failed == 0) return kExitOk;
    std::cerr << "no proposal for " << model.codes() - int(proposals.size()) << " of "
              << model.codes() << " skills\n";
    return kExitFailure;
}

}  // namespace

int runLabel(const std::vector<std::string>& args) {
    return runCommand(labelSpec(), args, labelCommand);
}

}  // namespace sb::cli
