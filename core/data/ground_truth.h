// Ground-truth skill labels (demo id -> skill name), read only by metrics and evaluation.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace sb {

struct GroundTruth {
    std::filesystem::path source;
    std::map<std::string, std::string> skillOf;  // demo id -> skill name
};

// Reads a JSON object {"demo_000": "pick(left cupboard)", ...}. Throws InputError naming the
// file and the offending field on anything else.
GroundTruth loadGroundTruth(const std::filesystem::path& file);

// The skill labels.json beside a demo file gives it (by its stem), if there is such a file and
// entry. Throws InputError for a labels.json that cannot be read.
std::optional<std::string> groundTruthBeside(const std::filesystem::path& demo);

}  // namespace sb
