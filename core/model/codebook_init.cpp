// k-means++ seeding and Lloyd refinement of the codebook on demo encodings.
#include "core/model/codebook_init.h"

#include <algorithm>
#include <limits>

namespace sb {

namespace {

// Index sampled with probability proportional to weight; uniform when all weights are 0.
int sampleWeighted(const Eigen::VectorXd& weight, Rng& rng) {
    const double total = weight.sum();
    const int n = int(weight.size());
    if (!(total > 0)) return rng.belowInt(n);
    double r = rng.uniform() * total;
    for (int i = 0; i < n; ++i) {
        r -= weight(i);
        if (r < 0) return i;
    }
    return n - 1;
}

void lloyd(const Eigen::MatrixXd& z, Eigen::MatrixXd& centers, int iterations) {
    const Eigen::Index n = z.cols(), k = centers.cols();
    for (int it = 0; it < iterations; ++it) {
        Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(z.rows(), k);
        Eigen::VectorXi count = Eigen::VectorXi::Zero(k);
        for (Eigen::Index i = 0; i < n; ++i) {
            Eigen::Index best;
            (centers.colwise() - z.col(i)).colwise().squaredNorm().minCoeff(&best);
            sum.col(best) += z.col(i);
            ++count(best);
        }
        for (Eigen::Index c = 0; c < k; ++c)
            if (count(c) > 0) centers.col(c) = sum.col(c) / count(c);  // empty ones stay put
    }
}

}  // namespace

Eigen::VectorXd labelMean(const Eigen::MatrixXd& z, const std::vector<int>& labels, int k,
                          int& count) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(z.rows());
    count = 0;
    for (Eigen::Index i = 0; i < z.cols(); ++i) {
        if (labels[size_t(i)] == k) {
            sum += z.col(i);
            ++count;
        }
    }
    return count > 0 ? Eigen::VectorXd(sum / count) : sum;
}

Eigen::MatrixXd seedCodebook(const Eigen::MatrixXd& z, const Eigen::MatrixXd& current,
                             const std::vector<int>& labels, Rng& rng, int lloydIterations) {
    const Eigen::Index n = z.cols();
    const int codes = int(current.cols());
    Eigen::MatrixXd centers = Eigen::MatrixXd::Zero(z.rows(), codes);
    std::vector<bool> placed(size_t(codes), false);
    Eigen::VectorXd d2 = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    auto place = [&](int k, const Eigen::VectorXd& c) {
        centers.col(k) = c;
        placed[size_t(k)] = true;
        d2 = d2.cwiseMin((z.colwise() - c).colwise().squaredNorm().transpose());
    };
    for (int k = 0; k < codes && !labels.empty(); ++k) {
        int count = 0;
        const Eigen::VectorXd mean = labelMean(z, labels, k, count);
        if (count > 0) place(k, mean);
    }
    bool anyPlaced = std::find(placed.begin(), placed.end(), true) != placed.end();
    // Codes no label names are only for free demos: never seed them on a labelled encoding,
    // where they would take that demo's nearest-code encoding from its own code.
    Eigen::VectorXd candidate = Eigen::VectorXd::Ones(n);
    for (Eigen::Index i = 0; i < n && !labels.empty(); ++i)
        if (labels[size_t(i)] >= 0) candidate(i) = 0;
    for (int k = 0; k < codes; ++k) {
        if (placed[size_t(k)]) continue;
        if (!(candidate.sum() > 0)) {
            centers.col(k) = current.col(k);
            continue;
        }
        const Eigen::VectorXd weight =
            anyPlaced ? Eigen::VectorXd(d2.cwiseProduct(candidate)) : candidate;
        const bool duplicate = anyPlaced && !(weight.sum() > 0);
        Eigen::VectorXd c = z.col(sampleWeighted(duplicate ? candidate : weight, rng));
        // More codes than distinct encodings: a tiny offset keeps the copies apart.
        if (duplicate)
            for (Eigen::Index j = 0; j < c.size(); ++j) c(j) += 1e-3 * (rng.uniform() - 0.5);
        place(k, c);
        anyPlaced = true;
    }
    if (labels.empty()) lloyd(z, centers, lloydIterations);
    return centers;
}

}  // namespace sb
