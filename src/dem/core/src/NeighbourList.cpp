#include "pneuBendDEM/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pneuBend {
namespace dem {

namespace {
constexpr std::int64_t maxCells = 16'000'000;  // cap of the dense cell array
}

NeighbourList::NeighbourList(double skin) : skin_(skin)
{
    requirePositive("neighbourList.skin", skin);
}

void NeighbourList::setSkin(double skin)
{
    requirePositive("neighbourList.skin", skin);
    skin_ = skin;
}

std::vector<PairHistory> NeighbourList::contactHistories(const ParticleStore& particles) const
{
    std::vector<PairHistory> histories;
    for (const ParticlePair& pair : pairs_) {
        if (pair.inContact) {
            histories.push_back({particles.id[pair.first], particles.id[pair.second], pair.tangentialDisplacement});
        }
    }
    return histories;
}

void NeighbourList::build(const ParticleStore& particles)
{
    historyBuffer_.clear();
    for (const ParticlePair& pair : pairs_) {
        if (pair.inContact && pair.first < particles.size() && pair.second < particles.size()) {
            // Indices are those of the previous build; the caller guarantees that the ids at
            // those indices are unchanged or that removed/moved particles are handled via ids
            // captured before the change (see DEMSystem::captureHistories).
            historyBuffer_.push_back({particles.id[pair.first], particles.id[pair.second], pair.tangentialDisplacement});
        }
    }
    const std::vector<PairHistory> histories = historyBuffer_;
    build(particles, histories);
}

void NeighbourList::build(const ParticleStore& particles, const std::vector<PairHistory>& histories,
                          std::size_t binnedCount)
{
    const std::size_t count = std::min(binnedCount, particles.size());
    binned_.resize(count);
    std::iota(binned_.begin(), binned_.end(), 0u);
    buildPairs(particles, count);
    applyHistories(particles, histories);
    ++buildCount_;
}

void NeighbourList::buildAmong(const ParticleStore& particles, const std::vector<std::uint32_t>& owners,
                               const std::vector<PairHistory>& histories)
{
    // The listed owned particles (ascending), then the ghosts (indices above all owned ones)
    binned_.assign(owners.begin(), owners.end());
    for (std::size_t g = particles.ownedCount(); g < particles.size(); ++g) {
        binned_.push_back(static_cast<std::uint32_t>(g));
    }
    buildPairs(particles, particles.size());
    applyHistories(particles, histories);
    ++buildCount_;
}

void NeighbourList::buildPairs(const ParticleStore& particles, std::size_t indexCount)
{
    // Reset the cells used by the previous build (kept for addParticle()).
    for (std::int64_t cell : usedCells_) {
        cellHead_[static_cast<std::size_t>(cell)] = -1;
        cellOccupied_[static_cast<std::size_t>(cell) >> 6] = 0;
    }
    usedCells_.clear();
    builtParticleCount_ = 0;
    addedSinceBuild_.clear();
    const std::size_t n = indexCount;
    pairs_.clear();
    firstPairOfParticle_.assign(n + 1, 0);
    cellOfParticle_.assign(n, -1);
    if (binned_.empty()) {
        return;
    }
    const std::vector<Vec3>& x = particles.referencePosition;
    Vec3 lower = x[binned_.front()];
    Vec3 upper = lower;
    double maxRadius = 0.0;
    for (std::uint32_t i : binned_) {
        lower = lower.cwiseMin(x[i]);
        upper = upper.cwiseMax(x[i]);
        maxRadius = std::max(maxRadius, particles.radius[i]);
    }
    double cellSize = 2.0 * maxRadius + skin_;
    Eigen::Array3d extent = (upper - lower).array();
    std::int64_t nx = 0, ny = 0, nz = 0;
    for (;;) {
        nx = static_cast<std::int64_t>(extent.x() / cellSize) + 1;
        ny = static_cast<std::int64_t>(extent.y() / cellSize) + 1;
        nz = static_cast<std::int64_t>(extent.z() / cellSize) + 1;
        if (nx * ny * nz <= maxCells) {
            break;
        }
        cellSize *= 1.5;
    }
    cellSize_ = cellSize;
    const std::int64_t cellCount = nx * ny * nz;
    if (static_cast<std::int64_t>(cellHead_.size()) < cellCount) {
        // Grow with headroom: the particles' bounding box changes from build to build.
        cellHead_.assign(static_cast<std::size_t>(cellCount + cellCount / 2), -1);
        cellOccupied_.assign((cellHead_.size() >> 6) + 1, 0);
    }
    nextInCell_.resize(n);
    const double inverseCell = 1.0 / cellSize;
    // Whether any of the cells first..last (at most 64 apart) holds particles
    auto anyOccupied = [this](std::int64_t first, std::int64_t last) {
        const std::size_t firstWord = static_cast<std::size_t>(first) >> 6, lastWord = static_cast<std::size_t>(last) >> 6;
        const std::uint64_t fromFirst = ~std::uint64_t(0) << (first & 63);
        const std::uint64_t toLast = ~std::uint64_t(0) >> (63 - (last & 63));
        if (firstWord == lastWord) return (cellOccupied_[firstWord] & fromFirst & toLast) != 0;
        return (cellOccupied_[firstWord] & fromFirst) != 0 || (cellOccupied_[lastWord] & toLast) != 0;
    };
    auto cellCoordinate = [&](double value, double origin, std::int64_t cells) {
        std::int64_t c = static_cast<std::int64_t>((value - origin) * inverseCell);
        return std::min(std::max<std::int64_t>(c, 0), cells - 1);
    };
    // Insert in reverse so that each cell's list runs in increasing particle index.
    for (std::size_t b = binned_.size(); b-- > 0;) {
        const std::size_t k = binned_[b];
        const std::int64_t cx = cellCoordinate(x[k].x(), lower.x(), nx);
        const std::int64_t cy = cellCoordinate(x[k].y(), lower.y(), ny);
        const std::int64_t cz = cellCoordinate(x[k].z(), lower.z(), nz);
        const std::int64_t cell = (cz * ny + cy) * nx + cx;
        cellOfParticle_[k] = cell;
        if (cellHead_[static_cast<std::size_t>(cell)] < 0) {
            usedCells_.push_back(cell);
            cellOccupied_[static_cast<std::size_t>(cell) >> 6] |= std::uint64_t(1) << (cell & 63);
        }
        nextInCell_[k] = cellHead_[static_cast<std::size_t>(cell)];
        cellHead_[static_cast<std::size_t>(cell)] = static_cast<std::int64_t>(k);
    }
    // CSR rows: a particle that is not binned owns an empty row, and so does a ghost
    // (binned_ ascends, the ghosts come last): a ghost-ghost pair is another process's
    // contact, the owned-ghost pairs are in the owned particle's row
    const std::size_t ownedCount = particles.ownedCount();
    std::size_t row = 0;
    for (const std::uint32_t owner : binned_) {
        const std::size_t i = owner;
        if (i >= ownedCount) break;
        while (row <= i) firstPairOfParticle_[row++] = pairs_.size();
        const std::int64_t cell = cellOfParticle_[i];
        const std::int64_t cx = cell % nx;
        const std::int64_t cy = (cell / nx) % ny;
        const std::int64_t cz = cell / (nx * ny);
        const double reachI = particles.radius[i] + skin_;
        // The 27 cells clipped to the grid once, in the order z, y, x (the pairs' order, and
        // so the force sums', is that of the cells)
        const std::int64_t xFirst = std::max<std::int64_t>(cx - 1, 0), xLast = std::min(cx + 1, nx - 1);
        const std::int64_t yFirst = std::max<std::int64_t>(cy - 1, 0), yLast = std::min(cy + 1, ny - 1);
        const std::int64_t zFirst = std::max<std::int64_t>(cz - 1, 0), zLast = std::min(cz + 1, nz - 1);
        for (std::int64_t z = zFirst; z <= zLast; ++z) {
            for (std::int64_t y = yFirst; y <= yLast; ++y) {
                const std::int64_t row = (z * ny + y) * nx;
                if (!anyOccupied(row + xFirst, row + xLast)) continue;
                for (std::int64_t xCell = xFirst; xCell <= xLast; ++xCell) {
                    if (!(cellOccupied_[static_cast<std::size_t>(row + xCell) >> 6] >> ((row + xCell) & 63) & 1)) {
                        continue;
                    }
                    for (std::int64_t j = cellHead_[static_cast<std::size_t>(row + xCell)]; j >= 0;
                         j = nextInCell_[static_cast<std::size_t>(j)]) {
                        if (static_cast<std::size_t>(j) <= i) continue;
                        const double reach = reachI + particles.radius[static_cast<std::size_t>(j)];
                        if ((x[i] - x[static_cast<std::size_t>(j)]).squaredNorm() < reach * reach) {
                            ParticlePair pair;
                            pair.first = static_cast<std::uint32_t>(i);
                            pair.second = static_cast<std::uint32_t>(j);
                            pairs_.push_back(pair);
                        }
                    }
                }
            }
        }
    }
    while (row <= n) firstPairOfParticle_[row++] = pairs_.size();
    gridLower_ = lower;
    cellsX_ = nx;
    cellsY_ = ny;
    cellsZ_ = nz;
    builtParticleCount_ = n;
    builtMaxRadius_ = maxRadius;
}

bool NeighbourList::addParticle(const ParticleStore& particles, std::size_t index)
{
    if (builtParticleCount_ == 0 || index != builtParticleCount_ + addedSinceBuild_.size() ||
        index >= particles.size()) {
        return false;
    }
    // The 27 cells cover r_new + r_j + skin only if r_new <= cell - r_max(build) - skin.
    if (particles.radius[index] > cellSize_ - builtMaxRadius_ - skin_) return false;
    const std::vector<Vec3>& x = particles.referencePosition;
    const Vec3& position = x[index];
    const double reachNew = particles.radius[index] + skin_;
    auto addIfNear = [&](std::size_t j) {
        const double reach = reachNew + particles.radius[j];
        if ((x[j] - position).squaredNorm() < reach * reach) {
            ParticlePair pair;
            pair.first = static_cast<std::uint32_t>(j);
            pair.second = static_cast<std::uint32_t>(index);
            pairs_.push_back(pair);
        }
    };
    const double inverseCell = 1.0 / cellSize_;
    auto cellCoordinate = [&](double value, double origin, std::int64_t cells) {
        const double c = (value - origin) * inverseCell;
        if (!(c > 0.0)) return std::int64_t(0);  // clamping keeps the 27-cell search complete
        return std::min(static_cast<std::int64_t>(c), cells - 1);
    };
    const std::int64_t cx = cellCoordinate(position.x(), gridLower_.x(), cellsX_);
    const std::int64_t cy = cellCoordinate(position.y(), gridLower_.y(), cellsY_);
    const std::int64_t cz = cellCoordinate(position.z(), gridLower_.z(), cellsZ_);
    for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0); z <= std::min(cz + 1, cellsZ_ - 1); ++z) {
        for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, cellsY_ - 1); ++y) {
            for (std::int64_t xc = std::max<std::int64_t>(cx - 1, 0); xc <= std::min(cx + 1, cellsX_ - 1); ++xc) {
                for (std::int64_t j = cellHead_[static_cast<std::size_t>((z * cellsY_ + y) * cellsX_ + xc)]; j >= 0;
                     j = nextInCell_[static_cast<std::size_t>(j)]) {
                    addIfNear(static_cast<std::size_t>(j));
                }
            }
        }
    }
    for (std::size_t j : addedSinceBuild_) addIfNear(j);
    addedSinceBuild_.push_back(index);
    return true;
}

void NeighbourList::applyHistories(const ParticleStore& particles, const std::vector<PairHistory>& histories)
{
    for (const PairHistory& history : histories) {
        const std::int64_t a = particles.indexOf(history.firstId);
        const std::int64_t b = particles.indexOf(history.secondId);
        if (a == noIndex || b == noIndex) {
            continue;  // a partner was removed
        }
        const std::size_t first = static_cast<std::size_t>(std::min(a, b));
        const std::size_t second = static_cast<std::size_t>(std::max(a, b));
        // The history is stored for the force on `first` (normal from second to first):
        // its sign flips with the pair's orientation.
        const Vec3 displacement = (static_cast<std::size_t>(a) == first) ? history.tangentialDisplacement
                                                                         : Vec3(-history.tangentialDisplacement);
        auto apply = [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) {
                if (pairs_[k].first == first && pairs_[k].second == second) {
                    pairs_[k].inContact = true;
                    pairs_[k].tangentialDisplacement = displacement;
                    return true;
                }
            }
            return false;
        };
        if (first < builtParticleCount_ && second < builtParticleCount_) {
            apply(firstPairOfParticle_[first], firstPairOfParticle_[first + 1]);
        } else {
            apply(firstPairOfParticle_[builtParticleCount_], pairs_.size());  // appended pairs
        }
    }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> NeighbourList::bruteForcePairs(
    const std::vector<Vec3>& positions, const std::vector<double>& radii, double extra)
{
    std::vector<std::pair<std::uint32_t, std::uint32_t>> result;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        for (std::size_t j = i + 1; j < positions.size(); ++j) {
            const double reach = radii[i] + radii[j] + extra;
            if ((positions[i] - positions[j]).squaredNorm() < reach * reach) {
                result.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
            }
        }
    }
    return result;
}

} // namespace dem
} // namespace pneuBend
