// Reading input files whole, and turning byte offsets into the line:column users see.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace sb {

// The whole file as bytes. Throws InputError naming the file and the errno text.
std::string readWholeFile(const std::filesystem::path& file);

struct TextPosition {
    int line = 1;    // 1-based
    int column = 1;  // 1-based, in bytes
};

// Position of the byte at `offset` (0-based); offsets past the end map to the end.
TextPosition positionAt(std::string_view text, std::size_t offset);

// Parses JSON text read from `file`; a syntax error becomes an InputError at its line:column.
nlohmann::json parseJson(std::string_view text, const std::filesystem::path& file);

// Shortest text that reads back as the same double ("0.1", "1700148724.64").
std::string formatNumber(double value);

// Human name of a JSON value's type for messages ("string", "number", "null", ...).
std::string jsonTypeName(const nlohmann::json& value);

}  // namespace sb
