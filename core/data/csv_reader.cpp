// CSV demonstrations: one demo per file, or many split by a demo-id column.
#include <algorithm>
#include <cctype>
#include <unordered_map>

#include "core/data/csv_text.h"
#include "core/data/readers.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

struct CsvHeader {
    std::vector<std::string> names;
    char delimiter = ',';
    int line = 1;
};

// Which header column plays which role.
struct Layout {
    int time = 0;
    int nanos = -1;  // a nanoseconds column added to `time` (ROS secs + nsecs), -1 = none
    int id = -1;     // demo-id column, -1 = one demo per file
    std::vector<int> channels;
};

// Rows of one demo as they are read, row-major.
struct DemoRows {
    std::string id;
    std::vector<double> time;
    std::vector<double> values;
    std::vector<int> lines;
    std::vector<int> timeColumns;
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

CsvHeader readHeader(const CsvLine& line, const fs::path& file) {
    CsvHeader header;
    header.line = line.number;
    header.delimiter = detectDelimiter(line.text);
    std::vector<CsvCell> cells;
    splitCsvCells(line.text, header.delimiter, cells);
    for (const CsvCell& cell : cells) {
        std::string name = csvCellText(cell.raw);
        if (name.empty()) failAt(file, line.number, cell.column, "empty column name in header");
        auto seen = std::find(header.names.begin(), header.names.end(), name);
        if (seen != header.names.end()) {
            failAt(file, line.number, cell.column,
                   "duplicate column name '" + name + "' in header (also column " +
                       std::to_string(seen - header.names.begin() + 1) + ")");
        }
        header.names.push_back(std::move(name));
    }
    return header;
}

int findColumn(const CsvHeader& header, const std::string& name, const std::string& role,
               const fs::path& file) {
    auto it = std::find(header.names.begin(), header.names.end(), name);
    if (it == header.names.end()) {
        failAt(file, header.line, 0,
               role + " '" + name + "' not in header; columns: " + joinNames(header.names));
    }
    return static_cast<int>(it - header.names.begin());
}

// Lower case without spaces, '_' or '.', so "ROS secs" and "header.stamp.secs" compare plainly.
std::string squeezed(const std::string& name) {
    std::string out;
    for (char c : lower(name))
        if (c != ' ' && c != '_' && c != '.') out += c;
    return out;
}

bool timeLike(const std::string& name) {
    const std::string n = squeezed(name);
    return n == "t" || n == "time" || n == "stamp" || n == "timestamp";
}

// A seconds column and a nanoseconds column of one stamp ("ROS secs" + "ROS nsecs",
// "header.stamp.secs" + "header.stamp.nsecs"): {secs, nsecs}, or {-1, -1}.
std::pair<int, int> secondsAndNanos(const CsvHeader& header) {
    for (std::size_t i = 0; i < header.names.size(); ++i) {
        const std::string n = squeezed(header.names[i]);
        for (const char* suffix : {"nsecs", "nsec"}) {
            const std::string s(suffix);
            if (n.size() < s.size() || n.compare(n.size() - s.size(), s.size(), s) != 0) continue;
            const std::string secs = n.substr(0, n.size() - s.size()) + s.substr(1);
            for (std::size_t j = 0; j < header.names.size(); ++j)
                if (squeezed(header.names[j]) == secs) return {int(j), int(i)};
        }
    }
    return {-1, -1};
}

// The time: a seconds + nanoseconds pair, else t/time/stamp/timestamp, else the first column.
void detectTime(const CsvHeader& header, Layout& layout) {
    const auto [secs, nanos] = secondsAndNanos(header);
    if (secs >= 0) {
        layout.time = secs;
        layout.nanos = nanos;
        return;
    }
    layout.time = 0;
    for (std::size_t i = 0; i < header.names.size(); ++i) {
        if (timeLike(header.names[i])) {
            layout.time = static_cast<int>(i);
            return;
        }
    }
}

std::vector<int> defaultChannels(const CsvHeader& header, const CsvLine& firstRow,
                                 const Layout& layout) {
    std::vector<CsvCell> cells;
    splitCsvCells(firstRow.text, header.delimiter, cells);
    std::vector<int> channels;
    for (int i = 0; i < static_cast<int>(header.names.size()); ++i) {
        if (i == layout.time || i == layout.id || i == layout.nanos) continue;
        // Another clock (a millisecond counter beside the ROS stamps) is no channel.
        if (timeLike(header.names[i])) continue;
        double v = 0;
        // Text such as a frame id leaves the column out; a bad number is reported later.
        if (i < static_cast<int>(cells.size()) &&
            parseCsvNumber(cells[i].raw, v) == NumberStatus::NotANumber) {
            continue;
        }
        channels.push_back(i);
    }
    return channels;
}

Layout planColumns(const CsvHeader& header, const CsvLine& firstRow, const ImportOptions& options,
                   const fs::path& file) {
    Layout layout;
    if (options.timeColumn.empty()) {
        detectTime(header, layout);
    } else {
        layout.time = findColumn(header, options.timeColumn, "time column", file);
    }
    if (!options.demoColumn.empty()) {
        layout.id = findColumn(header, options.demoColumn, "demo column", file);
        if (layout.id == layout.time) {
            failAt(file, header.line, 0,
                   "column '" + options.demoColumn + "' cannot be both time and demo id");
        }
    }
    if (options.channels.empty()) {
        layout.channels = defaultChannels(header, firstRow, layout);
    } else {
        layout.channels = selectChannels(header.names, options.channels, file);
        for (int c : layout.channels) {
            if (c == layout.time || c == layout.id || c == layout.nanos) {
                failAt(file, header.line, 0,
                       "channel '" + header.names[c] + "' is the " +
                           (c == layout.time ? "time" : "demo id") + " column");
            }
        }
    }
    if (layout.channels.empty()) {
        failAt(file, header.line, 0,
               "no numeric channel column besides the time; columns: " + joinNames(header.names));
    }
    return layout;
}

[[noreturn]] void badNumber(NumberStatus status, const CsvCell& cell, int line,
                            const std::string& column, const fs::path& file) {
    const std::string text = csvCellText(cell.raw);
    switch (status) {
        case NumberStatus::Empty:
            failAt(file, line, cell.column, "empty cell", column);
        case NumberStatus::NonFinite:
            failAt(file, line, cell.column,
                   "non-finite value '" + text + "' (NaN and infinity are not allowed)", column);
        case NumberStatus::OutOfRange:
            failAt(file, line, cell.column, "number out of range '" + text + "'", column);
        default:
            failAt(file, line, cell.column, "non-numeric cell '" + text + "'", column);
    }
}

inline double cellNumber(const CsvCell& cell, int line, const std::string& column,
                         const fs::path& file) {
    double v = 0;
    const NumberStatus status = parseCsvNumber(cell.raw, v);
    if (status != NumberStatus::Ok) badNumber(status, cell, line, column, file);
    return v;
}

void checkRowWidth(const std::vector<CsvCell>& cells, const CsvLine& line, const CsvHeader& header,
                   const fs::path& file) {
    const std::size_t want = header.names.size();
    if (cells.size() == want) return;
    const std::string counts = "row has " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(want);
    if (cells.size() < want) {
        failAt(file, line.number, static_cast<int>(line.text.size()) + 1, counts + " (too few)",
               header.names[cells.size()]);
    }
    failAt(file, line.number, cells[want].column, counts + " (too many)");
}

// Reads every data row into per-demo buffers, in order of first appearance of each id.
std::vector<DemoRows> readRows(const std::vector<CsvLine>& lines, const CsvHeader& header,
                               const Layout& layout, const fs::path& file) {
    std::vector<DemoRows> demos;
    std::unordered_map<std::string, std::size_t> index;
    if (layout.id < 0) demos.push_back({file.stem().string(), {}, {}, {}, {}});
    std::vector<CsvCell> cells;
    const std::string& timeName = header.names[layout.time];
    for (std::size_t r = 1; r < lines.size(); ++r) {
        const CsvLine& line = lines[r];
        splitCsvCells(line.text, header.delimiter, cells);
        checkRowWidth(cells, line, header, file);
        DemoRows* demo = layout.id < 0 ? &demos.front() : nullptr;
        if (layout.id >= 0) {
            std::string id = csvCellText(cells[layout.id].raw);
            if (id.empty()) {
                failAt(file, line.number, cells[layout.id].column, "empty demo id",
                       header.names[layout.id]);
            }
            auto [it, added] = index.try_emplace(id, demos.size());
            if (added) demos.push_back({std::move(id), {}, {}, {}, {}});
            demo = &demos[it->second];
        }
        double t = cellNumber(cells[layout.time], line.number, timeName, file);
        if (layout.nanos >= 0) {
            t += 1e-9 *
                 cellNumber(cells[layout.nanos], line.number, header.names[layout.nanos], file);
        }
        demo->time.push_back(t);
        for (int c : layout.channels) {
            demo->values.push_back(cellNumber(cells[c], line.number, header.names[c], file));
        }
        demo->lines.push_back(line.number);
        demo->timeColumns.push_back(cells[layout.time].column);
    }
    return demos;
}

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

FileContents readCsvFile(const fs::path& file, const ImportOptions& options) {
    const std::string text = readWholeFile(file);
    std::string_view body = text;
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);  // UTF-8 byte order mark
    const std::vector<CsvLine> lines = splitCsvLines(body);
    if (lines.empty()) failAt(file, 0, 0, "empty file: no header row");
    const CsvHeader header = readHeader(lines[0], file);
    if (lines.size() < 2) failAt(file, lines[0].number, 0, "no data rows after the header");
    const Layout layout = planColumns(header, lines[1], options, file);

    FileContents contents;
    for (int c : layout.channels) contents.channels.push_back(header.names[c]);
    contents.time = header.names[layout.time];
    if (layout.nanos >= 0) contents.time += "+" + header.names[layout.nanos];
    for (int i = 0; i < static_cast<int>(header.names.size()); ++i) {
        if (i != layout.time && i != layout.nanos && timeLike(header.names[i]) &&
            std::find(layout.channels.begin(), layout.channels.end(), i) == layout.channels.end())
            contents.ignored.push_back(header.names[i]);
    }
    const Eigen::Index width = static_cast<Eigen::Index>(layout.channels.size());
    for (DemoRows& rows : readRows(lines, header, layout, file)) {
        const Eigen::Index n = static_cast<Eigen::Index>(rows.time.size());
        Demonstration demo;
        demo.id = std::move(rows.id);
        demo.source = file;
        demo.time = Eigen::Map<const Eigen::VectorXd>(rows.time.data(), n);
        demo.values = Eigen::Map<const RowMajor>(rows.values.data(), n, width);
        demo.lines = rows.lines;
        auto where = [&](int i, Diagnostic& d) {
            d.line = rows.lines[i];
            d.column = rows.timeColumns[i];
            d.field = header.names[layout.time];
        };
        auto describe = [&](int i) { return "line " + std::to_string(rows.lines[i]); };
        if (checkDemoTime(demo, where, describe, contents.problems)) {
            contents.demos.push_back(std::move(demo));
        }
    }
    return contents;
}

}  // namespace sb
