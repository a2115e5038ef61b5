#include "pneuBendDEM/SizeDistribution.hpp"

#include "pneuBendDEM/Material.hpp"
#include "pneuBendDEM/Types.hpp"

#include <cmath>

namespace pneuBend {
namespace dem {

SizeDistribution SizeDistribution::fixed(double radius)
{
    requirePositive("sizeDistribution.radius", radius);
    SizeDistribution d;
    d.kind_ = Kind::fixed;
    d.minRadius_ = d.maxRadius_ = d.meanRadius_ = radius;
    return d;
}

SizeDistribution SizeDistribution::uniform(double minRadius, double maxRadius)
{
    requirePositive("sizeDistribution.minRadius", minRadius);
    requireInRange("sizeDistribution.maxRadius", maxRadius, minRadius, infinity, true, false);
    SizeDistribution d;
    d.kind_ = Kind::uniform;
    d.minRadius_ = minRadius;
    d.maxRadius_ = maxRadius;
    d.meanRadius_ = 0.5 * (minRadius + maxRadius);
    return d;
}

SizeDistribution SizeDistribution::truncatedNormal(double meanRadius, double standardDeviation, double minRadius,
                                                   double maxRadius)
{
    requirePositive("sizeDistribution.meanRadius", meanRadius);
    requirePositive("sizeDistribution.standardDeviation", standardDeviation);
    requirePositive("sizeDistribution.minRadius", minRadius);
    requireInRange("sizeDistribution.maxRadius", maxRadius, minRadius, infinity, false, false);
    requireInRange("sizeDistribution.meanRadius", meanRadius, minRadius, maxRadius, true, true);
    SizeDistribution d;
    d.kind_ = Kind::truncatedNormal;
    d.minRadius_ = minRadius;
    d.maxRadius_ = maxRadius;
    d.meanRadius_ = meanRadius;
    d.standardDeviation_ = standardDeviation;
    return d;
}

SizeDistribution SizeDistribution::byName(const std::string& kind, const std::map<std::string, double>& parameters)
{
    auto get = [&](const std::string& key) {
        const auto it = parameters.find(key);
        if (it == parameters.end()) {
            throw InvalidParameter("sizeDistribution." + key, "missing for type '" + kind + "'");
        }
        return it->second;
    };
    if (kind == "fixed") return fixed(get("radius"));
    if (kind == "uniform") return uniform(get("minRadius"), get("maxRadius"));
    if (kind == "truncatedNormal") {
        return truncatedNormal(get("meanRadius"), get("standardDeviation"), get("minRadius"), get("maxRadius"));
    }
    throw InvalidParameter("sizeDistribution.type", "unknown type '" + kind +
                                                        "'; valid types: fixed, uniform, truncatedNormal");
}

SizeDistribution SizeDistribution::baseCaseUniform()
{
    return uniform(baseCase::meanRadius - baseCase::radiusSpread, baseCase::meanRadius + baseCase::radiusSpread);
}

SizeDistribution SizeDistribution::baseCaseTruncatedNormal()
{
    return truncatedNormal(baseCase::meanRadius, baseCase::radiusSpread,
                           baseCase::meanRadius - 2.0 * baseCase::radiusSpread,
                           baseCase::meanRadius + 2.0 * baseCase::radiusSpread);
}

double SizeDistribution::sample(RandomGenerator& random) const
{
    switch (kind_) {
    case Kind::fixed:
        return meanRadius_;
    case Kind::uniform:
        return random.uniform(minRadius_, maxRadius_);
    case Kind::truncatedNormal:
        for (;;) {  // rejection; acceptance >= 68 % for truncation at >= 1 sigma
            const double r = meanRadius_ + standardDeviation_ * random.standardNormal();
            if (r >= minRadius_ && r <= maxRadius_) return r;
        }
    }
    return meanRadius_;
}

double SizeDistribution::meanCubedRadius() const
{
    switch (kind_) {
    case Kind::fixed:
        return meanRadius_ * meanRadius_ * meanRadius_;
    case Kind::uniform: {
        const double a = minRadius_, b = maxRadius_;
        return (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
    }
    case Kind::truncatedNormal: {
        // Simpson's rule on the truncated density (smooth integrand, 2000 intervals).
        const int intervals = 2000;
        const double h = (maxRadius_ - minRadius_) / intervals;
        double weightSum = 0.0, cubeSum = 0.0;
        for (int k = 0; k <= intervals; ++k) {
            const double r = minRadius_ + k * h;
            const double z = (r - meanRadius_) / standardDeviation_;
            const double w = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
            const double density = std::exp(-0.5 * z * z);
            weightSum += w * density;
            cubeSum += w * density * r * r * r;
        }
        return cubeSum / weightSum;
    }
    }
    return 0.0;
}

} // namespace dem
} // namespace pneuBend
