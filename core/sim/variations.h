// Variations of an authored demonstration: the objects it touches moved inside their regions
// (keys relative to them move along), optional noise, each run in the simulator and kept only
// when it has the authored effect.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <stop_token>
#include <string>
#include <vector>

#include "core/sim/demonstrator.h"
#include "core/sim/keyframes.h"

namespace sb {

struct VariationOptions {
    int count = 10;          // variations to keep
    int tries = 0;           // runs at most; 0: five per variation
    double noise = 0.0;      // standard deviation (m) of Gaussian noise on x, y, z of every sample
    std::uint64_t seed = 1;  // same seed, same variations
};

struct VariationReport {
    std::vector<SceneDemo> kept;
    int tries = 0;
    std::map<std::string, int> rejected;  // reason -> how many tries it rejected
    std::vector<std::string> moved;       // the objects the variations move
    bool stopped = false;                 // a stop request ended it early

    // "kept 98 of 100 tries; rejected: 2 gripper collides with salt"; with the most common
    // reason first.
    std::string summary() const;
};

// Called after every try with (tries so far, kept so far).
using VariationProgress = std::function<void(int tries, int kept)>;

// `authored` is the run of `demo` in `scene` (runAuthored); a variation has its effect when the
// facts it added and removed (blocked aside) are added and removed again, and, with a label,
// when the label's effect holds. Objects move when a key is relative to them; they are placed
// uniformly in the demo area of the region they stand in, clear of the others. Throws sb::Error
// when the authored run itself failed, or when nothing would vary (no key relative to an object,
// no noise).
VariationReport makeVariations(const KitchenScene& scene, const AuthoredDemo& demo,
                               const ExecutionTrace& authored, const VariationOptions& options,
                               const VariationProgress& progress = {}, std::stop_token stop = {});

}  // namespace sb
