#include "pneuBendDEM/WallContacts.hpp"

namespace pneuBend {
namespace dem {

WallContacts::WallContacts(const ContactModelSettings& settings)
    : cosMergeAngle_(std::cos(settings.wallFeatureMergeAngleDeg * pi / 180.0)),
      clipNormalForce_(settings.clipsNormalForce())
{
}

void WallContacts::setFacetMaterials(const WallMesh& walls, const std::vector<int>& patchWallMaterial, int smoothPatch)
{
    smoothPatch_ = smoothPatch;
    smoothWallMaterial_ = static_cast<std::size_t>(smoothPatch) < patchWallMaterial.size()
                              ? patchWallMaterial[static_cast<std::size_t>(smoothPatch)]
                              : 0;
    facetWallMaterial_.resize(walls.facetCount());
    for (std::size_t f = 0; f < walls.facetCount(); ++f) {
        const std::size_t patch = static_cast<std::size_t>(walls.facet(f).patch);
        facetWallMaterial_[f] = patch < patchWallMaterial.size() ? patchWallMaterial[patch] : 0;
    }
}

namespace {
void addCandidates(const WallMesh& walls, const BendPipeSurface* smooth, const SmoothedFacets* smoothed,
                   const ParticleStore& particles, double skin, std::size_t index,
                   std::vector<std::uint32_t>& candidates)
{
    const Vec3& x = particles.referencePosition[index];
    const double radius = particles.radius[index];
    if (smooth) {  // one entry: the surface is within reach (or the centre behind it)
        if (smooth->distanceToWall(x) < radius + skin) candidates.push_back(0);
    } else if (walls.hasSearchGrid()) {
        if (!smoothed) {
            walls.candidateFacets(x, radius + skin, candidates);
            return;
        }
        // smoothed facets: within the largest reach, then each within its own
        const std::size_t first = candidates.size();
        walls.candidateFacets(x, radius + skin + smoothed->maxScreenMargin(), candidates);
        std::size_t kept = first;
        for (std::size_t k = first; k < candidates.size(); ++k) {
            const double reach = radius + skin + smoothed->screenMargin(candidates[k]);
            if (walls.squaredDistanceToFacet(candidates[k], x) < reach * reach) candidates[kept++] = candidates[k];
        }
        candidates.resize(kept);
    }
}
} // namespace

void WallContacts::buildCandidates(const WallMesh& walls, const ParticleStore& particles, double skin,
                                   std::size_t rows)
{
    candidateStart_.assign(rows + 1, 0);
    candidates_.clear();
    for (std::size_t i = 0; i < rows; ++i) {
        candidateStart_[i] = static_cast<std::uint32_t>(candidates_.size());
        addCandidates(walls, smooth_, smoothed_, particles, skin, i, candidates_);
    }
    candidateStart_[rows] = static_cast<std::uint32_t>(candidates_.size());
}

void WallContacts::buildCandidatesAmong(const WallMesh& walls, const ParticleStore& particles, double skin,
                                        const std::vector<std::uint32_t>& active, std::size_t rows)
{
    candidateStart_.assign(rows + 1, 0);
    candidates_.clear();
    std::size_t row = 0;  // a particle not in the list owns an empty row
    for (const std::uint32_t i : active) {
        while (row <= i) candidateStart_[row++] = static_cast<std::uint32_t>(candidates_.size());
        addCandidates(walls, smooth_, smoothed_, particles, skin, i, candidates_);
    }
    while (row <= rows) candidateStart_[row++] = static_cast<std::uint32_t>(candidates_.size());
}

void WallContacts::appendCandidates(const WallMesh& walls, const ParticleStore& particles, double skin,
                                    std::size_t index)
{
    addCandidates(walls, smooth_, smoothed_, particles, skin, index, candidates_);
    candidateStart_.push_back(static_cast<std::uint32_t>(candidates_.size()));
}

void WallContacts::markParticlesInContact(const ParticleStore& particles, std::vector<std::uint8_t>& inContact)
{
    const std::size_t n = particles.ownedCount();
    for (std::size_t i = 0; i < n; ++i) {
        const WallContactSlot* slots = particles.wallSlots(i);
        for (int k = 0; k < maxWallContactsPerParticle; ++k) {
            if (slots[k].active) inContact[i] = 1;
        }
    }
}

} // namespace dem
} // namespace pneuBend
