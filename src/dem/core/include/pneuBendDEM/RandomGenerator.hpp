#pragma once
// Seeded random number generator whose full state can be written and read back
// (restart exactness). Uses std::mt19937_64 with our own portable transforms (the
// std:: distributions are implementation-defined and are not used).

#include <cstdint>
#include <iosfwd>
#include <random>

namespace pneuBend {
namespace dem {

class RandomGenerator {
public:
    explicit RandomGenerator(std::uint64_t seed = 5489u) : engine_(seed) {}

    /// Uniform in [0, 1) with 53 random bits.
    double uniform01() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
    /// Standard normal (Box-Muller, one value per call, no cached state).
    double standardNormal();

    /// Writes/reads the complete engine state (text).
    void write(std::ostream& out) const;
    void read(std::istream& in);

    bool operator==(const RandomGenerator& other) const { return engine_ == other.engine_; }

private:
    std::mt19937_64 engine_;
};

} // namespace dem
} // namespace pneuBend
