// Clustering metrics against ground truth (evaluation only: never used for learning or
// selection).
#pragma once

#include <vector>

namespace sb {

struct ClusteringScore {
    bool perfect = false;   // the partition of demos into codes equals the true partition
    double accuracy = 0.0;  // the paper's: each true skill's majority code counts as right
    double ari = 0.0;       // adjusted Rand index (1 = identical partitions, ~0 = chance)
};

// assignment and truth: one cluster index per demo (any integers, same length).
ClusteringScore scoreClustering(const std::vector<int>& assignment, const std::vector<int>& truth);
double adjustedRandIndex(const std::vector<int>& a, const std::vector<int>& b);
bool samePartition(const std::vector<int>& a, const std::vector<int>& b);

}  // namespace sb
