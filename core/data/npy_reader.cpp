// NumPy demonstrations: data (N, T, D) or (T, D), optional time file (T,) or (N, T).
#include <cmath>

#include "core/data/npy_array.h"
#include "core/data/readers.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// `values` are elements [first, first + count) of an array of `shape`.
void requireFinite(const double* values, std::size_t count, std::size_t first,
                   const std::vector<std::size_t>& shape, const fs::path& file) {
    for (std::size_t i = 0; i < count; ++i) {
        if (std::isfinite(values[i])) continue;
        // Turn the flat index back into the array's index for the message.
        std::string index;
        std::size_t rest = first + i;
        for (std::size_t k = shape.size(); k-- > 0;) {
            index = std::to_string(rest % shape[k]) + (index.empty() ? "" : ", ") + index;
            rest /= shape[k];
        }
        failAt(file, 0, 0, "non-finite value (NaN or infinity) at index [" + index + "]");
    }
}

fs::path resolveTimeFile(const fs::path& timeFile, const fs::path& dataFile) {
    if (timeFile.is_absolute()) return timeFile;
    const fs::path besideData = dataFile.parent_path() / timeFile;
    return fs::exists(besideData) ? besideData : timeFile;
}

// Time of every demo as rows of an (N, T) table; sample indices when there is no time file.
Eigen::MatrixXd loadTime(const fs::path& timeFile, std::size_t demos, std::size_t samples,
                         const fs::path& dataFile) {
    Eigen::MatrixXd time(demos, samples);
    if (timeFile.empty()) {
        for (std::size_t n = 0; n < demos; ++n) {
            for (std::size_t t = 0; t < samples; ++t) time(n, t) = static_cast<double>(t);
        }
        return time;
    }
    const NpyArray array = readNpyArray(timeFile);
    const auto& s = array.shape;
    const bool shared = s.size() == 1 && s[0] == samples;
    if (!shared && !(s.size() == 2 && s[0] == demos && s[1] == samples)) {
        failAt(timeFile, 0, 0,
               "time shape " + shapeText(s) + " does not fit data " + dataFile.filename().string() +
                   ": expected (" + std::to_string(samples) + ",) or (" + std::to_string(demos) +
                   ", " + std::to_string(samples) + ")",
               "shape");
    }
    requireFinite(array.data.data(), array.data.size(), 0, s, timeFile);
    for (std::size_t n = 0; n < demos; ++n) {
        for (std::size_t t = 0; t < samples; ++t) {
            time(n, t) = array.data[(shared ? 0 : n * samples) + t];
        }
    }
    return time;
}

}  // namespace

FileContents readNpyFile(const fs::path& file, const ImportOptions& options) {
    NpyFile array(file);
    const auto& s = array.shape();
    if (s.size() != 2 && s.size() != 3) {
        failAt(file, 0, 0,
               "expected shape (N, T, D) or (T, D) (demos, samples, channels), got " + shapeText(s),
               "shape");
    }
    const bool single = s.size() == 2;
    const std::size_t demos = single ? 1 : s[0], samples = s[s.size() - 2], width = s.back();
    if (demos == 0 || samples == 0 || width == 0)
        failAt(file, 0, 0, "shape " + shapeText(s) + " holds no demonstrations, samples or channels",
               "shape");

    std::vector<std::string> names;
    for (std::size_t d = 0; d < width; ++d) names.push_back("ch" + std::to_string(d));
    std::vector<int> pick;
    if (options.channels.empty()) {
        for (std::size_t d = 0; d < width; ++d) pick.push_back(static_cast<int>(d));
    } else {
        pick = selectChannels(names, options.channels, file);
    }
    const fs::path timeFile =
        options.timeFile.empty() ? fs::path() : resolveTimeFile(options.timeFile, file);
    const Eigen::MatrixXd time = loadTime(timeFile, demos, samples, file);

    FileContents contents;
    contents.time = timeFile.empty() ? "sample index" : timeFile.filename().string();
    for (int c : pick) contents.channels.push_back(names[c]);
    const std::string stem = file.stem().string();
    std::vector<double> rows(samples * width);  // one demo's, read from the file in turn
    for (std::size_t n = 0; n < demos; ++n) {
        array.read(n * rows.size(), rows.size(), rows.data());
        requireFinite(rows.data(), rows.size(), n * rows.size(), s, file);
        Demonstration demo;
        demo.id = single ? stem : indexedId(stem, n, demos);
        demo.source = file;
        demo.time = time.row(static_cast<Eigen::Index>(n)).transpose();
        demo.values.resize(samples, pick.size());
        for (std::size_t t = 0; t < samples; ++t) {
            for (std::size_t k = 0; k < pick.size(); ++k) {
                demo.values(t, k) = rows[t * width + pick[k]];
            }
        }
        auto where = [&](int, Diagnostic& d) {
            if (!timeFile.empty()) d.file = timeFile;
        };
        auto describe = [](int t) { return "sample " + std::to_string(t); };
        if (checkDemoTime(demo, where, describe, contents.problems)) {
            contents.demos.push_back(std::move(demo));
        }
    }
    return contents;
}

}  // namespace sb
