// The project file: a versioned JSON document saved atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/project/labels.h"

namespace sb {

inline constexpr int kProjectVersion = 1;
// File name suffix of project files (without the dot).
inline constexpr char kProjectSuffix[] = "sbproj";

// What a project holds. Sections later features fill (models, skills, labels, plans) are kept as
// JSON so a project written by this version round-trips them untouched.
struct Project {
    std::filesystem::path datasetSource;  // absolute in memory; stored relative to the file
    ImportOptions importOptions;
    std::filesystem::path groundTruth;  // optional labels file for evaluation only
    // The folder of the last finished skill discovery (report.json, selected.model, ...);
    // empty when none. Stored relative to the file like datasetSource.
    std::filesystem::path discoveryDir;
    // The folder of a discovery submitted to a Slurm cluster and not merged yet (its fold.json,
    // slurm.json); empty when none. Reopening the project watches it again.
    std::filesystem::path clusterDiscoveryDir;
    nlohmann::json models = nlohmann::json::array();
    nlohmann::json skills = nlohmann::json::array();
    nlohmann::json labels = nlohmann::json::array();
    nlohmann::json plans = nlohmann::json::array();
    // Machine label suggestions not yet accepted; optional in the file, so version 1 holds it.
    std::vector<LabelProposal> proposals;
};

// The project file's "dataset" block: where the demonstrations are and how they were read. A
// fold.json (a discovery fold run on a cluster) holds the same block. Paths are stored relative
// to baseDir when near it.
struct DatasetBlock {
    std::filesystem::path source;
    ImportOptions options;
};
nlohmann::json datasetBlockToJson(const DatasetBlock& block, const std::filesystem::path& baseDir);
// Reads doc["dataset"]; errors name `file` and the field ("dataset.options.resample").
DatasetBlock datasetBlockFromJson(const nlohmann::json& doc, const std::filesystem::path& file);

// Throws InputError naming the file (and the field) for unreadable, corrupt or newer files.
Project loadProject(const std::filesystem::path& file);

// Atomic: temp file in the same folder, fsync, previous version kept as FILE.bak, rename.
// Throws std::runtime_error (with the file name and errno text) when the disk refuses.
void saveProject(const Project& project, const std::filesystem::path& file);

nlohmann::json projectToJson(const Project& project, const std::filesystem::path& baseDir);
Project projectFromJson(const nlohmann::json& json, const std::filesystem::path& file);

}  // namespace sb
