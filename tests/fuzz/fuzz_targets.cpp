// Each target hands the input to one reader the way the CLI and the GUI do: file readers get
// it as a file on disk with the extension they expect, text parsers get the text.
#include "tests/fuzz/fuzz_targets.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/data/ground_truth.h"
#include "core/data/importer.h"
#include "core/data/pose_map.h"
#include "core/discovery/discovery.h"
#include "core/model/checkpoint.h"
#include "core/plan/goal.h"
#include "core/plan/llm_planner.h"
#include "core/plan/plan_file.h"
#include "core/plan/skill_library.h"
#include "core/project/label_schema.h"
#include "core/project/labels.h"
#include "core/project/project.h"
#include "core/sim/keyframes.h"
#include "core/sim/scene.h"
#include "core/util/diagnostic.h"
#include "core/util/text_file.h"
#include "core/vlm/answer.h"
#include "tests/support/temp_dir.h"

namespace sb::fuzz {
namespace {

namespace fs = std::filesystem;

// One folder per process for the inputs that must be files, removed when the process ends.
const fs::path& scratch() {
    static const fs::path dir = [] {
        const fs::path base =
            fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
        const fs::path d = base / ("skillbench-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(scratch(), ec);
        });
        return d;
    }();
    return dir;
}

fs::path asFile(std::string_view input, const std::string& name) {
    test::writeFile(scratch() / name, std::string(input));
    return scratch() / name;
}

const KitchenScene& kitchen() {
    static const KitchenScene scene = loadDefaultScene();
    return scene;
}

void importAs(std::string_view input, const std::string& name) {
    const ImportResult result = importDataset(asFile(input, name));
    if (result.dataset.demos.empty() && !result.hasErrors() && !result.cancelled)
        throw Error("an import without demonstrations must say why");
}

void csv(std::string_view in) { importAs(in, "demo.csv"); }
void jsonDemo(std::string_view in) { importAs(in, "demo.json"); }
void npy(std::string_view in) { importAs(in, "demo.npy"); }
void hdf5(std::string_view in) { importAs(in, "demo.hdf5"); }
void project(std::string_view in) { loadProject(asFile(in, "project.sbproj")); }
void scene(std::string_view in) { parseScene(in, "scene.json"); }
void report(std::string_view in) { loadReport(asFile(in, "report.json")); }
void groundTruth(std::string_view in) { loadGroundTruth(asFile(in, "labels.json")); }
void poseMap(std::string_view in) { loadPoseMapSpec(asFile(in, "pose.json")); }
void keyframes(std::string_view in) { parseKeyframes(in, "keys.json", kitchen()); }
void goal(std::string_view in) { parseGoal(kitchen(), in); }
void llmPlan(std::string_view in) { parsePlanAnswer(kitchen(), std::string(in)); }

// The payload parser, reached past the checksum: a model file (magic, version, size, crc) gets
// its size and crc recomputed, keeping its version; anything else becomes the payload of a
// current-version file.
void checkpoint(std::string_view in) {
    const std::string_view magic = "SBVQCNMP";
    const size_t header = magic.size() + 4 + 8 + 4;
    std::uint32_t version = kCheckpointVersion;
    if (in.size() >= header && in.substr(0, magic.size()) == magic) {
        std::memcpy(&version, in.data() + magic.size(), 4);  // little-endian, as written
        in.remove_prefix(header);
    }
    std::string bytes(magic);
    auto put = [&bytes](std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) bytes.push_back(char(v >> (8 * i)));
    };
    put(version, 4);
    put(in.size(), 8);
    put(crc32(in), 4);
    bytes += in;
    deserializeModel(bytes, "fuzz.model");
}

// A labels file as `run --labels` reads it: the project's array, or an export with proposals.
void labels(std::string_view in) { readLabelsFile(asFile(in, "labels.json"), true); }

void plan(std::string_view in) {
    const nlohmann::json j = parseJson(in, "plan.json");
    planSourceFromJson(j, "plan.json", "plan");
    planFromJson(kitchen(), j, "plan.json", "plan");
    if (j.is_object() && j.contains("goal")) goalFromJson(kitchen(), j["goal"]);
}

void vlmAnswer(std::string_view in) {
    const std::string answer(in);
    parseSkillAnswer(answer, labelSchema(kitchen()));
    parseVerdict(answer);
}

}  // namespace

const std::vector<Target>& targets() {
    static const std::vector<Target> all = {
        {"csv", "fuzz-seeds/csv", csv},
        {"json_demo", "fuzz-seeds/json_demo", jsonDemo},
        {"npy", "fuzz-seeds/npy", npy},
        {"hdf5", "fuzz-seeds/hdf5", hdf5},
        {"project", "fuzz-seeds/project", project},
        {"scene", "fuzz-seeds/scene", scene},
        {"checkpoint", "fuzz-seeds/checkpoint", checkpoint},
        {"report", "fuzz-seeds/report", report},
        {"labels", "fuzz-seeds/labels", labels},
        {"ground_truth", "fuzz-seeds/ground_truth", groundTruth},
        {"pose_map", "fuzz-seeds/pose_map", poseMap},
        {"plan", "fuzz-seeds/plan", plan},
        {"keyframes", "fuzz-seeds/keyframes", keyframes},
        {"goal", "fuzz-seeds/goal", goal},
        {"vlm_answer", "fuzz-seeds/vlm_answer", vlmAnswer},
        {"llm_plan", "fuzz-seeds/llm_plan", llmPlan},
    };
    return all;
}

const Target* findTarget(std::string_view name) {
    for (const Target& t : targets())
        if (t.name == name) return &t;
    return nullptr;
}

std::string feed(const Target& target, std::string_view input) {
    try {
        target.read(input);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

}  // namespace sb::fuzz
