// importDataset: picks the reader per file, merges files into one Dataset, then normalizes.
#include "core/data/importer.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "core/data/readers.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

std::string extensionOf(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

Diagnostic errorIn(const fs::path& file, std::string message) {
    Diagnostic d;
    d.file = file;
    d.message = std::move(message);
    return d;
}

FileContents readAnyFile(const fs::path& file, const ImportOptions& options) {
    const std::string ext = extensionOf(file);
    if (ext == ".csv" || ext == ".tsv" || ext == ".txt") return readCsvFile(file, options);
    if (ext == ".json") return readJsonFile(file, options);
    if (ext == ".npy") return readNpyFile(file, options);
    if (ext == ".hdf5" || ext == ".h5") return readHdf5File(file, options);
    failAt(file, 0, 0,
           "unsupported file type '" + ext +
               "' (expected .csv, .tsv, .txt, .json, .npy, .hdf5 or .h5)");
}

// "demo_2" before "demo_10": digit runs compare by value.
bool naturalLess(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    while (i < a.size() && j < b.size()) {
        if (digit(a[i]) && digit(b[j])) {
            std::size_t ei = i, ej = j;
            while (ei < a.size() && digit(a[ei])) ++ei;
            while (ej < b.size() && digit(b[ej])) ++ej;
            std::string na = a.substr(i, ei - i), nb = b.substr(j, ej - j);
            na.erase(0, std::min(na.find_first_not_of('0'), na.size()));
            nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size()));
            if (na.size() != nb.size()) return na.size() < nb.size();
            if (na != nb) return na < nb;
            i = ei;
            j = ej;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

std::vector<fs::path> demoFilesIn(const fs::path& folder) {
    std::vector<fs::path> files;
    std::error_code ec;
    fs::directory_iterator it(folder, ec);
    if (ec) failAt(folder, 0, 0, "cannot list folder: " + ec.message());
    for (const fs::directory_entry& entry : it) {
        const std::string ext = extensionOf(entry.path());
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (ext != ".csv" && ext != ".tsv" && ext != ".json" && ext != ".hdf5" && ext != ".h5")
            continue;
        // The ground truth and the scenes the kitchen demonstrator writes beside its demos are
        // not demos.
        if (name == "labels.json" || name.ends_with(".scene.json")) continue;
        if (entry.is_directory(ec)) continue;  // a dangling link stays in and is reported
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
        return naturalLess(a.filename().string(), b.filename().string());
    });
    return files;
}

// Merges files into the dataset one at a time; the first usable file fixes the channels.
class Merger {
public:
    explicit Merger(ImportResult& result) : result_(result) {}

    void add(const fs::path& file, const ImportOptions& options) {
        FileContents contents;
        try {
            contents = readAnyFile(file, options);
        } catch (const InputError& e) {
            result_.problems.push_back(e.diagnostic());
            return;
        } catch (const std::exception& e) {  // a reader bug must not take the import down
            result_.problems.push_back(errorIn(file, e.what()));
            return;
        }
        append(result_.problems, contents.problems);
        if (contents.demos.empty()) return;
        Dataset& data = result_.dataset;
        if (data.channels.empty()) {
            data.channels = contents.channels;
            firstFile_ = file;
            time_ = contents.time;
            ignored_ = contents.ignored;
        } else if (!reorder(file, contents)) {
            return;
        }
        for (Demonstration& demo : contents.demos) addDemo(std::move(demo));
    }

    const std::string& time() const { return time_; }
    const std::vector<std::string>& ignored() const { return ignored_; }

private:
    static void append(std::vector<Diagnostic>& to, const std::vector<Diagnostic>& from) {
        to.insert(to.end(), from.begin(), from.end());
    }

    // Brings a later file's columns into the first file's order; false (and an error) when
    // the channel names differ.
    bool reorder(const fs::path& file, FileContents& contents) {
        const auto& want = result_.dataset.channels;
        std::vector<std::string> missing, extra;
        for (const auto& n : want) {
            if (std::find(contents.channels.begin(), contents.channels.end(), n) ==
                contents.channels.end()) {
                missing.push_back(n);
            }
        }
        for (const auto& n : contents.channels) {
            if (std::find(want.begin(), want.end(), n) == want.end()) extra.push_back(n);
        }
        if (!missing.empty() || !extra.empty()) {
            std::string what =
                "channels differ from the first file " + firstFile_.filename().string() + ":";
            if (!missing.empty()) what += " missing " + joinNames(missing) + ";";
            if (!extra.empty()) what += " extra " + joinNames(extra) + ";";
            what.pop_back();
            result_.problems.push_back(errorIn(file, what));
            return false;
        }
        if (contents.channels == want) return true;
        std::vector<Eigen::Index> order;
        for (const auto& n : want) {
            order.push_back(std::find(contents.channels.begin(), contents.channels.end(), n) -
                            contents.channels.begin());
        }
        for (Demonstration& demo : contents.demos) {
            Eigen::MatrixXd values(demo.values.rows(), demo.values.cols());
            for (std::size_t c = 0; c < order.size(); ++c) {
                values.col(c) = demo.values.col(order[c]);
            }
            demo.values = std::move(values);
        }
        return true;
    }

    void addDemo(Demonstration demo) {
        auto [it, added] = sources_.try_emplace(demo.id, demo.source);
        if (!added) {
            result_.problems.push_back(
                errorIn(demo.source, "duplicate demo id '" + demo.id + "' (first in " +
                                         it->second.string() + "); this one is skipped"));
            return;
        }
        normalizeTime(demo);
        result_.dataset.demos.push_back(std::move(demo));
    }

    ImportResult& result_;
    fs::path firstFile_;
    std::string time_;
    std::vector<std::string> ignored_;
    std::map<std::string, fs::path> sources_;  // demo id -> file it came from
};

[[noreturn]] void failNothingUsable(const fs::path& path, std::size_t files,
                                    const std::vector<Diagnostic>& problems) {
    if (problems.size() == 1) throw InputError(problems.front());
    std::string what = "no usable demonstration in " + std::to_string(files) + " file(s):";
    constexpr std::size_t kListed = 10;
    for (std::size_t i = 0; i < problems.size() && i < kListed; ++i) {
        what += "\n  " + problems[i].text();
    }
    if (problems.size() > kListed) {
        what += "\n  ... and " + std::to_string(problems.size() - kListed) + " more";
    }
    failAt(path, 0, 0, what);
}

// Resolves the pose map on the merged columns and converts every demo to the pose channels; a
// demo that cannot be converted is skipped and listed. The time-like columns the reader left out
// are listed in the map too, so it shows every column's fate.
void applyPoseMap(ImportResult& result, const ImportOptions& options, const Merger& merger) {
    Dataset& data = result.dataset;
    std::vector<const Eigen::MatrixXd*> values;
    for (const Demonstration& demo : data.demos) values.push_back(&demo.values);
    PoseMap map = resolvePoseMap(options.pose, data.channels, values, merger.time(),
                                 data.demos.front().startTime, data.source);
    map.otherClocks = merger.ignored();
    const double seconds = secondsPer(map.timeUnit);
    std::vector<Demonstration> kept;
    std::set<fs::path> warned;  // the gripper-range warning, once per file
    for (Demonstration& demo : data.demos) {
        std::vector<Diagnostic> notes;
        try {
            demo.values =
                toPoseChannels(map, data.channels, demo.values, demo.source, demo.lines, notes);
        } catch (const InputError& e) {
            result.problems.push_back(e.diagnostic());
            continue;
        }
        if (!notes.empty() && warned.insert(demo.source).second)
            result.problems.insert(result.problems.end(), notes.begin(), notes.end());
        demo.startTime *= seconds;
        demo.duration *= seconds;
        kept.push_back(std::move(demo));
    }
    data.demos = std::move(kept);
    data.channels = convertedChannels(map);
    data.poseMap = std::move(map);
}

}  // namespace

ImportResult importDataset(const fs::path& path, const ImportOptions& options,
                           const ImportProgressFn& progress, std::stop_token stop) {
    if (options.resample != 0 && options.resample < 2) {
        failAt(path, 0, 0,
               "resample must be 0 (keep samples) or at least 2, not " +
                   std::to_string(options.resample));
    }
    std::error_code ec;
    if (!fs::exists(path, ec)) failAt(path, 0, 0, "no such file or folder");
    ImportResult result;
    result.dataset.source = path;
    result.dataset.options = options;
    Merger merger(result);
    std::vector<fs::path> files{path};
    if (fs::is_directory(path, ec)) {
        files = demoFilesIn(path);
        if (files.empty()) failAt(path, 0, 0, "folder has no .csv, .tsv, .json or .hdf5 files");
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (stop.stop_requested()) {
            ImportResult cancelled;
            cancelled.dataset.source = path;
            cancelled.cancelled = true;
            return cancelled;
        }
        merger.add(files[i], options);
        if (progress) progress(i + 1, files.size());
    }
    if (result.dataset.demos.empty()) failNothingUsable(path, files.size(), result.problems);
    applyPoseMap(result, options, merger);
    if (result.dataset.demos.empty()) failNothingUsable(path, files.size(), result.problems);
    if (options.resample > 0) {
        for (Demonstration& demo : result.dataset.demos) {
            resampleDemonstration(demo, options.resample);
            demo.lines.clear();
        }
    }
    for (Diagnostic& w : computeStandardization(result.dataset)) {
        result.problems.push_back(std::move(w));
    }
    return result;
}

}  // namespace sb
