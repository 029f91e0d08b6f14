// The robot options shared by the subcommands that load a URDF (`robot`, `replay`).
#pragma once

#include "app/cli/args.h"
#include "core/robot/robot_model.h"

namespace sb::cli {

// --package-path NAME=DIR, repeatable.
OptionSpec packagePathOption();

// The package roots given with --package-path; throws UsageError for a value that is not
// NAME=DIR.
PackagePaths packagePaths(const ParsedArgs& args);

}  // namespace sb::cli
