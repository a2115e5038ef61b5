#pragma once
// Closed-form relations of the Hertz-Mindlin contact model and of Hertz impact theory.
//
// Sources: K.L. Johnson, Contact Mechanics (1985), ch. 4 and 11 (Hertz impact);
// EDEM 2.x Theory Reference Guide, "Hertz-Mindlin (no slip)" (effective moduli,
// stiffnesses, damping with beta); Y. Tsuji et al., Powder Technol. 71 (1992) 239
// (non-linear damping); Rayleigh time as in Y. Li, Y. Xu, C. Thornton,
// Powder Technol. 160 (2005) 219.

#include <cmath>

namespace pneuBend {
namespace dem {
namespace formulas {

/// Young's modulus from shear modulus and Poisson ratio: E = 2 G (1 + nu).
inline double youngsModulus(double shearModulus, double poissonRatio)
{
    return 2.0 * shearModulus * (1.0 + poissonRatio);
}

/// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j (Johnson eq. 4.22).
inline double effectiveYoungsModulus(double youngsI, double poissonI, double youngsJ, double poissonJ)
{
    return 1.0 / ((1.0 - poissonI * poissonI) / youngsI + (1.0 - poissonJ * poissonJ) / youngsJ);
}

/// 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j (Mindlin; EDEM theory guide).
inline double effectiveShearModulus(double shearI, double poissonI, double shearJ, double poissonJ)
{
    return 1.0 / ((2.0 - poissonI) / shearI + (2.0 - poissonJ) / shearJ);
}

/// 1/x* = 1/x_i + 1/x_j; a wall passes xJ = infinity.
inline double effectiveValue(double valueI, double valueJ)
{
    return 1.0 / (1.0 / valueI + 1.0 / valueJ);
}

/// beta = ln e / sqrt(ln^2 e + pi^2); beta <= 0, beta = 0 for e = 1 (EDEM theory guide).
inline double dampingBeta(double restitution)
{
    const double logE = std::log(restitution);
    return logE / std::sqrt(logE * logE + 3.14159265358979323846 * 3.14159265358979323846);
}

/// Damping factor -2 sqrt(5/6) beta >= 0; the damping force is -factor * sqrt(S m*) * v_rel.
inline double dampingFactor(double restitution)
{
    return -2.0 * std::sqrt(5.0 / 6.0) * dampingBeta(restitution);
}

/// Rayleigh time T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) (Li, Xu, Thornton 2005).
inline double rayleighTime(double radius, double density, double shearModulus, double poissonRatio)
{
    return 3.14159265358979323846 * radius * std::sqrt(density / shearModulus) /
           (0.1631 * poissonRatio + 0.8766);
}

/// Hertz elastic contact duration at impact speed v:
/// t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) (Johnson eq. 11.24; = 2.94 delta_max / v).
inline double hertzContactTime(double effectiveMass, double effectiveRadius, double effectiveYoungs,
                               double impactSpeed)
{
    return 2.868 * std::pow(effectiveMass * effectiveMass /
                                (effectiveRadius * effectiveYoungs * effectiveYoungs * impactSpeed),
                            0.2);
}

/// Hertz peak overlap delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (Johnson eq. 11.23).
inline double hertzPeakOverlap(double effectiveMass, double effectiveRadius, double effectiveYoungs,
                               double impactSpeed)
{
    return std::pow(15.0 * effectiveMass * impactSpeed * impactSpeed /
                        (16.0 * effectiveYoungs * std::sqrt(effectiveRadius)),
                    0.4);
}

/// Hertz normal force F = (4/3) E* sqrt(R*) delta^(3/2) (Johnson eq. 4.23).
inline double hertzForce(double effectiveRadius, double effectiveYoungs, double overlap)
{
    return 4.0 / 3.0 * effectiveYoungs * std::sqrt(effectiveRadius) * overlap * std::sqrt(overlap);
}

/// Static Hertz overlap under a load F: delta = (3 F / (4 E* sqrt(R*)))^(2/3).
inline double hertzStaticOverlap(double load, double effectiveRadius, double effectiveYoungs)
{
    return std::pow(3.0 * load / (4.0 * effectiveYoungs * std::sqrt(effectiveRadius)), 2.0 / 3.0);
}

/// Elastic energy stored in a Hertz contact: (8/15) E* sqrt(R*) delta^(5/2).
inline double hertzElasticEnergy(double effectiveRadius, double effectiveYoungs, double overlap)
{
    return 8.0 / 15.0 * effectiveYoungs * std::sqrt(effectiveRadius) * overlap * overlap *
           std::sqrt(overlap);
}

/// Mass of a sphere.
inline double sphereMass(double radius, double density)
{
    return 4.0 / 3.0 * 3.14159265358979323846 * radius * radius * radius * density;
}

} // namespace formulas
} // namespace dem
} // namespace pneuBend
