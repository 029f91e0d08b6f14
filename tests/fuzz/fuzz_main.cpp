// The libFuzzer entry point of one target (SKILLBENCH_FUZZ_TARGET, set by tests/fuzz/CMakeLists).
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "tests/fuzz/fuzz_targets.h"

// A reader's own child process (the HDF5 reader forks one) that dies is an answer, not a
// finding: without this, the child would run libFuzzer's death callback and write a crash file.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    pthread_atfork(nullptr, nullptr, [] { __sanitizer_set_death_callback(nullptr); });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const sb::fuzz::Target* target = sb::fuzz::findTarget(SKILLBENCH_FUZZ_TARGET);
    if (!target) std::abort();
    try {
        sb::fuzz::feed(*target, {reinterpret_cast<const char*>(data), size});
    } catch (const std::exception& e) {
        // Not an sb::Error: the reader let a library's own exception through.
        std::fprintf(stderr, "uncaught %s\n", e.what());
        std::abort();
    }
    return 0;
}
