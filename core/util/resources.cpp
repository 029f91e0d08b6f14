// Resource lookup: environment override, install prefix, source tree.
#include "core/util/resources.h"

#include <cstdlib>

namespace sb {

std::filesystem::path resourcePath(std::string_view relative) {
    namespace fs = std::filesystem;
    const fs::path rel{relative};
    if (const char* env = std::getenv("SKILLBENCH_RESOURCES"); env && *env) {
        if (fs::exists(fs::path(env) / rel)) return fs::path(env) / rel;
    }
    const fs::path installed = fs::path(SKILLBENCH_INSTALL_RESOURCE_DIR) / rel;
    if (fs::exists(installed)) return installed;
    return fs::path(SKILLBENCH_SOURCE_RESOURCE_DIR) / rel;
}

const char* softwareVersion() { return SKILLBENCH_VERSION; }

}  // namespace sb
