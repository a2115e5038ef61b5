#pragma once
// Particle radius distributions: "fixed", "uniform", "truncatedNormal".
//
// The reference size "1.4 +- 0.25 mm" has two readings, both provided:
//   baseCaseUniform():         uniform radius in [1.15, 1.65] mm
//   baseCaseTruncatedNormal(): normal, mean 1.4 mm, sigma 0.25 mm, truncated at mean
//                              +- 2 sigma = [0.9, 1.9] mm (ASSUMPTION on the truncation)
// They differ in mean particle mass (see meanCubedRadius()), which is why injection is
// by mass (Injector).

#include "pneuBendDEM/RandomGenerator.hpp"

#include <map>
#include <string>

namespace pneuBend {
namespace dem {

class SizeDistribution {
public:
    enum class Kind { fixed, uniform, truncatedNormal };

    static SizeDistribution fixed(double radius);
    static SizeDistribution uniform(double minRadius, double maxRadius);
    static SizeDistribution truncatedNormal(double meanRadius, double standardDeviation, double minRadius,
                                            double maxRadius);
    /// By name: "fixed" {radius}, "uniform" {minRadius, maxRadius},
    /// "truncatedNormal" {meanRadius, standardDeviation, minRadius, maxRadius}.
    static SizeDistribution byName(const std::string& kind, const std::map<std::string, double>& parameters);
    static SizeDistribution baseCaseUniform();
    static SizeDistribution baseCaseTruncatedNormal();

    /// Draws one radius [m].
    double sample(RandomGenerator& random) const;

    Kind kind() const { return kind_; }
    double minRadius() const { return minRadius_; }
    double maxRadius() const { return maxRadius_; }
    /// E[r^3] of the distribution (mean particle mass = 4/3 pi rho E[r^3]).
    double meanCubedRadius() const;

private:
    SizeDistribution() = default;
    Kind kind_ = Kind::fixed;
    double minRadius_ = 0.0;
    double maxRadius_ = 0.0;
    double meanRadius_ = 0.0;
    double standardDeviation_ = 0.0;
};

} // namespace dem
} // namespace pneuBend
