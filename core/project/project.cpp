// Project file: JSON layout, relative paths, version checks and field-by-field validation.
#include "core/project/project.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/util/atomic_file.h"
#include "core/util/diagnostic.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "skillbench-project";
// A path more folders up from the project than this is stored absolute: the two are then
// unlikely to move together.
constexpr int kMaxParentSteps = 2;

// Relative when the target is below baseDir or a few folders up, sharing more than the root.
std::string storedPath(const fs::path& path, const fs::path& baseDir) {
    if (path.empty()) return {};
    const fs::path abs = fs::absolute(path).lexically_normal();
    const fs::path base = fs::absolute(baseDir).lexically_normal();
    const fs::path rel = abs.lexically_relative(base);
    const int ups = static_cast<int>(std::count(rel.begin(), rel.end(), fs::path("..")));
    const bool sharesMoreThanRoot = std::next(abs.begin()) != abs.end() &&
                                    std::next(base.begin()) != base.end() &&
                                    *std::next(abs.begin()) == *std::next(base.begin());
    if (rel.empty() || ups > kMaxParentSteps || (ups > 0 && !sharesMoreThanRoot)) {
        return abs.generic_string();
    }
    return rel.generic_string();
}

fs::path restoredPath(const std::string& stored, const fs::path& baseDir) {
    if (stored.empty()) return {};
    const fs::path p(stored);
    return p.is_absolute() ? p : (fs::absolute(baseDir) / p).lexically_normal();
}

const char* typeName(const json& j) { return j.type_name(); }

// Reads the fields of one JSON object, naming the full field path ("dataset.source") on errors.
class FieldReader {
public:
    FieldReader(const fs::path& file, const json& object, std::string path)
        : file_(file), object_(object), path_(std::move(path)) {}

    FieldReader object(const char* key, bool required) const {
        static const json kEmpty = json::object();
        const json* j = find(key, required, json::value_t::object, "an object");
        return FieldReader(file_, j ? *j : kEmpty, fieldName(key));
    }
    std::string string(const char* key, bool required) const {
        const json* j = find(key, required, json::value_t::string, "a string");
        return j ? j->get<std::string>() : std::string();
    }
    // A missing optional path and a null one both mean "none".
    std::string optionalPath(const char* key) const {
        auto it = object_.find(key);
        if (it == object_.end() || it->is_null()) return {};
        return string(key, true);
    }
    int integer(const char* key, bool required) const {
        const json* j = find(key, required, json::value_t::number_integer, "an integer");
        if (!j) return 0;
        const auto v = j->get<long long>();
        if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
            fail(key, "is out of range: " + j->dump());
        }
        return static_cast<int>(v);
    }
    std::vector<std::string> strings(const char* key) const {
        std::vector<std::string> out;
        const json* j = find(key, false, json::value_t::array, "an array");
        if (!j) return out;
        for (size_t i = 0; i < j->size(); ++i) {
            const json& item = (*j)[i];
            const std::string name = std::string(key) + "[" + std::to_string(i) + "]";
            if (!item.is_string())
                fail(name, std::string("should be a string, not ") + typeName(item));
            out.push_back(item.get<std::string>());
        }
        return out;
    }
    json array(const char* key) const {
        const json* j = find(key, false, json::value_t::array, "an array");
        return j ? *j : json::array();
    }

private:
    std::string fieldName(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }
    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        failAt(file_, 0, 0, message, fieldName(key));
    }
    const json* find(const char* key, bool required, json::value_t type, const char* what) const {
        auto it = object_.find(key);
        if (it == object_.end()) {
            if (required) fail(key, "required field is missing");
            return nullptr;
        }
        // Unsigned and signed integers are one type to a user.
        const bool sameType = it->type() == type ||
                              (type == json::value_t::number_integer && it->is_number_integer());
        if (!sameType) fail(key, std::string("should be ") + what + ", not " + typeName(*it));
        return &*it;
    }

    const fs::path& file_;
    const json& object_;
    std::string path_;
};

void checkFormatAndVersion(const json& doc, const fs::path& file) {
    const FieldReader top(file, doc, "");
    if (const std::string format = top.string("format", true); format != kFormat) {
        failAt(file, 0, 0,
               "not a skillbench project (format is '" + format + "', expected '" + kFormat + "')",
               "format");
    }
    const int version = top.integer("version", true);
    if (version > kProjectVersion) {
        failAt(file, 0, 0,
               "written by a newer skillbench (version " + std::to_string(version) +
                   "); this one reads up to " + std::to_string(kProjectVersion),
               "version");
    }
    if (version < 1) failAt(file, 0, 0, "invalid version " + std::to_string(version), "version");
}

const json* optionsObject(const json& doc) {
    const auto dataset = doc.find("dataset");
    if (dataset == doc.end() || !dataset->is_object()) return nullptr;
    const auto options = dataset->find("options");
    return options != dataset->end() && options->is_object() ? &*options : nullptr;
}

}  // namespace

json datasetBlockToJson(const DatasetBlock& block, const fs::path& baseDir) {
    const ImportOptions& o = block.options;
    json options = {{"channels", o.channels},
                    {"demoColumn", o.demoColumn},
                    {"timeColumn", o.timeColumn},
                    {"timeFile", storedPath(o.timeFile, baseDir)},
                    {"resample", o.resample},
                    {"hdf5Filter", o.hdf5Filter},
                    {"poseMap", poseMapSpecJson(o.pose)}};
    return {{"source", storedPath(block.source, baseDir)}, {"options", std::move(options)}};
}

DatasetBlock datasetBlockFromJson(const json& doc, const fs::path& file) {
    const fs::path baseDir = fs::absolute(file).parent_path();
    const FieldReader dataset = FieldReader(file, doc, "").object("dataset", true);
    const FieldReader options = dataset.object("options", false);
    DatasetBlock d;
    d.source = restoredPath(dataset.string("source", true), baseDir);
    if (d.source.empty()) failAt(file, 0, 0, "must not be empty", "dataset.source");
    d.options.channels = options.strings("channels");
    d.options.demoColumn = options.string("demoColumn", false);
    d.options.timeColumn = options.string("timeColumn", false);
    d.options.timeFile = restoredPath(options.optionalPath("timeFile"), baseDir);
    d.options.resample = options.integer("resample", false);
    d.options.hdf5Filter = options.string("hdf5Filter", false);
    if (d.options.resample < 0) {
        failAt(file, 0, 0, "must be 0 (keep) or a sample count", "dataset.options.resample");
    }
    // Optional, so version 1 holds it: projects from before pose maps detect theirs.
    if (const json* dsOptions = optionsObject(doc); dsOptions && dsOptions->contains("poseMap"))
        d.options.pose =
            parsePoseMapSpec(dsOptions->at("poseMap"), file, "dataset.options.poseMap");
    return d;
}

json projectToJson(const Project& project, const fs::path& baseDir) {
    json j;
    j["format"] = kFormat;
    j["version"] = kProjectVersion;
    j["dataset"] = datasetBlockToJson({project.datasetSource, project.importOptions}, baseDir);
    j["groundTruth"] = project.groundTruth.empty() ? json(nullptr)
                                                   : json(storedPath(project.groundTruth, baseDir));
    j["discovery"] = project.discoveryDir.empty() ? json(nullptr)
                                                  : json(storedPath(project.discoveryDir, baseDir));
    if (!project.clusterDiscoveryDir.empty())  // optional, so version 1 holds it
        j["clusterDiscovery"] = storedPath(project.clusterDiscoveryDir, baseDir);
    j["models"] = project.models;
    j["skills"] = project.skills;
    j["labels"] = project.labels;
    j["plans"] = project.plans;
    j["proposals"] = proposalsToJson(project.proposals);
    return j;
}

Project projectFromJson(const json& doc, const fs::path& file) {
    if (!doc.is_object()) {
        failAt(file, 0, 0, std::string("a project is a JSON object, not ") + typeName(doc));
    }
    checkFormatAndVersion(doc, file);
    const fs::path baseDir = fs::absolute(file).parent_path();
    const FieldReader top(file, doc, "");
    DatasetBlock dataset = datasetBlockFromJson(doc, file);

    Project p;
    p.datasetSource = std::move(dataset.source);
    p.importOptions = std::move(dataset.options);
    p.groundTruth = restoredPath(top.optionalPath("groundTruth"), baseDir);
    p.discoveryDir = restoredPath(top.optionalPath("discovery"), baseDir);
    p.clusterDiscoveryDir = restoredPath(top.optionalPath("clusterDiscovery"), baseDir);
    p.models = top.array("models");
    p.skills = top.array("skills");
    p.labels = top.array("labels");
    p.plans = top.array("plans");
    p.proposals = proposalsFromJson(top.array("proposals"), file);
    return p;
}

Project loadProject(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) failAt(file, 0, 0, std::string("cannot open: ") + std::strerror(errno));
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    if (in.bad()) failAt(file, 0, 0, std::string("cannot read: ") + std::strerror(errno));
    return projectFromJson(parseJson(text, file), file);
}

void saveProject(const Project& project, const fs::path& file) {
    const fs::path baseDir = fs::absolute(file).parent_path();
    const json doc = projectToJson(project, baseDir);
    // nlohmann sorts keys; a reader opening the file should see what it is first.
    nlohmann::ordered_json out;
    out["format"] = doc["format"];
    out["version"] = doc["version"];
    for (const auto& [key, value] : doc.items()) {
        if (key != "format" && key != "version") out[key] = value;
    }
    writeFileAtomically(file, out.dump(4) + "\n");
}

}  // namespace sb
