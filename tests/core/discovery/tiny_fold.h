// Small data and settings for the discovery tests: three movement shapes and tiny networks, so
// a whole fold trains in well under a second.
#pragma once

#include <vector>

#include "core/discovery/fold.h"
#include "tests/core/model/shapes.h"

namespace sb::test {

// Three shapes, three demos each (ids shape<s>_<i>, dataset order shape-major).
inline Dataset tinyData() { return threeShapes(3, 30); }

inline FoldSettings tinyFold(std::vector<int> sizes, int seeds, int iterations = 300) {
    FoldSettings s;
    s.sizes = std::move(sizes);
    s.seeds = seeds;
    s.model = smallModel(2);
    s.model.encoderHidden = {32};
    s.model.decoderHidden = {32};
    s.train.iterations = iterations;
    s.train.warmup = 50;
    s.train.progressInterval = 50;
    s.jobs = 1;
    return s;
}

}  // namespace sb::test
