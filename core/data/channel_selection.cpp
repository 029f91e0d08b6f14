// A dataset narrowed to some of its channels.
#include "core/data/channel_selection.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <stdexcept>

namespace sb {

Dataset selectChannels(const Dataset& dataset, const std::vector<std::string>& channels) {
    std::vector<Eigen::Index> columns;
    for (const std::string& name : channels) {
        const auto it = std::find(dataset.channels.begin(), dataset.channels.end(), name);
        if (it == dataset.channels.end()) {
            throw Error("the dataset has no channel '" + name + "'");
        }
        columns.push_back(it - dataset.channels.begin());
    }
    Dataset out;
    out.source = dataset.source;
    out.options = dataset.options;
    out.channels = channels;
    const auto n = static_cast<Eigen::Index>(columns.size());
    if (dataset.stats.mean.size() == dataset.channelCount()) {
        out.stats.mean.resize(n);
        out.stats.scale.resize(n);
        for (Eigen::Index c = 0; c < n; ++c) {
            out.stats.mean(c) = dataset.stats.mean(columns[size_t(c)]);
            out.stats.scale(c) = dataset.stats.scale(columns[size_t(c)]);
        }
    }
    out.demos.reserve(dataset.demos.size());
    for (const Demonstration& demo : dataset.demos) {
        Demonstration copy = demo;
        copy.values.resize(demo.samples(), n);
        for (Eigen::Index c = 0; c < n; ++c)
            copy.values.col(c) = demo.values.col(columns[size_t(c)]);
        out.demos.push_back(std::move(copy));
    }
    return out;
}

}  // namespace sb
