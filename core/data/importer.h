// Reading demonstrations from disk: CSV folders, id-column CSV, JSON, NumPy .npy and robomimic
// HDF5, through the pose map.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stop_token>
#include <vector>

#include "core/data/demonstration.h"

namespace sb {

// Imports a folder (every .csv/.tsv/.json/.hdf5/.h5 file in it, one or more demos each) or one
// file (.csv/.tsv/.txt, .json, .npy, .hdf5/.h5). Good files are loaded and bad ones listed in
// problems. The pose map (options.pose, the rest detected; resolvePoseMap) then turns the
// mapped columns into the pose channels, and the time into seconds.
// Throws InputError when nothing usable was found (missing path, empty folder, every file bad,
// channels differing between all files, a pose map that names a missing column or stays
// ambiguous...). After loading: time normalized to [0, 1] per demo,
// optional resampling, standardization statistics computed, zero-variance channels warned about.
// `progress` hears (files read, files in all) after each file, on the importing thread. A stop
// request ends the import after the file being read, with `cancelled` set and no demos.
using ImportProgressFn = std::function<void(std::size_t read, std::size_t files)>;
ImportResult importDataset(const std::filesystem::path& path, const ImportOptions& options = {},
                           const ImportProgressFn& progress = {}, std::stop_token stop = {});

// Recomputes dataset.stats from its demos (used after import and after edits): mean and
// population standard deviation over every sample of every demo, per channel. A channel whose
// deviation is below 1e-9 * max(1, |mean|) gets scale 1; the returned warnings name each one.
std::vector<Diagnostic> computeStandardization(Dataset& dataset);

// Linear resampling of one demo to n >= 2 samples evenly spaced over its time span (which is
// [0, 1] once normalized). Throws sb::Error for n < 2 or a demo with < 2 samples.
void resampleDemonstration(Demonstration& demo, int n);

// Sets startTime and duration from the demo's time (file units) and maps time onto [0, 1].
// The time must be strictly increasing with at least 2 samples (the readers check this).
void normalizeTime(Demonstration& demo);

}  // namespace sb
