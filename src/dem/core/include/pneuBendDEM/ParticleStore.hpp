#pragma once
// Structure-of-arrays storage of all particles of one (sub)domain.
//
// Layout: indices [0, ownedCount()) are particles owned by this process and integrated;
// [ownedCount(), size()) are ghost (halo) copies of other processes' particles, which take
// part in contacts but are not integrated (a decomposed run, DomainExchange.hpp; ghosts
// must be cleared before owned particles are added or removed).
// Every particle has a stable ParticleId that survives reordering (spatial sorting,
// removals by swap-with-last) and restarts; indexOf(id) maps back to the current index.
// The arrays are public for fast read access by the adapter (e.g. externalForce is
// written by the coupling); their sizes must only be changed through this class.
// Capacity is reserved, so adding particles does not allocate per particle per step.

#include "pneuBendDEM/NearestFacetCache.hpp"
#include "pneuBendDEM/Types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace pneuBend {
namespace dem {

/// Maximum number of simultaneous wall contacts kept per particle.
constexpr int maxWallContactsPerParticle = 4;

/// History of one wall contact of a particle ("contact surface cluster", not a facet).
struct WallContactSlot {
    Vec3 normal = Vec3::Zero();                  ///< contact normal (wall -> particle) last step
    Vec3 tangentialDisplacement = Vec3::Zero();  ///< accumulated tangential spring [m]
    bool active = false;
    NearestFacetCache wearFace;                  ///< the wear face search's last answer (not state:
                                                 ///< neither written nor sent)
};

/// Initial state of one particle (manual injection, tests, restart of a single particle).
struct ParticleInit {
    Vec3 position = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
    Vec3 angularVelocity = Vec3::Zero();
    double radius = 1.4e-3;
    int material = 0;
};

class ParticleStore {
public:
    ParticleStore() = default;

    std::size_t size() const { return id.size(); }
    std::size_t ownedCount() const { return ownedCount_; }
    std::size_t ghostCount() const { return size() - ownedCount_; }

    /// Reserves capacity for n particles (all arrays).
    void reserve(std::size_t n);

    /// Appends an owned particle (no ghosts may be present); returns its index.
    /// mass and inertia are from density; ids must be unique.
    std::size_t addOwned(ParticleId particleId, const ParticleInit& init, double density);
    /// Appends a ghost copy of a remote particle; returns its index.
    std::size_t addGhost(ParticleId particleId, const ParticleInit& init, double density);
    /// Removes all ghosts.
    void clearGhosts();
    /// Removes owned particle `index` by moving the last owned one into its place.
    void removeOwned(std::size_t index);
    /// Reorders the owned particles: new index k holds old particle order[k].
    void permuteOwned(const std::vector<std::size_t>& order);

    /// Current index of a particle, or noIndex if absent.
    std::int64_t indexOf(ParticleId particleId) const
    {
        return particleId < indexOfId_.size() ? indexOfId_[particleId] : noIndex;
    }

    /// Wall contact slots of particle `index` (maxWallContactsPerParticle of them).
    WallContactSlot* wallSlots(std::size_t index) { return &wallContactSlots[index * maxWallContactsPerParticle]; }
    const WallContactSlot* wallSlots(std::size_t index) const
    {
        return &wallContactSlots[index * maxWallContactsPerParticle];
    }

    // ---- per-particle arrays (SoA) ----
    std::vector<ParticleId> id;
    std::vector<Vec3> position;          ///< centre [m]
    std::vector<Vec3> velocity;          ///< [m/s]
    std::vector<Vec3> kickVelocityChange;  ///< velocity change of the last half kick, (dt/2) a [m/s]: the
                                           ///< contact laws' predictor of the full-step velocity
    std::vector<Vec3> angularVelocity;   ///< [rad/s]
    std::vector<Vec3> contactForce;      ///< sum of contact forces, last force evaluation [N]
    std::vector<Vec3> contactTorque;     ///< sum of contact torques (without rolling friction) [N m]
    std::vector<double> rollingTorqueMagnitude;  ///< sum of CDT torque magnitudes [N m]
    std::vector<std::uint8_t> freeFlight;  ///< 1: flies free over the current outer step (FreeFlight.hpp)
    std::vector<Vec3> externalForce;     ///< coupling force (drag ...), filled by the caller [N]
    std::vector<Vec3> externalImpulse;   ///< integral of externalForce dt since last reset [N s]
    std::vector<Vec3> referencePosition; ///< position at the last neighbour-list build
    std::vector<double> radius;          ///< [m]
    std::vector<double> mass;            ///< [kg]
    std::vector<double> inverseMass;     ///< [1/kg]
    std::vector<double> inverseInertia;  ///< 1 / (2/5 m R^2)
    std::vector<std::int32_t> material;  ///< particle material index
    std::vector<WallContactSlot> wallContactSlots;  ///< maxWallContactsPerParticle per particle

private:
    std::size_t append(ParticleId particleId, const ParticleInit& init, double density);
    void moveParticle(std::size_t from, std::size_t to);
    void popBack();

    std::size_t ownedCount_ = 0;
    std::vector<std::int64_t> indexOfId_;  // dense: ids are assigned incrementally
};

} // namespace dem
} // namespace pneuBend
