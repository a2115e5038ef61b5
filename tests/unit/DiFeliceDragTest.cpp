// The Di Felice (1994) voidage-corrected drag of pneuBendDEM/DragLaw.hpp (coupling
// voidFraction): the exponent chi at its known values, the alpha_c = 1 limit, a value
// computed by hand, and the Stokes limit against the Carman-Kozeny-type form it implies.

#include "pneuBendDEM/DragLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace drag = pneuBend::dem::drag;

namespace {
constexpr double rhoGas = 1.225;   // [kg/m^3]
constexpr double muGas = 1.8e-5;   // [Pa s]
constexpr double pi = 3.14159265358979323846;
}

// chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2): minimum 3.05 at Re = 10^1.5, -> 3.7 for
// Re -> 0 and Re -> infinity (to 1e-12: exact formula evaluations).
TEST(DiFeliceDrag, Exponent)
{
    EXPECT_NEAR(drag::diFeliceExponent(std::pow(10.0, 1.5)), 3.05, 1e-12);
    EXPECT_DOUBLE_EQ(drag::diFeliceExponent(0.0), 3.7);
    EXPECT_NEAR(drag::diFeliceExponent(1e-8), 3.7, 1e-12);
    EXPECT_NEAR(drag::diFeliceExponent(1e12), 3.7, 1e-12);
    EXPECT_NEAR(drag::diFeliceExponent(1.0), 3.7 - 0.65 * std::exp(-1.125), 1e-12);
}

// alpha_c = 1: identical to the single-sphere law (same operations up to pow(1, x) = 1).
TEST(DiFeliceDrag, SingleSphereLimit)
{
    const double u[3] = {3.0, -1.0, 0.5}, v[3] = {0.2, 0.1, -0.3};
    double f0[3], f1[3], Re0 = 0, Re1 = 0;
    drag::dragForce(u, v, 1.4e-3, rhoGas, muGas, f0, &Re0);
    drag::dragForceDiFelice(u, v, 1.4e-3, rhoGas, muGas, 1.0, f1, &Re1);
    EXPECT_DOUBLE_EQ(Re0, Re1);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f1[k], f0[k], 1e-14 * std::abs(f0[0]));
}

// A hand value: R = 1 mm, slip 1 m/s along x, alpha_c = 0.5:
// Re_p = 0.5*1.225*2e-3*1/1.8e-5 = 68.06; C_D = 24(1 + 0.15 Re^0.687)/Re;
// f = 1/2 C_D rho pi R^2 (0.5*1)^2 * 0.5^(-chi). Round-off tolerance 1e-12 relative.
TEST(DiFeliceDrag, HandValue)
{
    const double R = 1e-3, a = 0.5;
    const double u[3] = {1.0, 0, 0}, v[3] = {0, 0, 0};
    double f[3], Re = 0;
    drag::dragForceDiFelice(u, v, R, rhoGas, muGas, a, f, &Re);
    const double Rep = a * rhoGas * 2 * R / muGas;
    EXPECT_NEAR(Re, Rep, 1e-12 * Rep);
    const double CD = 24.0 * (1.0 + 0.15 * std::pow(Rep, 0.687)) / Rep;
    const double lg = std::log10(Rep);
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * (1.5 - lg) * (1.5 - lg));
    const double expected = 0.5 * CD * rhoGas * pi * R * R * a * a * std::pow(a, -chi);
    EXPECT_NEAR(f[0], expected, 1e-12 * expected);
    EXPECT_EQ(f[1], 0.0);
    EXPECT_EQ(f[2], 0.0);
}

// Stokes limit (Re_p < 0.5, chi = 3.7 to 1e-3 at Re_p = 1e-4): f = 3 pi mu D alpha_c^(-2.7) w,
// so the force per bed volume (1 - alpha_c) f /(pi D^3/6) is 18 mu (1 - alpha_c) U alpha_c^(-3.7)/D^2
// with U = alpha_c w the superficial velocity. Tolerance 2e-3: chi differs from 3.7 by
// 0.65 exp(-(1.5+4)^2/2) ~ 1e-7 at Re_p = 1e-4; the rest is round-off.
TEST(DiFeliceDrag, StokesLimit)
{
    const double R = 50e-6, a = 0.4, w = 1e-4;
    const double u[3] = {w, 0, 0}, v[3] = {0, 0, 0};
    double f[3], Re = 0;
    drag::dragForceDiFelice(u, v, R, rhoGas, muGas, a, f, &Re);
    ASSERT_LT(Re, 0.5);
    const double expected = 3.0 * pi * muGas * 2 * R * std::pow(a, -2.7) * w;
    EXPECT_NEAR(f[0], expected, 2e-3 * expected);
}

// The slip stiffness of the Di Felice law at fixed alpha_c (chi varies with Re_p) against a
// central difference of the force (relative step 1e-5), over the branches and alpha_c
// 0.4 ... 1; at alpha_c = 1 it is the single-sphere factor.  Tolerance 1e-7.
TEST(DiFeliceDrag, SlipStiffnessFactor)
{
    const double radius = 1.0e-3;
    const double v[3] = {0.0, 0.0, 0.0};
    for (const double alpha : {0.4, 0.6, 0.9, 1.0})
    {
        for (const double Rep : {0.2, 2.0, 31.6, 150.0, 900.0, 3000.0})
        {
            const double w = Rep * muGas / (alpha * rhoGas * 2.0 * radius);
            const double h = 1e-5;
            const double up[3] = {w * (1.0 + h), 0.0, 0.0}, um[3] = {w * (1.0 - h), 0.0, 0.0};
            double fp[3], fm[3];
            drag::dragForceDiFelice(up, v, radius, rhoGas, muGas, alpha, fp);
            drag::dragForceDiFelice(um, v, radius, rhoGas, muGas, alpha, fm);
            const double slope =
                (std::log(fp[0]) - std::log(fm[0])) / (std::log1p(h) - std::log1p(-h));
            EXPECT_NEAR(drag::diFeliceStiffnessFactor(Rep, alpha), slope, 1e-7)
                << "alpha_c = " << alpha << ", Re_p = " << Rep;
        }
    }
    EXPECT_DOUBLE_EQ(drag::diFeliceStiffnessFactor(150.0, 1.0), drag::dragStiffnessFactor(150.0));
}
