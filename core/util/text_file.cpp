// Whole-file reads with errno messages, offset-to-line mapping and JSON parsing with positions.
#include "core/util/text_file.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/util/diagnostic.h"

namespace sb {
namespace {

// nlohmann messages start with "[json.exception.parse_error.101] ", which users need not read.
std::string withoutPrefix(const std::string& what) {
    if (what.rfind("[json.exception.", 0) != 0) return what;
    const auto end = what.find("] ");
    return end == std::string::npos ? what : what.substr(end + 2);
}

}  // namespace

std::string readWholeFile(const std::filesystem::path& file) {
    // stdio rather than iostreams: it reliably leaves errno set for the message.
    errno = 0;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
    if (!f) failAt(file, 0, 0, std::string("cannot open file: ") + std::strerror(errno));
    std::string data;
    char buffer[1 << 16];
    while (true) {
        const std::size_t n = std::fread(buffer, 1, sizeof buffer, f.get());
        data.append(buffer, n);
        if (n < sizeof buffer) break;
    }
    if (std::ferror(f.get())) {
        failAt(file, 0, 0, std::string("cannot read file: ") + std::strerror(errno));
    }
    return data;
}

TextPosition positionAt(std::string_view text, std::size_t offset) {
    TextPosition pos;
    const std::size_t end = std::min(offset, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++pos.line;
            pos.column = 1;
        } else {
            ++pos.column;
        }
    }
    return pos;
}

nlohmann::json parseJson(std::string_view text, const std::filesystem::path& file) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based and points at the offending character (or one past the end).
        const TextPosition pos = positionAt(text, e.byte > 0 ? e.byte - 1 : 0);
        // Drop nlohmann's "parse error at line 1, column 2: ": we give the position our way.
        std::string what = withoutPrefix(e.what());
        if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        failAt(file, pos.line, pos.column, "invalid JSON: " + what);
    } catch (const nlohmann::json::exception& e) {
        // Number overflow (406) carries no position; find the number it quotes instead.
        std::string what = withoutPrefix(e.what());
        const std::string marker = "parsing '";
        if (auto at = what.find(marker); at != std::string::npos) {
            const std::string number =
                what.substr(at + marker.size(), what.rfind('\'') - at - marker.size());
            if (auto where = text.find(number); !number.empty() && where != text.npos) {
                const TextPosition pos = positionAt(text, where);
                failAt(file, pos.line, pos.column, "invalid JSON: " + what);
            }
        }
        failAt(file, 0, 0, "invalid JSON: " + what);
    }
}

std::string formatNumber(double value) {
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string jsonTypeName(const nlohmann::json& value) {
    if (value.is_number()) return "number";
    return value.type_name();
}

}  // namespace sb
