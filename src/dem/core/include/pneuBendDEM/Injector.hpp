#pragma once
// Mass-flow injection of particles at a planar region (disc, or the faces of a planar
// inlet patch).
//
// Injection is BY MASS: each step the requested mass (massFlowRate * dt) is added to an
// accumulator; particles are created while the accumulator covers the mass of the next,
// pre-sampled particle (its radius is part of the state). A particle is placed at a
// random point of the region, moved radius * (1 + 1e-6) along the injection normal into
// the domain, and accepted only if the caller's `isFree(centre, radius)` says it
// overlaps no particle and no wall; after maxAttemptsPerParticle failed attempts the
// mass is carried over to the next step (never an overlap, never lost mass).
// The RNG state, the accumulator and the next radius are written by writeState() and
// restored by readState() (restart exactness).

#include "pneuBendDEM/ParticleStore.hpp"
#include "pneuBendDEM/RandomGenerator.hpp"
#include "pneuBendDEM/SizeDistribution.hpp"

#include <cmath>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace pneuBend {
namespace dem {

/// A planar injection region: a disc, or a set of triangles (a planar patch).
class InjectionRegion {
public:
    /// Disc of `radius` at `centre`; `normal` points into the domain (injection side).
    static InjectionRegion disc(const Vec3& centre, const Vec3& normal, double radius);
    /// Planar polygon faces (e.g. an inlet patch); with normalsPointOutOfDomain the face
    /// normals (OpenFOAM boundary convention) are flipped to point into the domain.
    static InjectionRegion fromFaces(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& faces,
                                     bool normalsPointOutOfDomain);

    /// Random point of the region whose in-plane distance to the disc rim is >= margin
    /// (disc only; for faces the wall check of the caller keeps particles off the rim).
    Vec3 samplePoint(RandomGenerator& random, double margin) const;
    const Vec3& normal() const { return normal_; }
    const Vec3& centre() const { return centre_; }
    double area() const { return area_; }
    /// Largest distance of a region point from centre().
    double outerRadius() const { return outerRadius_; }
    /// A particle centred at x may touch a new particle when its distance from the region's
    /// plane is at most 2 reach and from its centre, in the plane, at most outerRadius() +
    /// reach (reach: the largest new radius plus the largest present one).
    bool mayTouch(const Vec3& x, double reach) const
    {
        const Vec3 offset = x - centre_;
        const double normalDistance = offset.dot(normal_);
        return std::abs(normalDistance) <= 2.0 * reach &&
               (offset - normalDistance * normal_).norm() <= outerRadius_ + reach;
    }

private:
    InjectionRegion() = default;
    bool isDisc_ = true;
    Vec3 centre_ = Vec3::Zero();
    Vec3 normal_ = Vec3::UnitX();
    Vec3 tangentA_ = Vec3::UnitY();
    Vec3 tangentB_ = Vec3::UnitZ();
    double radius_ = 0.0;
    double area_ = 0.0;
    double outerRadius_ = 0.0;
    std::vector<Vec3> triangles_;        // 3 points per triangle
    std::vector<double> cumulativeArea_; // for area-weighted triangle choice
};

struct InjectorSettings {
    std::string name = "injector";
    double massFlowRate = 0.0;      ///< [kg/s] >= 0
    Vec3 velocity = Vec3::Zero();   ///< initial velocity [m/s]
    Vec3 angularVelocity = Vec3::Zero();
    int material = 0;
    double startTime = 0.0;
    double endTime = infinity;
    std::uint64_t seed = 12345;
    int maxAttemptsPerParticle = 30;

    void validate() const;
    /// Mass flow from a solids mass flux over an area: Gs [kg/m^2 s] * area.
    static double massFlowFromFlux(double solidsMassFlux, double area) { return solidsMassFlux * area; }
};

class Injector {
public:
    Injector(InjectorSettings settings, InjectionRegion region, SizeDistribution sizes, double particleDensity);

    /// Called once per step with the step's end time. Appends the accepted particles to
    /// `created` (not to a store: the caller adds them and must make later isFree calls
    /// see them). Returns the number created.
    using FreeSpaceTest = std::function<bool(const Vec3& centre, double radius)>;
    std::size_t inject(double time, double dt, const FreeSpaceTest& isFree, std::vector<ParticleInit>& created);

    /// True if a particle would be due this step (cheap; lets the caller skip preparing
    /// the free-space test).
    bool particleDue(double time, double dt) const;

    const InjectorSettings& settings() const { return settings_; }
    const InjectionRegion& region() const { return region_; }
    const SizeDistribution& sizes() const { return sizes_; }
    double particleDensity() const { return density_; }
    double massAccumulator() const { return massAccumulator_; }
    double nextRadius() const { return nextRadius_; }
    std::uint64_t injectedCount() const { return injectedCount_; }
    double injectedMass() const { return injectedMass_; }
    std::uint64_t failedAttempts() const { return failedAttempts_; }

    void writeState(std::ostream& out) const;
    void readState(std::istream& in);

private:
    double activeTime(double time, double dt) const;

    InjectorSettings settings_;
    InjectionRegion region_;
    SizeDistribution sizes_;
    double density_;
    RandomGenerator random_;
    double massAccumulator_ = 0.0;
    double nextRadius_ = 0.0;
    std::uint64_t injectedCount_ = 0;
    double injectedMass_ = 0.0;
    std::uint64_t failedAttempts_ = 0;
};

} // namespace dem
} // namespace pneuBend
