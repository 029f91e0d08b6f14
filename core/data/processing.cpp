// What happens to demos after reading: time normalization, resampling, standardization.
#include <algorithm>
#include "core/util/diagnostic.h"
#include <cmath>
#include <stdexcept>

#include "core/data/importer.h"
#include "core/util/text_file.h"

namespace sb {
namespace {

// Plain loops rather than Eigen reductions: gcc 12 warns (-Wmaybe-uninitialized) inside
// Eigen's AVX-512 reductions, and warnings are errors in CI.
double columnSum(const Eigen::MatrixXd& m, Eigen::Index c, double shift, bool squared) {
    double s = 0;
    const double* p = m.col(c).data();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        s += squared ? (p[r] - shift) * (p[r] - shift) : p[r];
    }
    return s;
}

}  // namespace

void normalizeTime(Demonstration& demo) {
    const Eigen::Index n = demo.time.size();
    if (n < 2) throw Error("normalizeTime: fewer than 2 samples");
    demo.startTime = demo.time[0];
    demo.duration = demo.time[n - 1] - demo.time[0];
    // Subtract first: absolute stamps (~1.7e9) keep their sub-millisecond steps this way.
    demo.time = (demo.time.array() - demo.startTime) / demo.duration;
    demo.time[n - 1] = 1.0;
}

void resampleDemonstration(Demonstration& demo, int n) {
    const Eigen::Index m = demo.time.size();
    if (n < 2) throw Error("resampleDemonstration: n must be at least 2");
    if (m < 2) throw Error("resampleDemonstration: fewer than 2 samples");
    const double t0 = demo.time[0], t1 = demo.time[m - 1];
    Eigen::VectorXd time = Eigen::VectorXd::LinSpaced(n, t0, t1);
    Eigen::MatrixXd values(n, demo.values.cols());
    Eigen::Index j = 0;  // segment [time[j], time[j+1]] holding the current target
    for (Eigen::Index k = 0; k < n; ++k) {
        while (j < m - 2 && demo.time[j + 1] < time[k]) ++j;
        const double span = demo.time[j + 1] - demo.time[j];
        const double w = std::clamp((time[k] - demo.time[j]) / span, 0.0, 1.0);
        values.row(k) = (1.0 - w) * demo.values.row(j) + w * demo.values.row(j + 1);
    }
    demo.time = std::move(time);
    demo.values = std::move(values);
}

std::vector<Diagnostic> computeStandardization(Dataset& dataset) {
    const Eigen::Index channels = dataset.channelCount();
    Standardization& stats = dataset.stats;
    stats.mean = Eigen::VectorXd::Zero(channels);
    stats.scale = Eigen::VectorXd::Ones(channels);
    double count = 0;
    for (const Demonstration& d : dataset.demos) count += static_cast<double>(d.values.rows());
    for (Eigen::Index c = 0; c < channels && count > 0; ++c) {
        double sum = 0, squares = 0;
        for (const Demonstration& d : dataset.demos) sum += columnSum(d.values, c, 0, false);
        stats.mean[c] = sum / count;
        for (const Demonstration& d : dataset.demos) {
            squares += columnSum(d.values, c, stats.mean[c], true);
        }
        stats.scale[c] = std::sqrt(squares / count);
    }
    std::vector<Diagnostic> warnings;
    for (Eigen::Index c = 0; c < channels; ++c) {
        const double mean = stats.mean[c], std = stats.scale[c];
        if (std >= 1e-9 * std::max(1.0, std::abs(mean))) continue;
        stats.scale[c] = 1.0;
        Diagnostic w;
        w.severity = Severity::Warning;
        w.file = dataset.source;
        w.message = "zero-variance channel " + dataset.channels[c] + " (constant " +
                    formatNumber(mean) + " in every demonstration; its scale is set to 1)";
        warnings.push_back(std::move(w));
    }
    return warnings;
}

}  // namespace sb
