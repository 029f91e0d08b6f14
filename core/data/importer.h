// Reading demonstrations from disk: CSV folders, id-column CSV, JSON and NumPy .npy.
#pragma once

#include <filesystem>

#include "core/data/demonstration.h"

namespace sb {

// Imports a folder (every .csv/.tsv/.json file in it, one or more demos each) or one file
// (.csv/.tsv/.txt, .json, .npy). Good files are loaded and bad ones listed in problems.
// Throws InputError when nothing usable was found (missing path, empty folder, every file bad,
// channels differing between all files...). After loading: time normalized to [0, 1] per demo,
// optional resampling, standardization statistics computed, zero-variance channels warned about.
ImportResult importDataset(const std::filesystem::path& path, const ImportOptions& options = {});

// Recomputes dataset.stats from its demos (used after import and after edits).
void computeStandardization(Dataset& dataset);

// Linear resampling of one demo to n samples evenly spaced in normalized time.
void resampleDemonstration(Demonstration& demo, int n);

}  // namespace sb
