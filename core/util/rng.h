// Seeded random numbers whose sequence does not depend on the standard library's distributions.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace sb {

// std::mt19937_64's output is fixed by the standard; the distributions below are ours, so a
// seed gives the same numbers with any compiler or library.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    std::uint64_t next() { return engine_(); }

    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    // Uniform integer in [0, n), n > 0; rejection keeps it unbiased.
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
        std::uint64_t x = next();
        while (x >= limit) x = next();
        return x % n;
    }

    int belowInt(int n) { return static_cast<int>(below(static_cast<std::uint64_t>(n))); }

    // Standard normal, by Box-Muller (one draw of two uniforms per number).
    double normal() {
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }

private:
    std::mt19937_64 engine_;
};

}  // namespace sb
