// One greppable line per demonstration: id, samples, duration and each channel's range.
#include "core/data/summary.h"
#include "core/util/number_text.h"

#include <algorithm>

namespace sb {
namespace {

}  // namespace

std::string summarizeDemonstration(const Dataset& dataset, const Demonstration& demo) {
    std::string line = demo.id + "  samples=" + std::to_string(demo.samples()) +
                       "  duration=" + numberText("%.3f", demo.duration) + "s ";
    for (Eigen::Index c = 0; c < demo.values.cols(); ++c) {
        const std::string name =
            c < dataset.channelCount() ? dataset.channels[c] : "ch" + std::to_string(c);
        line += " " + name + "[";
        if (demo.values.rows() > 0) {
            // A loop, not minCoeff(): gcc 12 warns inside Eigen's AVX-512 reductions.
            double lo = demo.values(0, c), hi = lo;
            for (Eigen::Index r = 1; r < demo.values.rows(); ++r) {
                lo = std::min(lo, demo.values(r, c));
                hi = std::max(hi, demo.values(r, c));
            }
            line += numberText("%.4g", lo) + "," + numberText("%.4g", hi);
        }
        line += "]";
    }
    return line;
}

std::string summarizeDataset(const Dataset& dataset) {
    std::string out;
    for (const Demonstration& demo : dataset.demos) {
        out += summarizeDemonstration(dataset, demo) + "\n";
    }
    return out;
}

}  // namespace sb
