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

    bool ok() const { return dataset != nullptr; }
};

// Never throws: every failure becomes a Diagnostic in the outcome.
ImportOutcome runImport(const std::filesystem::path& source, const ImportOptions& options);

// runImport on Qt's global thread pool.
QFuture<ImportOutcome> startImport(const std::filesystem::path& source,
                                   const ImportOptions& options);

}  // namespace sb
