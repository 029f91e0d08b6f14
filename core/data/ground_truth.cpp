// Reading the evaluation-only labels file: a JSON object demo id -> skill name.
#include "core/data/ground_truth.h"

#include "core/util/diagnostic.h"
#include "core/util/text_file.h"

namespace sb {

GroundTruth loadGroundTruth(const std::filesystem::path& file) {
    const std::string text = readWholeFile(file);
    const nlohmann::json doc = parseJson(text, file);
    if (!doc.is_object()) {
        failAt(file, 0, 0,
               "expected an object mapping demo ids to skill names, got " + jsonTypeName(doc));
    }
    GroundTruth truth;
    truth.source = file;
    for (const auto& [id, skill] : doc.items()) {
        if (id.empty()) failAt(file, 0, 0, "empty demo id", id);
        if (!skill.is_string()) {
            failAt(file, 0, 0, "expected a skill name string, got " + jsonTypeName(skill), id);
        }
        std::string name = skill.get<std::string>();
        if (name.find_first_not_of(" \t") == std::string::npos) {
            failAt(file, 0, 0, "empty skill name", id);
        }
        truth.skillOf[id] = std::move(name);
    }
    return truth;
}

std::optional<std::string> groundTruthBeside(const std::filesystem::path& demo) {
    const std::filesystem::path truth = demo.parent_path() / "labels.json";
    std::error_code ec;
    if (!std::filesystem::exists(truth, ec)) return std::nullopt;
    const GroundTruth gt = loadGroundTruth(truth);
    const auto it = gt.skillOf.find(demo.stem().string());
    if (it == gt.skillOf.end()) return std::nullopt;
    return it->second;
}

}  // namespace sb
