#pragma once
// Drag on a single sphere in a gas stream (Schiller-Naumann with the Newton plateau).
//
//   f = 1/2 C_D rho_g pi R^2 |u - v| (u - v)
//   Re = rho_g D |u - v| / mu_g,  D = 2 R
//   C_D = 24 / Re                          Re <= 0.5
//         24 (1 + 0.15 Re^0.687) / Re      0.5 < Re <= 1000
//         0.44                             Re > 1000
//
// (The two upper branches are continuous to 0.3 % at Re = 1000; the Stokes switch at
// Re = 0.5 jumps by 0.15 * 0.5^0.687 = 9 %, as the law is usually stated.)
//
// Header-only and plain C++11 (no Eigen, no C++17): the OpenFOAM adapter, compiled at
// wmake's -std=c++11, evaluates it per particle, and the unit tests check it directly.

#include <cmath>

namespace pneuBend {
namespace dem {
namespace drag {

/// Particle Reynolds number rho_g D |u - v| / mu_g (D = 2 radius).
inline double reynoldsNumber(double slipSpeed, double radius, double gasDensity, double gasViscosity)
{
    return gasDensity * 2.0 * radius * slipSpeed / gasViscosity;
}

/// Drag coefficient C_D(Re) of the law above; Re >= 0 (Re = 0 gives +infinity, which
/// callers never use: at zero slip the force is zero, see dragForce).
inline double dragCoefficient(double Re)
{
    if (Re <= 0.5) return 24.0 / Re;
    if (Re <= 1000.0) return 24.0 * (1.0 + 0.15 * std::pow(Re, 0.687)) / Re;
    return 0.44;
}

/// Drag coefficient times Re (finite at Re -> 0): C_D Re = 24 in the Stokes range.
inline double dragCoefficientTimesRe(double Re)
{
    if (Re <= 0.5) return 24.0;
    if (Re <= 1000.0) return 24.0 * (1.0 + 0.15 * std::pow(Re, 0.687));
    return 0.44 * Re;
}

/// Drag force [N] on a sphere of `radius` with velocity v in gas velocity u.
/// Written as f = 1/8 (C_D Re) pi mu_g D (u - v), which equals the form above and stays
/// finite (zero) at zero slip. Returns Re through `reynolds` if non-null.
inline void dragForce(const double u[3], const double v[3], double radius, double gasDensity,
                      double gasViscosity, double force[3], double* reynolds = nullptr)
{
    const double slip[3] = {u[0] - v[0], u[1] - v[1], u[2] - v[2]};
    const double slipSpeed = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
    const double Re = reynoldsNumber(slipSpeed, radius, gasDensity, gasViscosity);
    // 1/2 C_D rho pi R^2 |w| = 1/2 (C_D Re) mu / (2 R) pi R^2 = 1/4 (C_D Re) pi mu R
    const double coefficient = 0.25 * dragCoefficientTimesRe(Re) * 3.14159265358979323846 * gasViscosity * radius;
    for (int k = 0; k < 3; ++k) force[k] = coefficient * slip[k];
    if (reynolds) *reynolds = Re;
}

} // namespace drag
} // namespace dem
} // namespace pneuBend
