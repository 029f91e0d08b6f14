// Runs core's importDataset on a worker thread so a large folder never freezes the window.
#pragma once

#include <QFuture>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/data/demonstration.h"

namespace sb {

struct ImportOutcome {
    std::filesystem::path source;
    std::shared_ptr<const Dataset> dataset;  // null when nothing usable was found
    std::vector<Diagnostic> problems;        // skipped files, warnings, or the fatal error
    double seconds = 0.0;                    // wall time of the import
    std::filesystem::path groundTruth;       // labels file written with generated data

    bool ok() const { return dataset != nullptr; }
};

// Never throws: every failure becomes a Diagnostic in the outcome.
ImportOutcome runImport(const std::filesystem::path& source, const ImportOptions& options);

// runImport on Qt's global thread pool.
QFuture<ImportOutcome> startImport(const std::filesystem::path& source,
                                   const ImportOptions& options);

// Writes the built-in kitchen dataset (perSkill demos of each skill) to dir, then imports it,
// all on Qt's global thread pool.
QFuture<ImportOutcome> startKitchenImport(const std::filesystem::path& dir, int perSkill,
                                          std::uint64_t seed);

}  // namespace sb
