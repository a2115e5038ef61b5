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

/// Slip stiffness of the law, d ln|f| / d ln|u - v| = 1 + d ln(C_D Re) / d ln Re:
/// 1 in the Stokes range, 1 + 0.687 c/(1 + c) with c = 0.15 Re^0.687 (Schiller-Naumann),
/// 2 on the Newton plateau.  The drag's derivative with the slip is this factor times
/// f/|u - v|: the stiffness an explicit drag source has to resolve.
inline double dragStiffnessFactor(double Re)
{
    if (Re <= 0.5) return 1.0;
    if (Re <= 1000.0)
    {
        const double c = 0.15 * std::pow(Re, 0.687);
        return 1.0 + 0.687 * c / (1.0 + c);
    }
    return 2.0;
}

/// Drag force [N] on a sphere of `radius` with velocity v in gas velocity u.
/// Written as f = 1/8 (C_D Re) pi mu_g D (u - v), which equals the form above and stays
/// finite (zero) at zero slip. Returns Re through `reynolds` and f/|u - v| [kg/s] through
/// `coefficientOut` if non-null.
inline void dragForce(const double u[3], const double v[3], double radius, double gasDensity,
                      double gasViscosity, double force[3], double* reynolds = nullptr,
                      double* coefficientOut = nullptr)
{
    const double slip[3] = {u[0] - v[0], u[1] - v[1], u[2] - v[2]};
    const double slipSpeed = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
    const double Re = reynoldsNumber(slipSpeed, radius, gasDensity, gasViscosity);
    // 1/2 C_D rho pi R^2 |w| = 1/2 (C_D Re) mu / (2 R) pi R^2 = 1/4 (C_D Re) pi mu R
    const double coefficient = 0.25 * dragCoefficientTimesRe(Re) * 3.14159265358979323846 * gasViscosity * radius;
    for (int k = 0; k < 3; ++k) force[k] = coefficient * slip[k];
    if (reynolds) *reynolds = Re;
    if (coefficientOut) *coefficientOut = coefficient;
}

// ---------------------------------------------------------------------------
// Di Felice (1994) voidage correction (coupling voidFraction of the OpenFOAM adapter).
//
//   Re_p = alpha_c rho_g D |u - v| / mu_g      (superficial slip alpha_c (u - v))
//   f    = 1/2 C_D(Re_p) rho_g pi R^2 alpha_c^2 |u - v| (u - v) alpha_c^(-chi)
//   chi  = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2)
//
// i.e. the single-sphere drag of the superficial slip alpha_c (u - v) times alpha_c^(-chi),
// with C_D the Schiller-Naumann law above. alpha_c = 1 gives dragForce exactly (chi does not
// matter there). Di Felice, R. (1994) Int. J. Multiphase Flow 20, 153-159. The force is the
// drag WITHOUT the pressure-gradient (buoyancy-type) force, i.e. for the gas momentum form
// alpha_c (-grad p) + ... - sum(f)/V (set II / "model A" of Zhou et al. 2010).

/// Di Felice exponent chi(Re_p); Re_p -> 0 gives 3.7.
inline double diFeliceExponent(double Rep)
{
    if (!(Rep > 0.0)) return 3.7;
    const double a = 1.5 - std::log10(Rep);
    return 3.7 - 0.65 * std::exp(-0.5 * a * a);
}

/// Drag f/|u - v| [kg/s] of the Di Felice law: 1/4 (C_D Re_p) pi mu_g R alpha_c^(1 - chi).
/// (1/2 C_D rho pi R^2 alpha_c^2 |w| = 1/4 (C_D Re_p) pi mu R alpha_c, Re_p = alpha_c rho D |w|/mu.)
inline double diFeliceCoefficient(double Rep, double radius, double gasViscosity, double voidFraction)
{
    return 0.25 * dragCoefficientTimesRe(Rep) * 3.14159265358979323846 * gasViscosity * radius
           * std::pow(voidFraction, 1.0 - diFeliceExponent(Rep));
}

/// Slip stiffness of the Di Felice law, d ln|f| / d ln|u - v| at fixed voidFraction:
/// dragStiffnessFactor(Re_p) - ln(alpha_c) d chi / d ln Re_p, with
/// d chi / d ln Re_p = -0.65 a exp(-a^2/2) / ln 10, a = 1.5 - log10 Re_p.
inline double diFeliceStiffnessFactor(double Rep, double voidFraction)
{
    double factor = dragStiffnessFactor(Rep);
    if (Rep > 0.0)
    {
        const double a = 1.5 - std::log10(Rep);
        const double chiSlope = -0.65 * a * std::exp(-0.5 * a * a) / std::log(10.0);
        factor -= std::log(voidFraction) * chiSlope;
    }
    return factor;
}

/// Di Felice drag force [N] at gas volume fraction voidFraction in (0, 1]; returns Re_p
/// (superficial, as above) through `reynolds` if non-null.
inline void dragForceDiFelice(const double u[3], const double v[3], double radius, double gasDensity,
                              double gasViscosity, double voidFraction, double force[3],
                              double* reynolds = nullptr)
{
    const double slip[3] = {u[0] - v[0], u[1] - v[1], u[2] - v[2]};
    const double slipSpeed = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
    const double Rep = reynoldsNumber(voidFraction * slipSpeed, radius, gasDensity, gasViscosity);
    const double coefficient = diFeliceCoefficient(Rep, radius, gasViscosity, voidFraction);
    for (int k = 0; k < 3; ++k) force[k] = coefficient * slip[k];
    if (reynolds) *reynolds = Rep;
}

} // namespace drag
} // namespace dem
} // namespace pneuBend
