// Formatting progress and decoded trajectories, and reading forced-assignment files.
#include "core/model/model_text.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/util/diagnostic.h"
#include "core/util/text_file.h"

namespace sb {

std::string formatProgress(const TrainProgress& p) {
    char head[200];
    std::snprintf(head, sizeof head, "iteration %d/%d%s nll=%.4f vq=%.5f loss=%.4f codes=%d/%zu",
                  p.iteration, p.iterations, p.warmup ? " (warm-up)" : "", p.loss.nll, p.loss.vq,
                  p.loss.total, p.codesUsed, p.usage.size());
    std::string line = head;
    line += " usage=";
    for (size_t k = 0; k < p.usage.size(); ++k) {
        if (k > 0) line += ',';
        line += std::to_string(p.usage[k]);
    }
    return line;
}

std::string decodingToCsv(const VqCnmp& model, const Decoding& d) {
    // The mean in the log's own columns and units when the model knows its pose map.
    const PoseMap& map = model.poseMap();
    const bool source = map.known() && convertedChannels(map) == model.channels();
    const std::vector<std::string> names = source ? sourceColumns(map) : model.channels();
    const Eigen::MatrixXd mean = source ? toSourceUnits(map, d.mean) : d.mean;
    std::ostringstream out;
    out.precision(9);
    out << 't';
    for (const std::string& c : names) out << ',' << c;
    for (const std::string& c : model.channels()) out << ",sigma_" << c;
    out << '\n';
    for (Eigen::Index i = 0; i < d.times.size(); ++i) {
        out << d.times(i);
        for (Eigen::Index c = 0; c < mean.cols(); ++c) out << ',' << mean(i, c);
        for (Eigen::Index c = 0; c < d.sigma.cols(); ++c) out << ',' << d.sigma(i, c);
        out << '\n';
    }
    return out.str();
}

std::vector<int> loadAssignment(const std::filesystem::path& file, const Dataset& dataset,
                                int codes, std::vector<std::string>& warnings) {
    std::ifstream in(file, std::ios::binary);
    if (!in) failAt(file, 0, 0, "cannot open the assignment file");
    const nlohmann::json json =
        parseJson(std::string(std::istreambuf_iterator<char>(in), {}), file);
    if (!json.is_object()) failAt(file, 1, 1, "expected an object {\"demo id\": code, ...}");
    std::set<std::string> names;
    for (const auto& [id, value] : json.items()) {
        if (value.is_string())
            names.insert(value.get<std::string>());
        else if (!value.is_number_integer())
            failAt(file, 0, 0, "expected an integer code or a label string", id);
    }
    std::map<std::string, int> codeOfName;
    for (const std::string& n : names) codeOfName.emplace(n, int(codeOfName.size()));
    std::map<std::string, int> byId;
    for (const auto& [id, value] : json.items()) {
        const int code =
            value.is_string() ? codeOfName[value.get<std::string>()] : value.get<int>();
        if (code < 0 || code >= codes)
            failAt(file, 0, 0,
                   "code " + std::to_string(code) + " outside 0.." + std::to_string(codes - 1) +
                       " (raise --codes)",
                   id);
        byId[id] = code;
    }
    std::vector<int> assignment;
    for (const Demonstration& d : dataset.demos) {
        const auto it = byId.find(d.id);
        assignment.push_back(it == byId.end() ? -1 : it->second);
        if (it != byId.end()) byId.erase(it);
    }
    for (const auto& [id, code] : byId)
        warnings.push_back(file.string() + ": no demonstration '" + id + "' in the dataset");
    return assignment;
}

}  // namespace sb
