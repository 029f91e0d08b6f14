// `skillbench-cli generate`: scripted kitchen demonstrations written as a dataset folder.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/sim/demonstrator.h"
#include "core/sim/execution.h"

namespace sb::cli {
namespace {

CommandSpec generateSpec() {
    CommandSpec spec{
        "generate",
        "[--scene FILE] --per-skill N --seed S [--noise SIGMA] [--skills LIST] --out DIR",
        "",
        {},
        "",
        0,
        0};
    spec.description =
        "Writes DIR/demo_000.csv ... (columns t,x,y,z,qx,qy,qz,qw,gripper; base frame; order\n"
        "shuffled so names reveal nothing) and DIR/labels.json (ground truth, for evaluation\n"
        "only). Every demonstration is executed in the simulator before it is written.";
    spec.options.push_back({"scene", "FILE", "scene file (default: the built-in kitchen)"});
    spec.options.push_back({"per-skill", "N", "demonstrations per skill"});
    spec.options.push_back({"seed", "S", "random seed (same seed, same files)"});
    spec.options.push_back({"noise", "SIGMA", "Gaussian noise on x, y, z in metres (default 0)"});
    spec.options.push_back({"skills", "LIST",
                            "comma-separated labels, e.g. \"pick(pot),place(pot)\" (default: all)",
                            true});
    spec.options.push_back({"samples", "N", "samples per demonstration (default 200)"});
    spec.options.push_back({"out", "DIR", "folder to write (created if missing)"});
    return spec;
}

std::vector<SkillSpec> skillsFrom(const ParsedArgs& args, const KitchenScene& scene) {
    const std::vector<std::string> labels = args.list("skills");
    if (labels.empty()) return kitchenSkills(scene);
    std::vector<SkillSpec> skills;
    for (const std::string& label : labels) {
        const auto skill = parseSkillLabel(scene, label);
        if (!skill) {
            throw UsageError("unknown skill '" + label + "' (known: " + skillList(scene) + ")");
        }
        skills.push_back(*skill);
    }
    return skills;
}

int generateCommand(const ParsedArgs& args) {
    if (!args.has("per-skill")) throw UsageError("missing required option --per-skill");
    const int perSkill = args.intValue("per-skill", 0, 1, 100000);
    args.required("seed");
    const std::uint64_t seed = args.seedValue("seed", 0);
    const std::filesystem::path out = args.required("out");
    DemoOptions options;
    options.noise = args.noiseValue("noise");
    options.samples = args.intValue("samples", 200, 2, 100000);
    const KitchenScene scene =
        args.has("scene") ? loadScene(args.required("scene")) : loadDefaultScene();
    const std::vector<SkillSpec> skills = skillsFrom(args, scene);

    const std::vector<GeneratedDemo> demos = generateDemos(scene, skills, perSkill, seed, options);
    CollisionWorld world(scene);
    int achieved = 0;
    for (const GeneratedDemo& d : demos) {
        const ExecutionTrace t = execute(scene, world, d.start, d.trajectory);
        const SymbolicState after = symbolicState(scene, t.after);
        bool ok = t.success;
        for (const Fact& f : skillEffect(scene, d.skill, d.object)) ok = ok && after.holds(f);
        achieved += ok;
    }
    writeDemoDataset(out, scene, demos, seed);
    std::cout << "wrote " << demos.size() << " demonstrations (" << skills.size() << " skills x "
              << perSkill << ") to " << out.string() << "\n"
              << "ground truth: " << (out / "labels.json").string() << "\n"
              << "simulated: " << achieved << " of " << demos.size()
              << " achieve their intended effect\n";
    if (achieved < static_cast<int>(demos.size()) && options.noise == 0.0) {
        std::cerr << "skillbench-cli generate: warning: some noiseless demonstrations fail in "
                     "this scene; check its regions and demo areas\n";
    }
    return kExitOk;
}

}  // namespace

int runGenerate(const std::vector<std::string>& args) {
    return runCommand(generateSpec(), args, generateCommand);
}

}  // namespace sb::cli
