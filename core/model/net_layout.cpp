// Parameter layout and initialization of the VQ-CNMP network.
#include "core/model/net_layout.h"

#include <cmath>

#include "core/util/rng.h"

namespace sb {

namespace {

std::vector<DenseLayout> chain(int in, const std::vector<int>& hidden, int out,
                               Eigen::Index& offset) {
    std::vector<DenseLayout> layers;
    int prev = in;
    auto add = [&](int size) {
        DenseLayout layer{prev, size, offset, offset + Eigen::Index(prev) * size};
        offset = layer.bias + size;
        layers.push_back(layer);
        prev = size;
    };
    for (int size : hidden) add(size);
    add(out);
    return layers;
}

}  // namespace

NetLayout makeNetLayout(const ModelConfig& config, int channels) {
    NetLayout layout;
    layout.channels = channels;
    layout.latent = config.latent;
    layout.codes = config.codes;
    layout.timeFeatures = config.timeFeatures;
    Eigen::Index offset = 0;
    layout.encoder = chain(1 + channels, config.encoderHidden, config.latent, offset);
    layout.decoder = chain(config.latent + 1 + 2 * config.timeFeatures, config.decoderHidden,
                           2 * channels, offset);
    layout.codebook = offset;
    layout.size = offset + Eigen::Index(config.latent) * config.codes;
    return layout;
}

std::vector<float> initialParameters(const NetLayout& layout, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<float> params(static_cast<size_t>(layout.size));
    auto fill = [&](Eigen::Index from, Eigen::Index count, double bound) {
        for (Eigen::Index i = from; i < from + count; ++i)
            params[static_cast<size_t>(i)] = static_cast<float>(rng.uniform(-bound, bound));
    };
    for (const auto* layers : {&layout.encoder, &layout.decoder}) {
        for (const DenseLayout& layer : *layers) {
            const double bound = 1.0 / std::sqrt(double(layer.in));
            fill(layer.weight, Eigen::Index(layer.in) * layer.out + layer.out, bound);
        }
    }
    fill(layout.codebook, Eigen::Index(layout.latent) * layout.codes, 1.0 / layout.codes);
    return params;
}

}  // namespace sb
