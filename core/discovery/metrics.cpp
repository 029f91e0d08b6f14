// Partition equality, adjusted Rand index and the paper's accuracy.
#include "core/discovery/metrics.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace sb {

namespace {

void checkLengths(const std::vector<int>& a, const std::vector<int>& b) {
    if (a.size() != b.size())
        throw Error("clustering: " + std::to_string(a.size()) + " and " +
                                    std::to_string(b.size()) + " labels cannot be compared");
}

double pairs(double n) { return n * (n - 1) / 2; }

}  // namespace

bool samePartition(const std::vector<int>& a, const std::vector<int>& b) {
    checkLengths(a, b);
    // Equal partitions differ only by a renaming: the label map must be one-to-one both ways.
    std::map<int, int> aToB, bToA;
    for (size_t i = 0; i < a.size(); ++i) {
        if (aToB.emplace(a[i], b[i]).first->second != b[i]) return false;
        if (bToA.emplace(b[i], a[i]).first->second != a[i]) return false;
    }
    return true;
}

// Hubert & Arabie (1985): (index - expected) / (max - expected) over pairs of items, from the
// contingency table of the two labelings.
double adjustedRandIndex(const std::vector<int>& a, const std::vector<int>& b) {
    checkLengths(a, b);
    std::map<std::pair<int, int>, int> both;
    std::map<int, int> rowSums, colSums;
    for (size_t i = 0; i < a.size(); ++i) {
        ++both[{a[i], b[i]}];
        ++rowSums[a[i]];
        ++colSums[b[i]];
    }
    double index = 0, rows = 0, cols = 0;
    for (const auto& cell : both) index += pairs(cell.second);
    for (const auto& row : rowSums) rows += pairs(row.second);
    for (const auto& col : colSums) cols += pairs(col.second);
    const double expected = a.size() < 2 ? 0.0 : rows * cols / pairs(double(a.size()));
    const double max = (rows + cols) / 2;
    // Zero only when both labelings are the same trivial partition (one cluster, or all
    // singletons, or fewer than two items).
    if (max == expected) return samePartition(a, b) ? 1.0 : 0.0;
    return (index - expected) / (max - expected);
}

ClusteringScore scoreClustering(const std::vector<int>& assignment, const std::vector<int>& truth) {
    ClusteringScore score;
    score.perfect = samePartition(assignment, truth);
    score.ari = adjustedRandIndex(assignment, truth);
    // Per true skill, the number of its demos in its most common code.
    std::map<int, std::map<int, int>> codesOfSkill;
    for (size_t i = 0; i < truth.size(); ++i) ++codesOfSkill[truth[i]][assignment[i]];
    int right = 0;
    for (const auto& skill : codesOfSkill) {
        int most = 0;
        for (const auto& code : skill.second) most = std::max(most, code.second);
        right += most;
    }
    score.accuracy = truth.empty() ? 0.0 : double(right) / double(truth.size());
    return score;
}

}  // namespace sb
