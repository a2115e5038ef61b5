#pragma once
// The Hertz-Mindlin contact force of one contact (inline; used by the force loops).
//
// Formulas (EDEM Theory Reference Guide, "Hertz-Mindlin (no slip)"; Tsuji et al. 1992):
//   Sn = 2 E* sqrt(R* dn),  St = 8 G* sqrt(R* dn)
//   Fn = (4/3) E* sqrt(R*) dn^(3/2) - 2 sqrt(5/6) beta sqrt(Sn m*) vn
//   Ft = -St dt               - 2 sqrt(5/6) beta sqrt(St m*) vt,  |Ft| <= mu_s |Fn|
// with beta = ln e / sqrt(ln^2 e + pi^2) <= 0, so -2 sqrt(5/6) beta >= 0 (dampingFactor)
// and the damping opposes the relative velocity. vn = v_rel . n with n pointing from
// the partner to the particle (vn < 0 approaching).
// Tangential history dt: rotated into the current tangent plane (magnitude kept), then
// incremented by vt * dt. When sliding, Ft is scaled to mu_s |Fn| and the stored dt is
// reset to -Ft/St so that spring and force stay consistent (the damping part is dropped
// while sliding).

#include "pneuBendDEM/MaterialPairTable.hpp"
#include "pneuBendDEM/Types.hpp"

#include <cmath>

namespace pneuBend {
namespace dem {

/// Result of one contact evaluation.
struct ContactForce {
    double normalForce = 0.0;     ///< Fn (signed along n; >= 0 if clipped)
    double elasticNormalForce = 0.0;  ///< (4/3) E* sqrt(R*) dn^1.5
    Vec3 tangentialForce = Vec3::Zero();  ///< on the particle, in the tangent plane
    bool sliding = false;
};

/// Rotates the stored tangential displacement into the plane normal to `normal`,
/// keeping its magnitude (the contact frame turns with the contact).
inline void rotateIntoTangentPlane(Vec3& tangentialDisplacement, const Vec3& normal)
{
    const double magnitudeSquared = tangentialDisplacement.squaredNorm();
    if (magnitudeSquared == 0.0) {
        return;
    }
    tangentialDisplacement -= tangentialDisplacement.dot(normal) * normal;
    const double projectedSquared = tangentialDisplacement.squaredNorm();
    if (projectedSquared > 0.0) {
        tangentialDisplacement *= std::sqrt(magnitudeSquared / projectedSquared);
    }
}

/// Evaluates the Hertz-Mindlin contact. `tangentialDisplacement` is the contact's history
/// (already rotated into the tangent plane of `normal`); it is incremented by
/// `tangentialVelocity * tangentialIncrementTime` and updated on sliding.
inline ContactForce hertzMindlinForce(const PairParameters& pair, double effectiveRadius,
                                      double effectiveMass, double normalOverlap, double normalVelocity,
                                      const Vec3& tangentialVelocity, Vec3& tangentialDisplacement,
                                      double tangentialIncrementTime, bool clipNormalForce)
{
    ContactForce result;
    const double sqrtRadiusOverlap = std::sqrt(effectiveRadius * normalOverlap);
    const double normalStiffness = 2.0 * pair.effectiveYoungsModulus * sqrtRadiusOverlap;
    const double sqrtNormalStiffnessMass = std::sqrt(normalStiffness * effectiveMass);
    result.elasticNormalForce = 2.0 / 3.0 * normalStiffness * normalOverlap;  // = 4/3 E* sqrt(R*) d^1.5
    double normalForce = result.elasticNormalForce - pair.dampingFactor * sqrtNormalStiffnessMass * normalVelocity;
    if (clipNormalForce && normalForce < 0.0) {
        normalForce = 0.0;
    }
    result.normalForce = normalForce;

    const double tangentialStiffness = 8.0 * pair.effectiveShearModulus * sqrtRadiusOverlap;
    tangentialDisplacement += tangentialIncrementTime * tangentialVelocity;
    Vec3 tangentialForce = -tangentialStiffness * tangentialDisplacement -
                           (pair.dampingFactor * pair.tangentialStiffnessRatioSqrt * sqrtNormalStiffnessMass) *
                               tangentialVelocity;
    const double coulombLimit = pair.slidingFriction * std::abs(normalForce);
    const double tangentialSquared = tangentialForce.squaredNorm();
    if (tangentialSquared > coulombLimit * coulombLimit) {
        result.sliding = true;
        if (tangentialSquared > 0.0) {
            tangentialForce *= coulombLimit / std::sqrt(tangentialSquared);
        }
        if (tangentialStiffness > 0.0) {
            tangentialDisplacement = -tangentialForce / tangentialStiffness;
        } else {
            tangentialDisplacement.setZero();
        }
    }
    result.tangentialForce = tangentialForce;
    return result;
}

} // namespace dem
} // namespace pneuBend
