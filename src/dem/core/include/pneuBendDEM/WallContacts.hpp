#pragma once
// WallContacts: the particle-wall contacts, in the order the force loop runs them.
//
//   1. candidates: the Verlet wall list, the facets within r + skin of each particle at
//      the last neighbour build (CSR rows, one per owned particle, from the wall mesh's
//      static search grid); particles appended between builds get a row of their own.
//   2. per particle and step: the closest point on each candidate facet; a facet closer
//      than r is a contact candidate (normal from the closest point to the centre,
//      overlap r - distance). A centre behind a facet's plane within its footprint has
//      penetrated the wall: the particle is flagged lost.
//   3. clustering: candidates whose normals lie within the merge angle of a cluster's
//      deepest normal are ONE contact (a smooth or faceted wall); the cluster keeps the
//      deepest overlap and the overlap-weighted mean normal of its FACE (interior)
//      contacts, edge/vertex candidates counting only when it has none (a convex edge or
//      corner): an edge/vertex of a facet next to a touched face is the same contact seen
//      from the neighbouring facet (LIGGGHTS / Hu et al. 2013 rule).
//   4. history transfer: each cluster takes the tangential spring of the previous step's
//      contact (WallContactSlot) with the closest normal within the merge angle, rotated
//      into its tangent plane; none is an onset.
//   5. force: the contact law (ContactLaw.hpp) with R* = r, m* = m, the partner's
//      material the facet's wall material, the lever r - overlap; recorded by the
//      ContactRecorder (statistics and the wear of the deepest facet's face).
//
// Smoothed facets (setSmoothedFacets: a triangulated surface's smooth interpolation,
// SmoothedFacets.hpp): in step 2 a facet gives the smooth surface's wall point where the
// centre projects into it along the interpolated normals (a face candidate: overlap
// r - d, the interpolated normal; none when d >= r even if the flat facet is nearer) and
// its flat closest point elsewhere, which counts only when the centre projects onto no
// smoothed facet whose normal lies within the merge angle of it (a feature edge, an open
// rim); a centre behind the smooth surface has penetrated it. The screen of step 2 and the candidate rows reach each facet's
// screen margin further (SmoothedFacets::screenMargin).
//
// With a smooth surface (setSmoothSurface: the exact bend pipe, BendPipeSurface.hpp) the
// facets take no part in the contacts: a particle's candidate row holds one entry when the
// surface is within r + skin of its reference position; per step the surface gives its
// wall points (one, two in the mitre's outer corner), each a contact without clustering,
// whose history is matched by normal as in 4 (it persists along the smooth wall); a centre
// behind the surface is flagged lost as in 2.
// Wear faces (setWearFaces): when the contact surface is not the CFD wall faces (the
// smooth surface, or facets of a triangulated surface, constant/triSurface), each contact
// is recorded on the wall face nearest its contact point (the wear faces' search grid)
// with that face's patch; a contact with no face within the grid's reach is counted
// (unmappedWearContacts) and adds no wear.

#include "pneuBendDEM/BendPipeSurface.hpp"
#include "pneuBendDEM/ContactLaw.hpp"
#include "pneuBendDEM/ContactModel.hpp"
#include "pneuBendDEM/ContactRecorder.hpp"
#include "pneuBendDEM/MaterialPairTable.hpp"
#include "pneuBendDEM/ParticleStore.hpp"
#include "pneuBendDEM/SmoothedFacets.hpp"
#include "pneuBendDEM/SubSteppedParticles.hpp"
#include "pneuBendDEM/WallMesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pneuBend {
namespace dem {

class WallContacts {
public:
    /// Candidate facets kept per particle and step (the deepest first when more touch).
    static constexpr int maxCandidatesPerParticle = 32;

    /// The merge angle and the normal-force clip of the settings (validated there).
    explicit WallContacts(const ContactModelSettings& settings);

    // ---- the walls ----
    /// Wall material of each facet from its patch (patchWallMaterial, default 0); the
    /// smooth surface's contacts take the material of patch `smoothPatch`.
    void setFacetMaterials(const WallMesh& walls, const std::vector<int>& patchWallMaterial, int smoothPatch = 0);
    /// Contacts with this smooth surface instead of the facets (nullptr: the facets); the
    /// surface must outlive the contacts.
    void setSmoothSurface(const BendPipeSurface* surface) { smooth_ = surface; }
    bool usesSmoothSurface() const { return smooth_ != nullptr; }
    /// Contacts with the smooth interpolation of the facets (built from the contact
    /// facets; nullptr: the flat facets); it must outlive the contacts.
    void setSmoothedFacets(const SmoothedFacets* smoothed)
    {
        smoothed_ = smoothed;
        reachMargin_ = smoothed ? smoothed->maxScreenMargin() : 0.0;
    }
    /// The distance beyond r + skin the candidate rows reach at most (the smoothed facets'
    /// largest screen margin, SmoothedFacets.hpp; 0 for flat facets) [m].
    double reachMargin() const { return reachMargin_; }
    /// Records the wear on the faces of `faces` nearest each contact point (its search grid
    /// built); nullptr: on the contact facets' own faces.
    void setWearFaces(const WallMesh* faces) { wearFaces_ = faces; }
    /// Wall contacts (per contact and recorded step) with no wear face within reach.
    std::uint64_t unmappedWearContacts() const { return unmappedWearContacts_; }

    // ---- candidates (the Verlet wall list) ----
    /// Rows for particles [0, rows) from their reference positions.
    void buildCandidates(const WallMesh& walls, const ParticleStore& particles, double skin, std::size_t rows);
    /// Rows [0, rows) with candidates for the `active` particles only (ascending); the
    /// others get empty rows (a multi-rate outer step).
    void buildCandidatesAmong(const WallMesh& walls, const ParticleStore& particles, double skin,
                              const std::vector<std::uint32_t>& active, std::size_t rows);
    /// Appends the row of particle `index` (the next one).
    void appendCandidates(const WallMesh& walls, const ParticleStore& particles, double skin, std::size_t index);
    /// True when the lists hold a row for each of `ownedCount` particles.
    bool hasRowsFor(std::size_t ownedCount) const { return candidateStart_.size() == ownedCount + 1; }
    bool noCandidates() const { return candidates_.empty(); }

    // ---- per-particle results of the last force evaluation ----
    /// Zeroes the counts and force sums of `ownedCount` particles.
    void clearParticleSums(std::size_t ownedCount)
    {
        contactCount_.assign(ownedCount, 0);
        normalForce_.assign(ownedCount, 0.0);
    }
    /// Resizes them to `ownedCount` (new entries zero) and zeroes particle `index`'s.
    void resizeParticleSums(std::size_t ownedCount)
    {
        contactCount_.resize(ownedCount, 0);
        normalForce_.resize(ownedCount, 0.0);
    }
    void clearParticleSum(std::size_t index)
    {
        contactCount_[index] = 0;
        normalForce_[index] = 0.0;
    }
    /// Number of wall contacts (clusters) of each owned particle.
    const std::vector<std::uint8_t>& contactCount() const { return contactCount_; }
    /// Normal force magnitudes of each particle's wall contacts summed [N].
    const std::vector<double>& normalForce() const { return normalForce_; }
    /// Particles found behind a wall face (indices, possibly repeated); the caller
    /// removes them and clears the list.
    std::vector<std::size_t>& penetratedParticles() { return penetrated_; }

    /// Sets `inContact` of every owned particle with an active wall slot.
    static void markParticlesInContact(const ParticleStore& particles, std::vector<std::uint8_t>& inContact);

    /// Clears the wall histories of the sub-stepped particles (no candidate anywhere).
    template <bool activeOnly>
    static void clearHistories(ParticleStore& particles, const SubSteppedParticles& stepped);

    /// Forces on the sub-stepped particles (added to contactForce, contactTorque,
    /// rollingTorqueMagnitude), the Hertz energy added to `elasticEnergy` and the largest
    /// overlap / radius into `maxOverlapRatio`; recorded when `record`.
    /// Law: a ContactLaw (ContactLaw.hpp).
    /// `walls`: the contact facets (unused with a smooth surface).
    template <class Law, bool record, bool activeOnly>
    void computeForces(ParticleStore& particles, const SubSteppedParticles& stepped, const WallMesh& walls,
                       const MaterialPairTable& materials, ContactRecorder& recorder, double tangentialIncrementTime,
                       double& elasticEnergy, double& maxOverlapRatio);

private:
    /// The smooth surface's contacts (computeForces with setSmoothSurface).
    template <class Law, bool record, bool activeOnly>
    void computeSmoothForces(ParticleStore& particles, const SubSteppedParticles& stepped,
                             const MaterialPairTable& materials, ContactRecorder& recorder,
                             double tangentialIncrementTime, double& elasticEnergy, double& maxOverlapRatio);
    /// One contact of particle i: history (step 4), force (step 5), record; fills `newSlot`.
    /// `face`/`patch`: the contact surface's face and patch (the wear faces' when set).
    template <class Law, bool record>
    void applyContact(ParticleStore& particles, std::size_t i, const Vec3& normal, double overlap,
                      const PairParameters& parameters, int face, int patch, const WallContactSlot* slots,
                      bool* slotTaken, WallContactSlot& newSlot, ContactRecorder& recorder,
                      double tangentialIncrementTime, double& elastic, double& maxRatio);
    /// The wear face and patch of a contact at `point` (setWearFaces), else the given ones:
    /// the nearest wear facet, the contact's cached one while it provably is (NearestFacetCache.hpp:
    /// the search's answer, bit for bit).
    void wearFace(const Vec3& point, NearestFacetCache& cache, int& face, int& patch) const;

    struct Candidate {
        Vec3 normal;
        double overlap;
        int facet;
        bool faceInterior;  // closest point inside the facet (a face contact, not edge/vertex)
        bool flatFallback;  // smoothed facets: the flat facet where the smooth point is not on it
    };
    struct Cluster {
        Vec3 firstNormal;
        Vec3 weightedNormal;
        double overlap;
        int facet;  // of the deepest candidate
    };

    /// Step 2: the contact candidates of a particle at x; false if it penetrated a facet.
    bool findCandidates(const WallMesh& walls, std::uint32_t begin, std::uint32_t end, const Vec3& x, double radius,
                        Candidate* candidates, int& candidateCount) const;
    /// Step 3: the clusters of the candidates (sorted deepest first here).
    int clusterCandidates(Candidate* candidates, int candidateCount, Cluster* clusters) const;
    /// Step 4: the previous contact (slot) whose normal is closest to `normal` within the
    /// merge angle and not taken yet, or -1.
    int matchHistory(const WallContactSlot* slots, const bool* slotTaken, const Vec3& normal) const;

    double cosMergeAngle_;
    bool clipNormalForce_;
    const BendPipeSurface* smooth_ = nullptr;
    const SmoothedFacets* smoothed_ = nullptr;
    double reachMargin_ = 0.0;
    const WallMesh* wearFaces_ = nullptr;
    int smoothPatch_ = 0;
    int smoothWallMaterial_ = 0;
    mutable std::uint64_t unmappedWearContacts_ = 0;
    std::vector<int> facetWallMaterial_;
    std::vector<std::uint32_t> candidateStart_;  // CSR row starts, one row per particle
    std::vector<std::uint32_t> candidates_;      // facet indices
    std::vector<std::uint8_t> contactCount_;
    std::vector<double> normalForce_;
    std::vector<std::size_t> penetrated_;
};

inline bool WallContacts::findCandidates(const WallMesh& walls, std::uint32_t begin, std::uint32_t end, const Vec3& x,
                                         double radius, Candidate* candidates, int& candidateCount) const
{
    const double radiusSquared = radius * radius;
    candidateCount = 0;
    // smoothed facets: the normals where the centre projects onto the smooth surface
    constexpr int maxCovering = 8;
    Vec3 covering[maxCovering];
    int coveringCount = 0;
    bool anyFallback = false;
    for (std::uint32_t k = begin; k < end && candidateCount < maxCandidatesPerParticle; ++k) {
        const int facetIndex = static_cast<int>(candidates_[k]);
        const WallFacet& facet = walls.facet(static_cast<std::size_t>(facetIndex));
        FacetFeature feature;
        const Vec3 closest = closestPointOnTriangle(x, facet.vertexA, facet.vertexB, facet.vertexC, feature);
        const Vec3 offset = x - closest;
        const double distanceSquared = offset.squaredNorm();
        if (smoothed_) {
            // The smooth surface lies within heightBound of the facet (d >= flat distance -
            // bound); the screen is wider (screenMargin), so that the facets on which the
            // centre projects are known wherever a flat neighbour touches.
            const double reach = radius + smoothed_->screenMargin(static_cast<std::size_t>(facetIndex));
            if (distanceSquared >= reach * reach) continue;
        } else if (distanceSquared >= radiusSquared) {
            continue;
        }
        // Penetrated: the centre is behind the facet's plane within its footprint (the
        // offset from the closest point is anti-parallel to the inward normal; at a
        // genuine convex edge the offset is oblique and this does not trigger).
        const double normalOffset = offset.dot(facet.inwardNormal);
        if (normalOffset < 0.0 && normalOffset * normalOffset > (1.0 - 1e-6) * distanceSquared) return false;
        if (smoothed_) {
            SmoothWallPoint point;
            if (smoothed_->wallPoint(static_cast<std::size_t>(facetIndex), facet, x, point)) {
                if (point.distance < 0.0) return false;  // behind the smooth surface
                if (coveringCount < maxCovering) covering[coveringCount++] = point.inwardNormal;
                if (point.distance >= radius) continue;
                Candidate& candidate = candidates[candidateCount++];
                candidate.normal = point.inwardNormal;
                candidate.overlap = radius - point.distance;
                candidate.facet = facetIndex;
                candidate.faceInterior = true;
                candidate.flatFallback = false;
                continue;
            }
            if (distanceSquared >= radiusSquared) continue;
            anyFallback = true;
        }
        const double distance = std::sqrt(distanceSquared);
        Candidate& candidate = candidates[candidateCount++];
        candidate.normal = distance > 1e-12 * radius ? Vec3(offset / distance) : facet.inwardNormal;
        candidate.overlap = radius - distance;
        candidate.facet = facetIndex;
        candidate.faceInterior = feature == FacetFeature::interior;
        candidate.flatFallback = smoothed_ != nullptr;
    }
    if (anyFallback && coveringCount > 0) {
        // A flat facet where the centre projects onto the smooth surface within the merge
        // angle is that surface seen flat (touching or not): drop it.
        int kept = 0;
        for (int c = 0; c < candidateCount; ++c) {
            bool covered = false;
            if (candidates[c].flatFallback) {
                for (int s = 0; s < coveringCount && !covered; ++s) {
                    covered = covering[s].dot(candidates[c].normal) > cosMergeAngle_;
                }
            }
            if (!covered) candidates[kept++] = candidates[c];
        }
        candidateCount = kept;
    }
    return true;
}

inline int WallContacts::clusterCandidates(Candidate* candidates, int candidateCount, Cluster* clusters) const
{
    // Deepest first (insertion sort; few candidates).
    for (int a = 1; a < candidateCount; ++a) {
        Candidate moving = candidates[a];
        int b = a - 1;
        while (b >= 0 && candidates[b].overlap < moving.overlap) {
            candidates[b + 1] = candidates[b];
            --b;
        }
        candidates[b + 1] = moving;
    }
    int clusterCount = 0;
    for (int c = 0; c < candidateCount; ++c) {
        const Candidate& candidate = candidates[c];
        bool merged = false;
        for (int k = 0; k < clusterCount; ++k) {
            if (candidate.normal.dot(clusters[k].firstNormal) > cosMergeAngle_) {
                if (candidate.faceInterior) clusters[k].weightedNormal += candidate.overlap * candidate.normal;
                merged = true;
                break;
            }
        }
        if (!merged && clusterCount < maxWallContactsPerParticle) {
            clusters[clusterCount++] = {candidate.normal,
                                        candidate.faceInterior ? Vec3(candidate.overlap * candidate.normal)
                                                               : Vec3(Vec3::Zero()),
                                        candidate.overlap, candidate.facet};
        }
    }
    return clusterCount;
}

inline int WallContacts::matchHistory(const WallContactSlot* slots, const bool* slotTaken, const Vec3& normal) const
{
    int match = -1;
    double bestCos = cosMergeAngle_;
    for (int k = 0; k < maxWallContactsPerParticle; ++k) {
        if (!slots[k].active || slotTaken[k]) continue;
        const double cosAngle = slots[k].normal.dot(normal);
        if (cosAngle > bestCos) {
            bestCos = cosAngle;
            match = k;
        }
    }
    return match;
}

template <bool activeOnly>
void WallContacts::clearHistories(ParticleStore& particles, const SubSteppedParticles& stepped)
{
    const std::size_t count = stepped.count<activeOnly>();
    for (std::size_t s = 0; s < count; ++s) {
        WallContactSlot* slots = particles.wallSlots(stepped.index<activeOnly>(s));
        for (int k = 0; k < maxWallContactsPerParticle; ++k) slots[k].active = false;
    }
}

inline void WallContacts::wearFace(const Vec3& point, NearestFacetCache& cache, int& face, int& patch) const
{
    if (!wearFaces_) return;
    const int facet = wearFaces_->nearestFacetCached(point, cache);
    if (facet < 0) {
        face = -1;
        ++unmappedWearContacts_;
        return;
    }
    face = wearFaces_->facet(static_cast<std::size_t>(facet)).face;
    patch = wearFaces_->facet(static_cast<std::size_t>(facet)).patch;
}

template <class Law, bool record>
void WallContacts::applyContact(ParticleStore& particles, std::size_t i, const Vec3& normal, double overlap,
                                const PairParameters& parameters, int face, int patch, const WallContactSlot* slots,
                                bool* slotTaken, WallContactSlot& newSlot, ContactRecorder& recorder,
                                double tangentialIncrementTime, double& elastic, double& maxRatio)
{
    const Vec3& x = particles.position[i];
    const double radius = particles.radius[i];
    const Vec3& velocity = particles.velocity[i];
    const Vec3& spin = particles.angularVelocity[i];
    const double mass = particles.mass[i];
    const int match = matchHistory(slots, slotTaken, normal);
    typename Law::History tangentialDisplacement = Vec3::Zero();
    const bool onset = match < 0;
    if (!onset) {
        slotTaken[match] = true;
        tangentialDisplacement = slots[match].tangentialDisplacement;
        Law::Tangential::rotateIntoTangentPlane(tangentialDisplacement, normal);
    }
    const double lever = radius - overlap;
    const Vec3 relativeVelocity = velocity - lever * spin.cross(normal);
    const double normalVelocity = relativeVelocity.dot(normal);
    const Vec3 tangentialVelocity = relativeVelocity - normalVelocity * normal;
    const double predictedNormalVelocity = normalVelocity + particles.kickVelocityChange[i].dot(normal);
    const ContactForce contact =
        Law::evaluate(parameters, radius, mass, overlap, normalVelocity, predictedNormalVelocity, tangentialVelocity,
                      tangentialDisplacement, tangentialIncrementTime, clipNormalForce_);
    particles.contactForce[i] += contact.normalForce * normal + contact.tangentialForce;
    particles.contactTorque[i] -= lever * normal.cross(contact.tangentialForce);
    if constexpr (Law::Rolling::addsTorque) {
        particles.rollingTorqueMagnitude[i] += Law::Rolling::torquePerLever(parameters, contact.normalForce) * lever;
    }
    newSlot.normal = normal;
    newSlot.tangentialDisplacement = tangentialDisplacement;
    newSlot.active = true;
    newSlot.wearFace = onset ? NearestFacetCache{} : slots[match].wearFace;
    elastic += 0.4 * contact.elasticNormalForce * overlap;
    maxRatio = std::max(maxRatio, overlap / radius);
    normalForce_[i] += std::abs(contact.normalForce);
    if constexpr (record) {
        const Vec3 point = x - lever * normal;
        wearFace(point, newSlot.wearFace, face, patch);
        if (face >= 0) {
            recorder.recordWallWear(face, mass, contact.normalForce, normalVelocity, contact.tangentialForce,
                                    tangentialVelocity, tangentialIncrementTime, onset);
        }
        recorder.recordContact<true>(point, normal, patch, particles.id[i], static_cast<ParticleId>(patch),
                                     contact.normalForce, contact.tangentialForce, normalVelocity, onset);
    }
}

template <class Law, bool record, bool activeOnly>
void WallContacts::computeForces(ParticleStore& particles, const SubSteppedParticles& stepped, const WallMesh& walls,
                                 const MaterialPairTable& materials, ContactRecorder& recorder,
                                 double tangentialIncrementTime, double& elasticEnergy, double& maxOverlapRatio)
{
    if (candidates_.empty()) {
        // No particle near a wall: clear stale wall histories cheaply.
        clearHistories<activeOnly>(particles, stepped);
        return;
    }
    if constexpr (record) recorder.ensureWallWear(wearFaces_ ? wearFaces_->faceCount() : walls.faceCount());
    if (smooth_) {
        computeSmoothForces<Law, record, activeOnly>(particles, stepped, materials, recorder,
                                                     tangentialIncrementTime, elasticEnergy, maxOverlapRatio);
        return;
    }
    double elastic = 0.0;
    double maxRatio = maxOverlapRatio;
    Candidate candidates[maxCandidatesPerParticle];
    Cluster clusters[maxWallContactsPerParticle];
    const std::size_t count = stepped.count<activeOnly>();
    for (std::size_t s = 0; s < count; ++s) {
        const std::size_t i = stepped.index<activeOnly>(s);
        WallContactSlot* slots = particles.wallSlots(i);
        const std::uint32_t begin = candidateStart_[i];
        const std::uint32_t end = candidateStart_[i + 1];
        if (begin == end) {
            for (int k = 0; k < maxWallContactsPerParticle; ++k) slots[k].active = false;
            continue;
        }
        const Vec3& x = particles.position[i];
        const double radius = particles.radius[i];
        int candidateCount = 0;
        if (!findCandidates(walls, begin, end, x, radius, candidates, candidateCount)) {
            penetrated_.push_back(i);
            for (int k = 0; k < maxWallContactsPerParticle; ++k) slots[k].active = false;
            continue;
        }
        const int clusterCount = clusterCandidates(candidates, candidateCount, clusters);
        WallContactSlot newSlots[maxWallContactsPerParticle];
        bool slotTaken[maxWallContactsPerParticle] = {false, false, false, false};
        for (int c = 0; c < clusterCount; ++c) {
            const double weightedNorm = clusters[c].weightedNormal.norm();
            const Vec3 normal = weightedNorm > 0.0 ? Vec3(clusters[c].weightedNormal / weightedNorm)
                                                   : clusters[c].firstNormal;
            const WallFacet& facet = walls.facet(static_cast<std::size_t>(clusters[c].facet));
            const PairParameters& parameters = materials.particleWall(
                particles.material[i], facetWallMaterial_[static_cast<std::size_t>(clusters[c].facet)]);
            applyContact<Law, record>(particles, i, normal, clusters[c].overlap, parameters, facet.face, facet.patch,
                                      slots, slotTaken, newSlots[c], recorder, tangentialIncrementTime, elastic,
                                      maxRatio);
        }
        for (int k = 0; k < maxWallContactsPerParticle; ++k) {
            slots[k] = k < clusterCount ? newSlots[k] : WallContactSlot{};
        }
        contactCount_[i] = static_cast<std::uint8_t>(clusterCount);
    }
    elasticEnergy += elastic;
    maxOverlapRatio = maxRatio;
}

template <class Law, bool record, bool activeOnly>
void WallContacts::computeSmoothForces(ParticleStore& particles, const SubSteppedParticles& stepped,
                                       const MaterialPairTable& materials, ContactRecorder& recorder,
                                       double tangentialIncrementTime, double& elasticEnergy, double& maxOverlapRatio)
{
    static_assert(BendPipeSurface::maxWallPoints <= maxWallContactsPerParticle, "wall slots for every wall point");
    const BendPipeSurface& surface = *smooth_;
    double elastic = 0.0;
    double maxRatio = maxOverlapRatio;
    WallPoint wallPoints[BendPipeSurface::maxWallPoints];
    const std::size_t count = stepped.count<activeOnly>();
    for (std::size_t s = 0; s < count; ++s) {
        const std::size_t i = stepped.index<activeOnly>(s);
        WallContactSlot* slots = particles.wallSlots(i);
        if (candidateStart_[i] == candidateStart_[i + 1]) {
            for (int k = 0; k < maxWallContactsPerParticle; ++k) slots[k].active = false;
            continue;
        }
        const double radius = particles.radius[i];
        const int pointCount = surface.nearbyWallPoints(particles.position[i], radius, wallPoints);
        if (pointCount < 0) {
            penetrated_.push_back(i);
            for (int k = 0; k < maxWallContactsPerParticle; ++k) slots[k].active = false;
            continue;
        }
        WallContactSlot newSlots[maxWallContactsPerParticle];
        bool slotTaken[maxWallContactsPerParticle] = {false, false, false, false};
        const PairParameters& parameters = materials.particleWall(particles.material[i], smoothWallMaterial_);
        for (int c = 0; c < pointCount; ++c) {
            applyContact<Law, record>(particles, i, wallPoints[c].inwardNormal, radius - wallPoints[c].distance,
                                      parameters, -1, smoothPatch_, slots, slotTaken, newSlots[c], recorder,
                                      tangentialIncrementTime, elastic, maxRatio);
        }
        for (int k = 0; k < maxWallContactsPerParticle; ++k) {
            slots[k] = k < pointCount ? newSlots[k] : WallContactSlot{};
        }
        contactCount_[i] = static_cast<std::uint8_t>(pointCount);
    }
    elasticEnergy += elastic;
    maxOverlapRatio = maxRatio;
}

} // namespace dem
} // namespace pneuBend
