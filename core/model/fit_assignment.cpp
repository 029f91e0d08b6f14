// Decoder-fit scores, trajectory-space k-means and the reassignment step of discovery training.
#include "core/model/fit_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/model/codebook_init.h"

namespace sb {

FitGrid makeFitGrid(const std::vector<Eigen::MatrixXf>& demos, const Eigen::VectorXd& span,
                    int samples, float tolerance) {
    FitGrid grid;
    grid.tolerance = tolerance;
    grid.times = Eigen::VectorXf::LinSpaced(samples, 0.0f, 1.0f);
    grid.unit = span.cast<float>().unaryExpr([](float r) { return r > 1e-6f ? 1.0f / r : 1.0f; });
    for (const Eigen::MatrixXf& demo : demos) {
        const Eigen::Index n = demo.cols(), d = demo.rows() - 1;
        Eigen::MatrixXf values(d, samples);
        Eigen::Index j = 0;
        for (int i = 0; i < samples; ++i) {
            const float t = grid.times(i);
            while (j + 1 < n && demo(0, j + 1) < t) ++j;
            if (j + 1 >= n || demo(0, j) >= t) {
                values.col(i) = demo.col(j).tail(d);
                continue;
            }
            const float span = demo(0, j + 1) - demo(0, j);
            const float w = span > 0 ? (t - demo(0, j)) / span : 0.0f;
            values.col(i) = (1 - w) * demo.col(j).tail(d) + w * demo.col(j + 1).tail(d);
        }
        grid.demos.push_back(std::move(values));
    }
    return grid;
}

Eigen::MatrixXd codeFit(const VqCnmpNet<float>& net, const float* params, const FitGrid& grid) {
    const NetLayout& layout = net.layout();
    const Eigen::Map<const Eigen::MatrixXf> codebook(params + layout.codebook, layout.latent,
                                                     layout.codes);
    const double t = double(grid.times.size());
    Eigen::MatrixXd fit(layout.codes, Eigen::Index(grid.demos.size()));
    Eigen::MatrixXf mean, sigma;
    for (int k = 0; k < layout.codes; ++k) {
        net.decode(params, codebook.col(k), grid.times, mean, sigma);
        sigma = (grid.unit.asDiagonal() * sigma).cwiseMax(grid.tolerance);
        const Eigen::ArrayXXf logSigma = sigma.array().log();
        for (size_t d = 0; d < grid.demos.size(); ++d) {
            const Eigen::ArrayXXf r =
                (grid.unit.asDiagonal() * (grid.demos[d] - mean)).array() / sigma.array();
            fit(k, Eigen::Index(d)) =
                double((logSigma + 0.5f * r.square()).sum()) / t +
                0.5 * std::log(2 * std::numbers::pi) * double(layout.channels);
        }
    }
    return fit;
}

Eigen::MatrixXd gridFeatures(const FitGrid& grid) {
    const Eigen::Index size = grid.unit.size() * grid.times.size();
    Eigen::MatrixXd out(size, Eigen::Index(grid.demos.size()));
    for (size_t d = 0; d < grid.demos.size(); ++d) {
        const Eigen::MatrixXf scaled = grid.unit.asDiagonal() * grid.demos[d];
        out.col(Eigen::Index(d)) =
            Eigen::Map<const Eigen::VectorXf>(scaled.data(), size).cast<double>();
    }
    return out;
}

namespace {

std::vector<int> nearest(const Eigen::MatrixXd& points, const Eigen::MatrixXd& centers,
                         double* inertia) {
    std::vector<int> labels(size_t(points.cols()));
    double sum = 0;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
        Eigen::Index best;
        sum += (centers.colwise() - points.col(i)).colwise().squaredNorm().minCoeff(&best);
        labels[size_t(i)] = int(best);
    }
    if (inertia) *inertia = sum;
    return labels;
}

}  // namespace

std::vector<int> kMeansLabels(const Eigen::MatrixXd& points, int k, int restarts, Rng& rng) {
    std::vector<int> best;
    double bestInertia = std::numeric_limits<double>::infinity();
    const Eigen::MatrixXd none = Eigen::MatrixXd::Zero(points.rows(), k);
    for (int r = 0; r < std::max(1, restarts); ++r) {
        const Eigen::MatrixXd centers = seedCodebook(points, none, {}, rng, 20);
        double inertia = 0;
        std::vector<int> labels = nearest(points, centers, &inertia);
        if (inertia < bestInertia) {
            bestInertia = inertia;
            best = std::move(labels);
        }
    }
    return best;
}

std::vector<int> refitAssignment(const Eigen::MatrixXd& fit, const std::vector<int>& current,
                                 const Eigen::MatrixXd& features, double margin, Rng& rng) {
    const int codes = int(fit.rows());
    const Eigen::Index demos = fit.cols();
    std::vector<int> labels = current;
    for (Eigen::Index d = 0; d < demos; ++d) {
        Eigen::Index best;
        const double bestFit = fit.col(d).minCoeff(&best);
        const int now = labels[size_t(d)];
        if (now < 0 || now >= codes || bestFit < fit(now, d) - margin)
            labels[size_t(d)] = int(best);
    }
    for (int empty = 0; empty < codes; ++empty) {
        if (std::count(labels.begin(), labels.end(), empty) > 0) continue;
        // The code whose members fit worst in total, among those that can give some away.
        int worst = -1;
        double worstCost = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < codes; ++k) {
            double cost = 0;
            int members = 0;
            for (Eigen::Index d = 0; d < demos; ++d)
                if (labels[size_t(d)] == k) cost += fit(k, d), ++members;
            if (members >= 2 && cost > worstCost) worstCost = cost, worst = k;
        }
        if (worst < 0) break;  // fewer demos than codes
        std::vector<Eigen::Index> members;
        for (Eigen::Index d = 0; d < demos; ++d)
            if (labels[size_t(d)] == worst) members.push_back(d);
        Eigen::MatrixXd sub(features.rows(), Eigen::Index(members.size()));
        for (size_t i = 0; i < members.size(); ++i)
            sub.col(Eigen::Index(i)) = features.col(members[i]);
        const std::vector<int> halves = kMeansLabels(sub, 2, 3, rng);
        double cost[2] = {0, 0};
        int count[2] = {0, 0};
        for (size_t i = 0; i < members.size(); ++i) {
            cost[halves[i]] += fit(worst, members[i]);
            ++count[halves[i]];
        }
        if (count[0] == 0 || count[1] == 0) {  // identical features: split off one demo
            labels[size_t(members.back())] = empty;
            continue;
        }
        const int moved = cost[1] / count[1] > cost[0] / count[0] ? 1 : 0;
        for (size_t i = 0; i < members.size(); ++i)
            if (halves[i] == moved) labels[size_t(members[i])] = empty;
    }
    return labels;
}

}  // namespace sb
