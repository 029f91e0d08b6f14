// The project tests' names for the shared temp-folder helpers, plus a folder entry count.
#pragma once

#include <filesystem>
#include <string>

#include "tests/support/temp_dir.h"

namespace sb::test {

using TestFolder = TempDir;
inline void writeText(const std::filesystem::path& file, const std::string& text) {
    writeFile(file, text);
}
inline std::string readText(const std::filesystem::path& file) { return readFile(file); }

// How many entries the folder holds; used to prove no temp file was left behind.
inline int countEntries(const std::filesystem::path& dir) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

}  // namespace sb::test
