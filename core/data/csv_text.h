// Low-level CSV text handling: lines, delimiter detection, cells and numbers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sb {

struct CsvLine {
    std::string_view text;  // without the line break (and without a trailing \r)
    int number = 0;         // 1-based line number in the file
};

// Splits text into lines, accepting \n and \r\n; blank lines are left out. Quoted cells may not
// span lines.
std::vector<CsvLine> splitCsvLines(std::string_view text);

// The delimiter the header line uses most outside quotes: ',', ';' or '\t' (',' when none).
char detectDelimiter(std::string_view headerLine);

struct CsvCell {
    std::string_view raw;  // trimmed of surrounding whitespace, quotes still on
    int column = 0;        // 1-based byte column of the cell in its line
};

// Splits one line into cells, reusing `cells`. Delimiters inside double quotes do not split.
void splitCsvCells(std::string_view line, char delimiter, std::vector<CsvCell>& cells);

// The cell's text: surrounding quotes removed, doubled quotes inside made single.
std::string csvCellText(std::string_view raw);

enum class NumberStatus { Ok, Empty, NotANumber, NonFinite, OutOfRange };

// Parses a whole cell as a double (quotes and a leading '+' allowed). Text such as "nan" or
// "inf" reads as NonFinite, so callers can reject it with a precise message.
NumberStatus parseCsvNumber(std::string_view raw, double& value);

}  // namespace sb
