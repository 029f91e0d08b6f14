// Writing a file so that a crash or a full disk never leaves it half-written.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace sb {

struct AtomicWriteOptions {
    bool keepBackup = true;  // copy the previous version to FILE.bak before replacing it
    // Test hook: called after part of the data reached the temp file; throwing from it
    // simulates a crash mid-write.
    std::function<void()> afterPartialWrite;
};

// Writes data to a temp file next to `file` (".NAME.tmp-PID-N"), fsyncs it, then renames it over
// `file`; then removes the temp files that writers killed mid-save left in that folder.
// On any failure the temp file is removed, `file` is untouched, and sb::Error says why.
void writeFileAtomically(const std::filesystem::path& file, std::string_view data,
                         const AtomicWriteOptions& options = {});

}  // namespace sb
