#include "pneuBendDEM/FreeFlight.hpp"

#include <algorithm>
#include <cmath>

namespace pneuBend {
namespace dem {

void MultiRateSettings::validate() const
{
    requirePositive("multiRate.maxReach", maxReach);
    requireInRange("multiRate.accelerationSafety", accelerationSafety, 1.0, 1e3, true, true);
    requireInRange("multiRate.margin", margin, 0.0, 1.0, true, true);
}

std::size_t FreeFlightClassifier::classify(ParticleStore& particles, const std::vector<std::uint8_t>& inContact,
                                           const WallMesh& walls, const std::vector<InjectionZone>& injection,
                                           const Vec3& gravity, double outerStep, const MultiRateSettings& settings,
                                           const BendPipeSurface* smoothWall, const RemoteParticles* remote)
{
    const std::size_t n = particles.ownedCount();
    particles.freeFlight.assign(particles.size(), 0);
    if (n == 0) return 0;
    const double T = outerStep;
    const double gravityMagnitude = gravity.norm();

    // Speed bound of the step: the largest speed present (injection included)
    double maxSpeed = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) maxSpeed = std::max(maxSpeed, particles.velocity[i].norm());
    for (const InjectionZone& zone : injection) maxSpeed = std::max(maxSpeed, zone.speed);
    if (remote) maxSpeed = std::max(maxSpeed, remote->maxSpeed);
    // (decomposed: the reach bound of any particle of another process, the ghosts included,
    // whose external force is not sent)
    const double remoteReach =
        remote ? 2.0 * maxSpeed * T + 0.5 * remote->maxAcceleration * T * T + settings.margin : 0.0;

    // Reach of every particle over T: its own path bound if it has no contact, the
    // collision speed bound 2 v_max otherwise (thrownReach: also for every particle that
    // ends up sub-stepped, below)
    reach_.resize(particles.size());
    double maxRadius = 0.0;
    auto pathReach = [&](std::size_t i, double speed) {
        const double acceleration =
            settings.accelerationSafety * particles.externalForce[i].norm() * particles.inverseMass[i] +
            gravityMagnitude;
        return speed * T + 0.5 * acceleration * T * T + settings.margin;
    };
    auto thrownReach = [&](std::size_t i) {
        return remote && i >= n ? std::max(remoteReach, pathReach(i, 2.0 * maxSpeed)) : pathReach(i, 2.0 * maxSpeed);
    };
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const bool contact = i >= n || inContact[i] || particles.contactForce[i].squaredNorm() > 0.0;
        reach_[i] = contact ? thrownReach(i) : pathReach(i, particles.velocity[i].norm());
        maxRadius = std::max(maxRadius, particles.radius[i]);
    }

    // Candidates: no contact, reach within the limit, inside the wall grid, clear of walls,
    // of the injection zones and (decomposed) of the other domains
    const bool hasWalls = !smoothWall && walls.facetCount() > 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (inContact[i] || particles.contactForce[i].squaredNorm() > 0.0) continue;
        if (reach_[i] > settings.maxReach) continue;
        const Vec3& x = particles.position[i];
        const double clearance = particles.radius[i] + reach_[i];
        if (smoothWall) {
            if (smoothWall->distanceToWall(x) <= clearance) continue;
        } else if (hasWalls) {
            if (!walls.insideSearchBox(x) || clearance > walls.searchReach()) continue;
            if (walls.distanceToNearestFacet(x, clearance) <= clearance) continue;
        }
        bool nearInjection = false;
        for (const InjectionZone& zone : injection) {
            const Vec3 offset = x - zone.centre;
            const double normalDistance = offset.dot(zone.normal);
            const double zoneDepth = 2.0 * zone.maxRadius + clearance + 2.0 * maxSpeed * T;
            if (std::abs(normalDistance) < zoneDepth &&
                (offset - normalDistance * zone.normal).norm() < zone.outerRadius + zoneDepth) {
                nearInjection = true;
                break;
            }
        }
        if (nearInjection) continue;
        if (remote && remote->otherDomainWithin(x, clearance + remote->maxRadius + remoteReach)) continue;
        particles.freeFlight[i] = 1;
    }

    // A sub-stepped particle without contact now may still be thrown by a collision within
    // T (by another sub-stepped one, or a wall): only a free particle keeps its own path as
    // its reach. The grid cell covers the largest reach any particle can get (a thrown one:
    // every speed is at most v_max).
    double maxReach = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (i >= n || !particles.freeFlight[i]) reach_[i] = thrownReach(i);
        maxReach = std::max(maxReach, thrownReach(i));
    }

    // Particle-particle clearance on a cell grid of size >= the largest interaction
    // distance r_i + r_j + s_i + s_j
    const double cellSize = 2.0 * (maxRadius + maxReach);
    Vec3 lower = particles.position[0], upper = particles.position[0];
    for (std::size_t i = 1; i < particles.size(); ++i) {
        lower = lower.cwiseMin(particles.position[i]);
        upper = upper.cwiseMax(particles.position[i]);
    }
    const Eigen::Array3d extent = ((upper - lower) / cellSize).array().floor() + 1.0;
    // A degenerate spread (huge box against the cell) falls back to fewer, larger cells
    const double cellLimit = 4.0 * static_cast<double>(particles.size()) + 64.0;
    double scale = 1.0;
    while (extent.prod() / (scale * scale * scale) > cellLimit) scale *= 2.0;
    const double gridCell = cellSize * scale;
    const std::int64_t nx = static_cast<std::int64_t>(std::floor((upper.x() - lower.x()) / gridCell)) + 1;
    const std::int64_t ny = static_cast<std::int64_t>(std::floor((upper.y() - lower.y()) / gridCell)) + 1;
    const std::int64_t nz = static_cast<std::int64_t>(std::floor((upper.z() - lower.z()) / gridCell)) + 1;
    auto cellCoordinate = [&](const Vec3& x, int axis, std::int64_t count) {
        const std::int64_t c = static_cast<std::int64_t>((x[axis] - lower[axis]) / gridCell);
        return std::min(std::max<std::int64_t>(c, 0), count - 1);
    };
    const std::size_t cellCount = static_cast<std::size_t>(nx * ny * nz);
    cellStart_.assign(cellCount + 1, 0);
    cellOfParticle_.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const Vec3& x = particles.position[i];
        const std::int64_t cell =
            (cellCoordinate(x, 2, nz) * ny + cellCoordinate(x, 1, ny)) * nx + cellCoordinate(x, 0, nx);
        cellOfParticle_[i] = cell;
        ++cellStart_[static_cast<std::size_t>(cell) + 1];
    }
    for (std::size_t c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
    cellParticles_.resize(particles.size());
    {
        std::vector<std::uint32_t>& fill = cellParticles_;
        // counting sort: a running cursor per cell (cellStart_ shifted back afterwards)
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const std::size_t cell = static_cast<std::size_t>(cellOfParticle_[i]);
            fill[cellStart_[cell]++] = static_cast<std::uint32_t>(i);
        }
        for (std::size_t c = cellCount; c > 0; --c) cellStart_[c] = cellStart_[c - 1];
        cellStart_[0] = 0;
    }

    // Clearance of every candidate from every other particle; a candidate that fails becomes
    // sub-stepped, so its reach grows to the thrown bound and the others are tested again
    // (candidates only ever drop out: a few rounds at most)
    auto clearOfOthers = [&](std::size_t i) {
        const Vec3& x = particles.position[i];
        const std::int64_t cx = cellCoordinate(x, 0, nx), cy = cellCoordinate(x, 1, ny),
                           cz = cellCoordinate(x, 2, nz);
        bool clear = true;
        for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0); clear && z <= std::min(cz + 1, nz - 1); ++z) {
            for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); clear && y <= std::min(cy + 1, ny - 1); ++y) {
                for (std::int64_t xc = std::max<std::int64_t>(cx - 1, 0); clear && xc <= std::min(cx + 1, nx - 1);
                     ++xc) {
                    const std::size_t cell = static_cast<std::size_t>((z * ny + y) * nx + xc);
                    for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
                        const std::size_t j = cellParticles_[k];
                        if (j == i) continue;
                        const double limit = particles.radius[i] + particles.radius[j] + reach_[i] + reach_[j];
                        if ((particles.position[j] - x).squaredNorm() <= limit * limit) {
                            clear = false;
                            break;
                        }
                    }
                }
            }
        }
        return clear;
    };
    // (after the first round only the candidates in the cells around a new drop-out)
    std::vector<std::uint8_t>& retest = retestCell_;
    retest.assign(cellCount, 1);
    std::vector<std::uint8_t>& next = nextRetestCell_;
    next.assign(cellCount, 0);
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles.freeFlight[i] || !retest[static_cast<std::size_t>(cellOfParticle_[i])]) continue;
            if (clearOfOthers(i)) continue;
            particles.freeFlight[i] = 0;
            reach_[i] = thrownReach(i);
            changed = true;
            const Vec3& x = particles.position[i];
            const std::int64_t cx = cellCoordinate(x, 0, nx), cy = cellCoordinate(x, 1, ny),
                               cz = cellCoordinate(x, 2, nz);
            for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0); z <= std::min(cz + 1, nz - 1); ++z) {
                for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y) {
                    for (std::int64_t xc = std::max<std::int64_t>(cx - 1, 0); xc <= std::min(cx + 1, nx - 1); ++xc) {
                        next[static_cast<std::size_t>((z * ny + y) * nx + xc)] = 1;
                    }
                }
            }
        }
        retest.swap(next);
        std::fill(next.begin(), next.end(), 0);
    }
    std::size_t freeCount = 0;
    for (std::size_t i = 0; i < n; ++i) freeCount += particles.freeFlight[i];
    return freeCount;
}

}  // namespace dem
}  // namespace pneuBend
