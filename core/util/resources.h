// Finding the files under resources/ (robots, scenes, prompts) from a build tree or an install.
#pragma once

#include <filesystem>
#include <string_view>

namespace sb {

// Resolves a path relative to the resources folder, e.g. resourcePath("scenes/kitchen.json").
// Looks in $SKILLBENCH_RESOURCES, then the installed share folder, then the source tree.
// Returns the first existing candidate, or the source-tree path when none exists.
std::filesystem::path resourcePath(std::string_view relative);

// The version of this build ("0.1.0"), as models and reports record it.
const char* softwareVersion();

}  // namespace sb
