// Hand-written CSV tokenizer: small, allocation-free per row, std::from_chars for numbers.
#include "core/data/csv_text.h"

#include <charconv>
#include <cmath>

namespace sb {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view s, char delimiter) {
    // A tab delimiter is data, not padding.
    auto pad = [&](char c) { return isSpace(c) && c != delimiter; };
    std::size_t b = 0, e = s.size();
    while (b < e && pad(s[b])) ++b;
    while (e > b && pad(s[e - 1])) --e;
    return s.substr(b, e - b);
}

std::string_view unquote(std::string_view s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
    return s;
}

}  // namespace

std::vector<CsvLine> splitCsvLines(std::string_view text) {
    std::vector<CsvLine> lines;
    int number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++number;
        if (line.find_first_not_of(" \t") != std::string_view::npos) {
            lines.push_back({line, number});
        }
        start = end + 1;
    }
    return lines;
}

char detectDelimiter(std::string_view headerLine) {
    int commas = 0, semicolons = 0, tabs = 0;
    bool quoted = false;
    for (char c : headerLine) {
        if (c == '"') quoted = !quoted;
        if (quoted) continue;
        commas += c == ',';
        semicolons += c == ';';
        tabs += c == '\t';
    }
    if (tabs > commas && tabs >= semicolons) return '\t';
    if (semicolons > commas) return ';';
    return ',';
}

void splitCsvCells(std::string_view line, char delimiter, std::vector<CsvCell>& cells) {
    cells.clear();
    std::size_t start = 0;
    bool quoted = false;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        if (i < line.size()) {
            if (line[i] == '"') quoted = !quoted;
            if (quoted || line[i] != delimiter) continue;
        }
        std::string_view cell = line.substr(start, i - start);
        std::string_view trimmed = trim(cell, delimiter);
        std::size_t offset = trimmed.empty() ? start : trimmed.data() - line.data();
        cells.push_back({trimmed, static_cast<int>(offset) + 1});
        start = i + 1;
    }
}

std::string csvCellText(std::string_view raw) {
    const bool quoted = raw.size() >= 2 && raw.front() == '"' && raw.back() == '"';
    std::string_view inner = unquote(raw);
    if (!quoted) return std::string(inner);
    std::string out;
    out.reserve(inner.size());
    for (std::size_t i = 0; i < inner.size(); ++i) {
        out += inner[i];
        if (inner[i] == '"' && i + 1 < inner.size() && inner[i + 1] == '"') ++i;
    }
    return out;
}

NumberStatus parseCsvNumber(std::string_view raw, double& value) {
    std::string_view s = trim(unquote(raw), '\0');
    if (s.empty()) return NumberStatus::Empty;
    if (s.front() == '+') {
        s.remove_prefix(1);
        if (s.empty() || s.front() == '-') return NumberStatus::NotANumber;
    }
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
    if (ec != std::errc() || ptr != s.data() + s.size()) return NumberStatus::NotANumber;
    if (!std::isfinite(value)) return NumberStatus::NonFinite;
    return NumberStatus::Ok;
}

}  // namespace sb
