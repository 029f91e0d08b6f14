// Small generated datasets for the model tests: clearly different movement shapes.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/data/demonstration.h"
#include "core/util/rng.h"

namespace sb::test {

// `perShape` demos of each of three 2-channel shapes (a sine bump, a ramp, a dip-and-rise),
// each with its own amplitude and offset so demos of one shape are not identical.
inline Dataset threeShapes(int perShape, int samples, std::uint64_t seed = 5) {
    Dataset data;
    data.channels = {"x", "y"};
    Rng rng(seed);
    for (int s = 0; s < 3; ++s) {
        for (int i = 0; i < perShape; ++i) {
            Demonstration d;
            d.id = "shape" + std::to_string(s) + "_" + std::to_string(i);
            d.time = Eigen::VectorXd::LinSpaced(samples, 0.0, 1.0);
            d.values.resize(samples, 2);
            const double amp = rng.uniform(0.8, 1.2), off = rng.uniform(-0.1, 0.1);
            for (int j = 0; j < samples; ++j) {
                const double t = d.time(j);
                if (s == 0) {
                    d.values(j, 0) = amp * std::sin(M_PI * t) + off;
                    d.values(j, 1) = 0.5 * t;
                } else if (s == 1) {
                    d.values(j, 0) = amp * (1.0 - 2.0 * t) + off;
                    d.values(j, 1) = -amp * t;
                } else {
                    d.values(j, 0) = -amp * std::sin(2 * M_PI * t) + off;
                    d.values(j, 1) = amp * std::cos(M_PI * t);
                }
            }
            data.demos.push_back(std::move(d));
        }
    }
    return data;
}

// Small layers so training tests stay fast under the sanitizers.
// The demos of each shape (perShape consecutive demos) share a code, and the shapes' codes differ.
inline void expectOneCodePerShape(const std::vector<int>& assignment, int perShape) {
    std::set<int> codes;
    for (int s = 0; s < 3; ++s) {
        for (int i = 1; i < perShape; ++i)
            EXPECT_EQ(assignment[size_t(perShape * s + i)], assignment[size_t(perShape * s)]) << s;
        codes.insert(assignment[size_t(perShape * s)]);
    }
    EXPECT_EQ(codes.size(), 3u);
}

inline ModelConfig smallModel(int codes) {
    ModelConfig c;
    c.latent = 16;
    c.encoderHidden = {32, 32};
    c.decoderHidden = {32, 32};
    c.codes = codes;
    return c;
}

}  // namespace sb::test
