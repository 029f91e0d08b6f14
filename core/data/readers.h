// The per-format file readers behind importDataset (CSV, JSON, npy, robomimic HDF5). Each reads one
// file into demonstrations whose time is still in the file's units.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/util/diagnostic.h"

namespace sb {

// What one file held. File-level failures are thrown as InputError; a demo that is unusable on
// its own (too short, time not increasing) is left out and listed in problems.
struct FileContents {
    std::vector<std::string> channels;
    std::vector<Demonstration> demos;  // time in file units; source set to the file
    std::string time;                  // the time column(s) used, e.g. "t", "secs+nsecs"
    std::vector<std::string> ignored;  // time-like columns left out of the channels
    std::vector<Diagnostic> problems;
};

FileContents readCsvFile(const std::filesystem::path& file, const ImportOptions& options);
FileContents readJsonFile(const std::filesystem::path& file, const ImportOptions& options);
FileContents readNpyFile(const std::filesystem::path& file, const ImportOptions& options);
FileContents readHdf5File(const std::filesystem::path& file, const ImportOptions& options);

// Checks a demo's raw time: at least 2 samples, strictly increasing. `where(i)` fills in the
// position of sample i (line/column or field) of a diagnostic. Returns false and appends an
// error naming both samples when the check fails.
bool checkDemoTime(const Demonstration& demo, const std::function<void(int, Diagnostic&)>& where,
                   const std::function<std::string(int)>& describe,
                   std::vector<Diagnostic>& problems);

// Indices of `wanted` channel names in `available`; throws InputError (at file/field) listing
// what is available when one is missing or asked for twice.
std::vector<int> selectChannels(const std::vector<std::string>& available,
                                const std::vector<std::string>& wanted,
                                const std::filesystem::path& file, const std::string& field = {});

// "<stem>_<index>" zero-padded to at least 3 digits (more when count needs them).
std::string indexedId(const std::string& stem, std::size_t index, std::size_t count);

// "a, b, c" for messages.
std::string joinNames(const std::vector<std::string>& names);

}  // namespace sb
