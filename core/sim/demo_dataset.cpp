// Writing generated demonstrations as a dataset folder: shuffled demo_NNN.csv plus labels.json.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>
#include <system_error>
#include "core/util/diagnostic.h"

#include "core/sim/demonstrator.h"
#include "core/sim/scene.h"
#include "core/sim/world_state.h"
#include "core/util/atomic_file.h"
#include "core/util/rng.h"
#include "core/util/text_file.h"

namespace sb {

std::filesystem::path demoScenePath(const std::filesystem::path& trajectory) {
    std::filesystem::path p = trajectory;
    return p.replace_extension(".scene.json");
}

std::filesystem::path demoSceneOrDefault(const std::filesystem::path& trajectory) {
    const std::filesystem::path own = demoScenePath(trajectory);
    std::error_code ec;
    return std::filesystem::exists(own, ec) ? own : defaultScenePath();
}

std::vector<std::string> writeDemoDataset(const std::filesystem::path& dir,
                                          const KitchenScene& scene,
                                          const std::vector<GeneratedDemo>& demos,
                                          std::uint64_t seed) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("cannot create " + dir.string() + ": " + ec.message());

    // Fisher-Yates with our own Rng so the order is the same on every platform.
    std::vector<std::size_t> order(demos.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    Rng rng(seed ^ 0x5eed5eed5eed5eedULL);
    for (std::size_t i = order.size(); i > 1; --i) {
        std::swap(order[i - 1], order[rng.below(i)]);
    }
    const int width =
        demos.size() > 1000 ? static_cast<int>(std::to_string(demos.size() - 1).size()) : 3;
    std::vector<std::string> ids(demos.size());
    nlohmann::json labels = nlohmann::json::object();
    AtomicWriteOptions options;
    options.keepBackup = false;
    for (std::size_t n = 0; n < order.size(); ++n) {
        char name[32];
        std::snprintf(name, sizeof name, "demo_%0*zu", width, n);
        const GeneratedDemo& demo = demos[order[n]];
        ids[order[n]] = name;
        labels[name] = demo.label;
        const std::filesystem::path csv = dir / (std::string(name) + ".csv");
        writeFileAtomically(csv, trajectoryCsv(demo.trajectory), options);
        writeFileAtomically(demoScenePath(csv), sceneJsonText(sceneAt(scene, demo.start)), options);
    }
    writeFileAtomically(dir / "labels.json", labels.dump(2) + "\n", options);
    return ids;
}

std::vector<std::string> addDemosToDataset(const std::filesystem::path& dir,
                                           const std::vector<SceneDemo>& demos,
                                           const std::string& label) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("cannot create " + dir.string() + ": " + ec.message());
    nlohmann::json labels = nlohmann::json::object();
    const std::filesystem::path labelsFile = dir / "labels.json";
    if (!label.empty() && std::filesystem::exists(labelsFile)) {
        labels = parseJson(readWholeFile(labelsFile), labelsFile);
        if (!labels.is_object()) failAt(labelsFile, 0, 0, "expected an object of demo: label");
    }
    AtomicWriteOptions options;
    options.keepBackup = false;
    std::vector<std::string> names;
    std::size_t n = 0;
    for (const SceneDemo& demo : demos) {
        char name[32];
        do {
            std::snprintf(name, sizeof name, "demo_%03zu", n++);
        } while (std::filesystem::exists(dir / (std::string(name) + ".csv")));
        const std::filesystem::path csv = dir / (std::string(name) + ".csv");
        writeFileAtomically(demoScenePath(csv), sceneJsonText(demo.scene), options);
        writeFileAtomically(csv, trajectoryCsv(demo.trajectory), options);
        if (!label.empty()) labels[name] = label;
        names.push_back(name);
    }
    if (!label.empty()) writeFileAtomically(labelsFile, labels.dump(2) + "\n", options);
    return names;
}

void writeKitchenDataset(const std::filesystem::path& dir, int perSkill, std::uint64_t seed) {
    const KitchenScene scene = loadDefaultScene();
    writeDemoDataset(dir, scene, generateDemos(scene, kitchenSkills(scene), perSkill, seed), seed);
}

}  // namespace sb
