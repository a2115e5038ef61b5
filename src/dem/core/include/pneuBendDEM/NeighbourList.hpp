#pragma once
// Verlet neighbour list of particle pairs built with a cell-linked list.
//
// build() bins the particles' referencePosition (set to the current position by the
// caller before a normal rebuild) into cubic cells of edge >= 2 r_max + skin and stores
// every pair (i < j) with |x_i - x_j| < r_i + r_j + skin, except ghost-ghost pairs (both
// indices >= ownedCount(): another process computes them). The list stays valid until a
// particle has moved more than skin/2 from its referencePosition (the caller checks that
// and rebuilds). Each pair carries its tangential contact history; a rebuild transfers
// the history of pairs in contact by particle id, so it survives reordering.
// Cost: O(N) per build (dense cell array over the particles' bounding box, only the used
// cells are reset), no allocation once the capacities have grown. Beside the array, one bit
// per cell says whether it holds particles: the 27 cells around a particle are first looked
// up there (three cells of a row in one word, a bitmap 64 times smaller than the array and
// so in cache), the array only for the cells that hold any. Over base case A's L-shaped pipe
// the box has about 10 cells per used one, and the array's misses were a third of a build.

#include "pneuBendDEM/ParticleStore.hpp"

#include <cstdint>
#include <vector>

namespace pneuBend {
namespace dem {

/// One candidate pair and its contact history.
struct ParticlePair {
    std::uint32_t first = 0;   ///< index (first < second)
    std::uint32_t second = 0;
    Vec3 tangentialDisplacement = Vec3::Zero();
    bool inContact = false;    ///< the pair was in contact at the last force evaluation
};

/// History of a pair in contact, keyed by ids (for rebuilds and restart files).
struct PairHistory {
    ParticleId firstId = 0;
    ParticleId secondId = 0;
    Vec3 tangentialDisplacement = Vec3::Zero();
};

class NeighbourList {
public:
    explicit NeighbourList(double skin = 0.5e-3);

    double skin() const { return skin_; }
    void setSkin(double skin);

    /// Rebuilds the pair list from particles.referencePosition (all particles, ghosts
    /// included), transferring the contact history of the previous list.
    void build(const ParticleStore& particles);
    /// Rebuilds and sets the contact history from `histories` instead (restart). Only the
    /// first `binnedCount` particles are binned (default all); the others must then be
    /// appended with addParticle() in index order, and applyHistories() called.
    void build(const ParticleStore& particles, const std::vector<PairHistory>& histories,
               std::size_t binnedCount = static_cast<std::size_t>(-1));
    /// Rebuilds from referencePosition with only the owned particles `owners` (ascending
    /// indices) and the ghosts binned: the pairs among them, nothing for the other owned
    /// particles (their CSR rows are empty). For the sub-steps of a multi-rate outer step,
    /// where the unlisted (free) particles provably touch nothing (DEMSystem.cpp).
    void buildAmong(const ParticleStore& particles, const std::vector<std::uint32_t>& owners,
                    const std::vector<PairHistory>& histories);
    /// Sets the contact history of listed pairs from id-keyed histories.
    void applyHistories(const ParticleStore& particles, const std::vector<PairHistory>& histories);
    /// Particles appended with addParticle() since the last build.
    std::size_t appendedSinceBuild() const { return addedSinceBuild_.size(); }

    /// Adds the pairs of a particle appended to `particles` (index = last) since the last
    /// build, without a rebuild: uses the cell grid of the last build (reference
    /// positions) plus the other particles appended since. Returns false if there is no
    /// grid yet (the caller must rebuild).
    bool addParticle(const ParticleStore& particles, std::size_t index);

    std::vector<ParticlePair>& pairs() { return pairs_; }
    const std::vector<ParticlePair>& pairs() const { return pairs_; }

    /// Histories of the pairs in contact (ids), e.g. for writing a restart file.
    std::vector<PairHistory> contactHistories(const ParticleStore& particles) const;

    /// Linear cell index of each particle at the last build (for spatial sorting).
    const std::vector<std::int64_t>& cellOfParticle() const { return cellOfParticle_; }
    double cellSize() const { return cellSize_; }
    std::uint64_t buildCount() const { return buildCount_; }

    /// Reference: all pairs (i < j) with |x_i - x_j| < r_i + r_j + extra, by brute force.
    static std::vector<std::pair<std::uint32_t, std::uint32_t>> bruteForcePairs(
        const std::vector<Vec3>& positions, const std::vector<double>& radii, double extra);

private:
    /// Bins binned_ (ascending indices below indexCount) and lists their pairs.
    void buildPairs(const ParticleStore& particles, std::size_t indexCount);

    double skin_;
    double cellSize_ = 0.0;
    Vec3 gridLower_ = Vec3::Zero();
    std::int64_t cellsX_ = 0, cellsY_ = 0, cellsZ_ = 0;
    std::size_t builtParticleCount_ = 0;          // index range [0, count) of the last build
    std::vector<std::uint32_t> binned_;           // particles binned at the last build (ascending)
    std::vector<std::int64_t> usedCells_;         // cells holding particles since the last build
    double builtMaxRadius_ = 0.0;                 // largest radius at the last build
    std::vector<std::size_t> addedSinceBuild_;    // appended later (not in the cells)
    std::uint64_t buildCount_ = 0;
    std::vector<ParticlePair> pairs_;
    std::vector<std::size_t> firstPairOfParticle_;  // CSR rows (pairs grouped by first)
    std::vector<std::int64_t> cellHead_;
    std::vector<std::uint64_t> cellOccupied_;     // bit c % 64 of word c / 64: cell c holds particles
    std::vector<std::int64_t> nextInCell_;
    std::vector<std::int64_t> cellOfParticle_;
    std::vector<PairHistory> historyBuffer_;
};

} // namespace dem
} // namespace pneuBend
