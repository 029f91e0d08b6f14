// JSON demonstrations: {"channels": [...], "demonstrations": [{"id", "time", "values"}, ...]}
// or a single demonstration object {"channels", "time", "values"} (docs/formats.md).
#include <cmath>

#include "core/data/readers.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string at(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

std::string member(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

[[noreturn]] void wrongType(const json& value, const std::string& expected, const std::string& path,
                            const fs::path& file) {
    failAt(file, 0, 0, "expected " + expected + ", got " + jsonTypeName(value), path);
}

const json& require(const json& object, const std::string& key, const std::string& path,
                    const fs::path& file) {
    auto it = object.find(key);
    if (it == object.end()) failAt(file, 0, 0, "missing field '" + key + "'", member(path, key));
    return *it;
}

const json& requireArray(const json& object, const std::string& key, const std::string& path,
                         const fs::path& file) {
    const json& value = require(object, key, path, file);
    if (!value.is_array()) wrongType(value, "an array", member(path, key), file);
    return value;
}

double number(const json& value, const std::string& path, const fs::path& file) {
    if (!value.is_number()) wrongType(value, "a number", path, file);
    const double v = value.get<double>();
    if (!std::isfinite(v)) failAt(file, 0, 0, "non-finite number", path);
    return v;
}

std::vector<std::string> channelNames(const json& object, const std::string& path,
                                      const fs::path& file) {
    const json& list = requireArray(object, "channels", path, file);
    const std::string where = member(path, "channels");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].is_string()) wrongType(list[i], "a channel name string", at(where, i), file);
        std::string name = list[i].get<std::string>();
        if (name.empty()) failAt(file, 0, 0, "empty channel name", at(where, i));
        for (const std::string& seen : names) {
            if (seen == name) failAt(file, 0, 0, "duplicate channel '" + name + "'", at(where, i));
        }
        names.push_back(std::move(name));
    }
    if (names.empty()) failAt(file, 0, 0, "no channels", where);
    return names;
}

std::string demoId(const json& object, const std::string& path, const std::string& fallback,
                   const fs::path& file) {
    auto it = object.find("id");
    if (it == object.end()) return fallback;
    if (!it->is_string()) wrongType(*it, "an id string", member(path, "id"), file);
    std::string id = it->get<std::string>();
    if (id.empty()) failAt(file, 0, 0, "empty demo id", member(path, "id"));
    return id;
}

Eigen::MatrixXd readValues(const json& object, const std::string& path, std::size_t width,
                           const std::vector<int>& pick, const fs::path& file) {
    const json& rows = requireArray(object, "values", path, file);
    const std::string where = member(path, "values");
    Eigen::MatrixXd values(static_cast<Eigen::Index>(rows.size()),
                           static_cast<Eigen::Index>(pick.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string rowPath = at(where, r);
        if (!rows[r].is_array()) wrongType(rows[r], "an array of numbers", rowPath, file);
        if (rows[r].size() != width) {
            failAt(file, 0, 0,
                   "sample has " + std::to_string(rows[r].size()) + " numbers, channels has " +
                       std::to_string(width),
                   rowPath);
        }
        for (std::size_t c = 0; c < width; ++c) number(rows[r][c], at(rowPath, c), file);
        for (std::size_t k = 0; k < pick.size(); ++k) {
            values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) =
                rows[r][pick[k]].get<double>();
        }
    }
    return values;
}

Eigen::VectorXd readTime(const json& object, const std::string& path, Eigen::Index samples,
                         const fs::path& file) {
    const json& list = requireArray(object, "time", path, file);
    const std::string where = member(path, "time");
    if (static_cast<Eigen::Index>(list.size()) != samples) {
        failAt(file, 0, 0,
               "time has " + std::to_string(list.size()) + " entries, values has " +
                   std::to_string(samples) + " samples",
               where);
    }
    Eigen::VectorXd time(samples);
    for (Eigen::Index i = 0; i < samples; ++i) {
        time[i] = number(list[static_cast<std::size_t>(i)], at(where, i), file);
    }
    return time;
}

// Reads one demonstration object at `path` ("" for a whole-file demo) and checks its time.
void readDemo(const json& object, const std::string& path, const std::string& fallbackId,
              std::size_t width, const std::vector<int>& pick, const fs::path& file,
              FileContents& contents) {
    if (!object.is_object()) wrongType(object, "a demonstration object", path, file);
    Demonstration demo;
    demo.id = demoId(object, path, fallbackId, file);
    demo.source = file;
    demo.values = readValues(object, path, width, pick, file);
    demo.time = readTime(object, path, demo.values.rows(), file);
    const std::string timePath = member(path, "time");
    auto where = [&](int i, Diagnostic& d) { d.field = at(timePath, i); };
    auto describe = [&](int i) { return at(timePath, i); };
    if (checkDemoTime(demo, where, describe, contents.problems)) {
        contents.demos.push_back(std::move(demo));
    }
}

std::vector<int> pickChannels(const std::vector<std::string>& available,
                              const ImportOptions& options, const std::string& path,
                              const fs::path& file) {
    if (!options.channels.empty()) {
        return selectChannels(available, options.channels, file, member(path, "channels"));
    }
    std::vector<int> all(available.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    return all;
}

}  // namespace

FileContents readJsonFile(const fs::path& file, const ImportOptions& options) {
    const std::string text = readWholeFile(file);
    const json doc = parseJson(text, file);
    if (!doc.is_object()) {
        failAt(file, 0, 0,
               "expected an object with 'demonstrations', or one demonstration with 'time' and "
               "'values'; got " +
                   jsonTypeName(doc));
    }
    const std::vector<std::string> available = channelNames(doc, "", file);
    const std::vector<int> pick = pickChannels(available, options, "", file);
    FileContents contents;
    contents.time = "time";
    for (int c : pick) contents.channels.push_back(available[c]);
    const std::string stem = file.stem().string();
    if (!doc.contains("demonstrations")) {
        readDemo(doc, "", stem, available.size(), pick, file, contents);
        return contents;
    }
    const json& list = requireArray(doc, "demonstrations", "", file);
    if (list.empty()) failAt(file, 0, 0, "no demonstrations", "demonstrations");
    for (std::size_t i = 0; i < list.size(); ++i) {
        readDemo(list[i], at("demonstrations", i), indexedId(stem, i, list.size()),
                 available.size(), pick, file, contents);
    }
    return contents;
}

}  // namespace sb
