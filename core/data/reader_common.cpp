// Checks and helpers shared by the CSV, JSON and npy readers.
#include <algorithm>

#include "core/data/readers.h"
#include "core/util/text_file.h"

namespace sb {

bool checkDemoTime(const Demonstration& demo, const std::function<void(int, Diagnostic&)>& where,
                   const std::function<std::string(int)>& describe,
                   std::vector<Diagnostic>& problems) {
    const auto& t = demo.time;
    Diagnostic d;
    d.file = demo.source;
    if (t.size() < 2) {
        if (t.size() == 1) where(0, d);
        d.message = "demonstration '" + demo.id + "' has " + std::to_string(t.size()) +
                    " sample(s); at least 2 are needed";
        problems.push_back(std::move(d));
        return false;
    }
    for (Eigen::Index i = 1; i < t.size(); ++i) {
        if (t[i] > t[i - 1]) continue;
        const int k = static_cast<int>(i);
        where(k, d);
        d.message = std::string(t[i] == t[i - 1] ? "repeated time " : "time goes backwards: ") +
                    formatNumber(t[i]) + " at " + describe(k) + " after " + formatNumber(t[i - 1]) +
                    " at " + describe(k - 1) + " in demonstration '" + demo.id + "'";
        problems.push_back(std::move(d));
        return false;
    }
    return true;
}

std::vector<int> selectChannels(const std::vector<std::string>& available,
                                const std::vector<std::string>& wanted,
                                const std::filesystem::path& file, const std::string& field) {
    std::vector<int> indices;
    for (const std::string& name : wanted) {
        auto it = std::find(available.begin(), available.end(), name);
        if (it == available.end()) {
            failAt(file, 0, 0,
                   "requested channel '" + name + "' not found; available: " + joinNames(available),
                   field);
        }
        if (std::count(wanted.begin(), wanted.end(), name) > 1) {
            failAt(file, 0, 0, "channel '" + name + "' requested more than once", field);
        }
        indices.push_back(static_cast<int>(it - available.begin()));
    }
    return indices;
}

std::string indexedId(const std::string& stem, std::size_t index, std::size_t count) {
    const std::size_t width =
        std::max<std::size_t>(3, std::to_string(count > 0 ? count - 1 : 0).size());
    std::string number = std::to_string(index);
    if (number.size() < width) number.insert(0, width - number.size(), '0');
    return stem + "_" + number;
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) {
        if (!out.empty()) out += ", ";
        out += n;
    }
    return out;
}

}  // namespace sb
