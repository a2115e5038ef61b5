#pragma once
// PairContacts: the particle-particle contacts over the neighbour list's pairs.
//
// Per pair (i, j) and step: distance d = |x_i - x_j| < r_i + r_j is a contact with the
// normal n = (x_i - x_j)/d (from j to i), the overlap r_i + r_j - d, the levers
// r - overlap/2 to the contact point, the relative velocity of the contact point
// v_i - v_j - (l_i w_i + l_j w_j) x n, R* = r_i r_j/(r_i + r_j), m* = m_i m_j/(m_i + m_j).
// The pair's tangential spring (NeighbourList's ParticlePair) starts at zero at an onset
// and is rotated into the current tangent plane after; a pair that separates forgets
// it. The force of the contact law (ContactLaw.hpp) acts on i, its opposite on j; the
// torques of the tangential force act through the levers. Each contact is recorded by
// the ContactRecorder (contact point x_i - l_i n).
// Off (ContactModelSettings::particleParticleContacts false) the particles pass through
// each other.
// Decomposed runs (DomainExchange.hpp): a pair of an owned particle i and a ghost j (index
// >= ownedCount; the list holds no ghost-ghost pair) is computed by both processes, each
// for its own particle (the force on the ghost is discarded). So that sums over the
// processes equal a serial run, its Hertz energy counts half on each side and it is
// recorded only where the owned member has the smaller id.

#include "pneuBendDEM/ContactLaw.hpp"
#include "pneuBendDEM/ContactRecorder.hpp"
#include "pneuBendDEM/MaterialPairTable.hpp"
#include "pneuBendDEM/NeighbourList.hpp"
#include "pneuBendDEM/ParticleStore.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pneuBend {
namespace dem {

class PairContacts {
public:
    explicit PairContacts(const ContactModelSettings& settings);

    /// Sets `inContact` of the owned members (index < ownedCount) of every pair in contact.
    static void markParticlesInContact(const NeighbourList& neighbours, std::size_t ownedCount,
                                       std::vector<std::uint8_t>& inContact);

    /// Forces of all pairs in contact (added to contactForce, contactTorque,
    /// rollingTorqueMagnitude), the Hertz energy added to `elasticEnergy` and the largest
    /// overlap / smaller radius into `maxOverlapRatio`; recorded when `record`.
    /// Law: a ContactLaw (ContactLaw.hpp).
    template <class Law, bool record>
    void computeForces(ParticleStore& particles, NeighbourList& neighbours, const MaterialPairTable& materials,
                       ContactRecorder& recorder, double tangentialIncrementTime, double& elasticEnergy,
                       double& maxOverlapRatio) const;

private:
    bool enabled_;
    bool clipNormalForce_;
};

template <class Law, bool record>
void PairContacts::computeForces(ParticleStore& particles, NeighbourList& neighbours,
                                 const MaterialPairTable& materials, ContactRecorder& recorder,
                                 double tangentialIncrementTime, double& elasticEnergy, double& maxOverlapRatio) const
{
    if (!enabled_) return;
    const bool clip = clipNormalForce_;
    auto& x = particles.position;
    auto& v = particles.velocity;
    auto& w = particles.angularVelocity;
    auto& r = particles.radius;
    auto& m = particles.mass;
    auto& force = particles.contactForce;
    auto& torque = particles.contactTorque;
    auto& rollingTorque = particles.rollingTorqueMagnitude;
    const std::size_t ownedCount = particles.ownedCount();
    double elastic = 0.0;
    double maxRatio = maxOverlapRatio;
    for (ParticlePair& pair : neighbours.pairs()) {
        const std::size_t i = pair.first;
        const std::size_t j = pair.second;
        const Vec3 separation = x[i] - x[j];
        const double distanceSquared = separation.squaredNorm();
        const double radiusSum = r[i] + r[j];
        if (distanceSquared >= radiusSum * radiusSum) {
            if (pair.inContact) {
                pair.inContact = false;
                pair.tangentialDisplacement.setZero();
            }
            continue;
        }
        const double distance = std::sqrt(distanceSquared);
        const Vec3 normal = separation / distance;  // from j to i
        const double overlap = radiusSum - distance;
        const double leverI = r[i] - 0.5 * overlap;
        const double leverJ = r[j] - 0.5 * overlap;
        const Vec3 relativeVelocity = v[i] - v[j] - (leverI * w[i] + leverJ * w[j]).cross(normal);
        const double normalVelocity = relativeVelocity.dot(normal);
        const Vec3 tangentialVelocity = relativeVelocity - normalVelocity * normal;
        const bool onset = !pair.inContact;
        if (onset) {
            pair.inContact = true;
            pair.tangentialDisplacement.setZero();
        } else {
            Law::Tangential::rotateIntoTangentPlane(pair.tangentialDisplacement, normal);
        }
        const PairParameters& parameters = materials.particleParticle(particles.material[i], particles.material[j]);
        const double effectiveRadius = r[i] * r[j] / radiusSum;
        const double effectiveMass = m[i] * m[j] / (m[i] + m[j]);
        const double predictedNormalVelocity =
            normalVelocity + (particles.kickVelocityChange[i] - particles.kickVelocityChange[j]).dot(normal);
        const ContactForce contact =
            Law::evaluate(parameters, effectiveRadius, effectiveMass, overlap, normalVelocity, predictedNormalVelocity,
                          tangentialVelocity, pair.tangentialDisplacement, tangentialIncrementTime, clip);
        const Vec3 totalForce = contact.normalForce * normal + contact.tangentialForce;
        force[i] += totalForce;
        force[j] -= totalForce;
        const Vec3 normalCrossTangential = normal.cross(contact.tangentialForce);
        torque[i] -= leverI * normalCrossTangential;
        torque[j] -= leverJ * normalCrossTangential;
        if constexpr (Law::Rolling::addsTorque) {
            const double rollingForce = Law::Rolling::torquePerLever(parameters, contact.normalForce);
            rollingTorque[i] += rollingForce * leverI;
            rollingTorque[j] += rollingForce * leverJ;
        }
        const bool withGhost = j >= ownedCount;
        elastic += (withGhost ? 0.2 : 0.4) * contact.elasticNormalForce * overlap;
        maxRatio = std::max(maxRatio, overlap / std::min(r[i], r[j]));
        if constexpr (record) {
            if (!withGhost || particles.id[i] < particles.id[j]) {
                recorder.recordContact<false>(x[i] - leverI * normal, normal, -1, particles.id[i], particles.id[j],
                                              contact.normalForce, contact.tangentialForce, normalVelocity, onset);
            }
        }
    }
    elasticEnergy += elastic;
    maxOverlapRatio = maxRatio;
}

} // namespace dem
} // namespace pneuBend
