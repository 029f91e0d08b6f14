// The dataset options shared by every subcommand that reads demonstrations (--data and friends).
#pragma once

#include <iosfwd>
#include <vector>

#include "app/cli/args.h"
#include "core/data/demonstration.h"

namespace sb::cli {

// --channels, --demo-column, --time-column, --time-file, --resample and the pose map's options
// (--position, --orientation, --gripper, --time-unit, --frame, --pose-map ...); not --data.
std::vector<OptionSpec> importOptionSpecs();

// True when any of the options above was given.
bool hasImportOptions(const ParsedArgs& args);

// Paths are made absolute so a project stores them relative to its own folder.
ImportOptions importOptionsFrom(const ParsedArgs& args);

// Every problem on its own line (file:line:column: severity: message), then how many files
// were skipped, listed by name. Returns the number of errors.
int printProblems(const std::vector<Diagnostic>& problems, std::ostream& out);

// Imports path with options, printing problems to stderr and the pose map it used to `mapOut`.
// Throws when no demonstration loaded.
ImportResult importAndReport(const std::filesystem::path& path, const ImportOptions& options,
                             std::ostream& mapOut);

}  // namespace sb::cli
