// Core's importDataset as the GUI runs it on a worker thread: never throws, and says how long it
// took and what went wrong.
#pragma once

#include <filesystem>
#include <memory>
#include <stop_token>
#include <vector>

#include "core/data/demonstration.h"
#include "core/data/importer.h"

namespace sb {

struct ImportOutcome {
    std::filesystem::path source;
    std::shared_ptr<const Dataset> dataset;  // null when nothing usable was found
    std::vector<Diagnostic> problems;        // skipped files, warnings, or the fatal error
    double seconds = 0.0;                    // wall time of the import
    std::filesystem::path groundTruth;       // labels file written with generated data
    bool cancelled = false;                  // stopped on request: no dataset, no problems

    bool ok() const { return dataset != nullptr; }
};

// Every failure becomes a Diagnostic in the outcome; a stop request ends it between two files.
ImportOutcome runImport(const std::filesystem::path& source, const ImportOptions& options,
                        const ImportProgressFn& progress = {}, std::stop_token stop = {});

// Writes the built-in kitchen dataset (perSkill demos of each skill) to dir, then imports it.
ImportOutcome runKitchenImport(const std::filesystem::path& dir, int perSkill, std::uint64_t seed,
                               const ImportProgressFn& progress = {}, std::stop_token stop = {});

}  // namespace sb
