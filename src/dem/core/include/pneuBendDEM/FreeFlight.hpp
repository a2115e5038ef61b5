#pragma once
// Multi-rate stepping: which particles may fly free over an outer (gas) step.
//
// In a dilute flow most particles touch nothing for most of the time. Over an outer step
// T = n dt a particle that cannot reach another particle, a wall or the injector's
// creation zone needs no contact-resolving sub-steps: DEMSystem advances it by ONE
// velocity-Verlet step of length T (gravity and the external force, i.e. drag, at both
// ends), while every other particle takes the n sub-steps of length dt.
//
// A particle is free when (all bounds conservative):
//  - it has no contact now (no pair in contact, no wall contact, zero contact force);
//  - its reach s_i = |v_i| T + 1/2 a_i T^2 + margin, with a_i = safety |F_ext,i|/m_i + |g|
//    (drag varies little over T: its relaxation time is ~1 s against T ~ 1e-4 s), is at
//    most maxReach;
//  - every other particle j is farther than r_i + r_j + s_i + s_j, where every particle
//    that is sub-stepped (in contact now, or not free for any other reason) may be thrown
//    by a collision within T: its reach uses the speed bound 2 v_max (a collision at most
//    doubles the speed of the lighter partner of a pair; v_max is the largest speed
//    present, injection included); only a free particle keeps its own path s_j.  A
//    candidate that fails is sub-stepped, its reach grows, and the others are tested
//    again until none fails;
//  - the nearest wall facet is farther than r_i + s_i;
//  - it is farther from every injection plane than 2 r_max,inj + r_i + s_i + 2 v_max T
//    (new particles appear within 2 r of the plane).
// The wall search uses a copy of the walls whose search grid DEMSystem builds with the
// reach r_max + skin + maxReach; a particle outside the grid box is never free.
//
// Decomposed (RemoteParticles): the ghosts present count as sub-stepped particles, v_max is
// the largest speed on any process, and a candidate must also be clear of every other
// process's domain by r_i + s_i + r_max + S, where S = 2 v_max T + 1/2 a_max T^2 + margin
// bounds the reach of any particle there (a_max: the largest safety |F_ext|/m + |g| on any
// process): no particle beyond this process's ghosts can reach it within T, it stays in its
// domain, and it is never needed as a ghost over T (DEMSystem sends no free particle).
//
// The sub-steps never visit a free particle: beginOuterStep collects the indices of the
// active (sub-stepped) particles once (again after removals or a spatial sort), and the kick,
// drift, force zeroing, wall loop, injection overlap test and the core's external force
// functor loop over that list; the sub-steps' neighbour list bins and pairs the active
// particles only (the clearance above rules out a pair with a free member within T), and
// their leaver check covers the active ones (endOuterStep checks the free ones). The
// classification itself (this class) still bins every particle in its own cell grid.

#include "pneuBendDEM/ParticleStore.hpp"
#include "pneuBendDEM/Types.hpp"
#include "pneuBendDEM/BendPipeSurface.hpp"
#include "pneuBendDEM/WallMesh.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace pneuBend {
namespace dem {

struct MultiRateSettings {
    bool enabled = false;
    double maxReach = 2e-3;          ///< largest reach of a free particle [m] (widens the wall grid)
    double accelerationSafety = 2.0; ///< factor on |F_ext|/m in the reach (>= 1)
    double margin = 1e-4;            ///< added to every reach [m] (>= 0)

    void validate() const;
};

/// An injection plane: new particles appear within 2 maxRadius of it, inside outerRadius.
struct InjectionZone {
    Vec3 centre = Vec3::Zero();
    Vec3 normal = Vec3::UnitX();
    double outerRadius = 0.0;
    double maxRadius = 0.0;
    double speed = 0.0;  ///< injection speed [m/s]
};

/// What a decomposed run's classification needs of the other processes (DEMSystem fills it).
struct RemoteParticles {
    double maxSpeed = 0.0;         ///< the largest particle speed on any process [m/s]
    double maxAcceleration = 0.0;  ///< the largest safety |F_ext|/m + |g| on any process [m/s^2]
    double maxRadius = 0.0;        ///< the largest radius on any process [m]
    /// True when another process's domain comes within `reach` of x.
    std::function<bool(const Vec3& x, double reach)> otherDomainWithin;
};

class FreeFlightClassifier {
public:
    /// Sets particles.freeFlight[i] for the owned particles over an outer step T; returns
    /// the number of free particles. `inContact[i]` (owned size) marks particles with a
    /// contact now. Reuses its buffers: no allocation once warmed up. With `smoothWall`
    /// (the exact bend pipe, BendPipeSurface.hpp) its distance replaces the facets'. With
    /// `remote` (a decomposed run) the ghosts and the other domains count as above.
    std::size_t classify(ParticleStore& particles, const std::vector<std::uint8_t>& inContact, const WallMesh& walls,
                         const std::vector<InjectionZone>& injection, const Vec3& gravity, double outerStep,
                         const MultiRateSettings& settings, const BendPipeSurface* smoothWall = nullptr,
                         const RemoteParticles* remote = nullptr);

private:
    std::vector<double> reach_;
    std::vector<std::uint8_t> retestCell_, nextRetestCell_;  ///< cells to test again
    std::vector<std::int64_t> cellOfParticle_;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> cellParticles_;
};

}  // namespace dem
}  // namespace pneuBend
