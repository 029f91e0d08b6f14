// Model files: a versioned little-endian binary with a CRC-32 over the payload, saved atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/model/vq_cnmp.h"
#include "core/util/diagnostic.h"

namespace sb {

// 1: no time features (reads as 0); 2: no pose map (reads as empty); 3: the pose map as JSON.
inline constexpr std::uint32_t kCheckpointVersion = 4;

// A model file that cannot be used; the message names the file and what is wrong with it.
class CheckpointError : public Error {
public:
    using Error::Error;
};

std::string serializeModel(const VqCnmp& model);
// `name` is used in error messages (usually the file name).
VqCnmp deserializeModel(std::string_view bytes, const std::string& name);

// Atomic (temp file, fsync, rename). Throws std::runtime_error when the disk refuses.
void saveModel(const VqCnmp& model, const std::filesystem::path& file);
// Throws CheckpointError for missing, truncated, corrupt or wrong-version files.
VqCnmp loadModel(const std::filesystem::path& file);

std::uint32_t crc32(std::string_view bytes);

}  // namespace sb
