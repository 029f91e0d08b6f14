// Longer VQ-CNMP runs at the default layer sizes: over several seeds, three clearly
// different movement shapes end on three codes, one per shape. Measured when written: 4 of 5
// seeds perfect (codebook collapse is the model's known weakness); the test guards that rate.
#include <gtest/gtest.h>

#include <set>

#include "core/model/trainer.h"
#include "shapes.h"

namespace sb {
namespace {

TEST(ClusteringSlow, ThreeShapesThreeCodesOverSeeds) {
    const Dataset data = test::threeShapes(5, 100);
    ModelConfig model;
    model.codes = 3;
    TrainConfig config;
    config.iterations = 3000;
    int perfect = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const TrainResult r = train(data, model, config, seed);
        std::set<int> codes;
        bool pure = true;
        for (int s = 0; s < 3; ++s) {
            for (int i = 1; i < 5; ++i)
                pure = pure && r.assignment[size_t(5 * s + i)] == r.assignment[size_t(5 * s)];
            codes.insert(r.assignment[size_t(5 * s)]);
        }
        if (pure && codes.size() == 3) ++perfect;
    }
    EXPECT_GE(perfect, 4) << perfect << " of 5 seeds clustered perfectly";
}

}  // namespace
}  // namespace sb
