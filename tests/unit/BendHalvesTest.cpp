// bendHalf (BendHalves.hpp), the run analysis' bend-half classifier of every recorded
// contact, against its formula (the bend angle by atan2, bendHalfByAngle): the clear cases it
// answers without the angle must give the formula's answer at random points over the whole
// pipe and at points on and next to the bounds theta = 0, 45 and 90 deg, and both must give
// the halves of points placed at known angles.

#include "pneuBendDEM/BendHalves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using pneuBend::dem::bendHalf;
using pneuBend::dem::bendHalfByAngle;
using pneuBend::dem::pi;

TEST(BendHalves, PointsAtKnownAnglesFallInTheirHalves)
{
    // a = rho sin(theta), b = rho cos(theta) at rho = 1 mm .. 1 m
    for (const double rho : {1e-3, 0.05, 1.0}) {
        for (const double degrees : {-170.0, -90.0, -1.0, -1e-6}) {
            const double t = degrees * pi / 180.0;
            EXPECT_EQ(bendHalf(rho * std::sin(t), rho * std::cos(t)), -1) << degrees << " deg";
        }
        for (const double degrees : {1e-6, 1.0, 30.0, 44.999}) {
            const double t = degrees * pi / 180.0;
            EXPECT_EQ(bendHalf(rho * std::sin(t), rho * std::cos(t)), 0) << degrees << " deg";
        }
        for (const double degrees : {45.001, 60.0, 89.0, 89.99999}) {
            const double t = degrees * pi / 180.0;
            EXPECT_EQ(bendHalf(rho * std::sin(t), rho * std::cos(t)), 1) << degrees << " deg";
        }
        for (const double degrees : {90.00001, 91.0, 135.0, 180.0}) {
            const double t = degrees * pi / 180.0;
            EXPECT_EQ(bendHalf(rho * std::sin(t), rho * std::cos(t)), -1) << degrees << " deg";
        }
    }
}

TEST(BendHalves, AgreesWithTheAngleOverThePipe)
{
    // Base case A's pipe around the centre of curvature (0, R = 0.05 m): the horizontal pipe
    // (a < 0), the bend and the riser (b < 0), and a thin band about the 45 deg diagonal
    std::mt19937_64 random(20261224);
    std::uniform_real_distribution<double> along(-0.6, 0.1), across(-1.1, 0.1), near(-1e-8, 1e-8);
    int mismatches = 0;
    for (int k = 0; k < 1000000; ++k) {
        const double a = along(random), b = -across(random);
        mismatches += bendHalf(a, b) != bendHalfByAngle(a, b);
        const double onDiagonal = std::abs(a) * (1.0 + near(random));
        mismatches += bendHalf(std::abs(a), onDiagonal) != bendHalfByAngle(std::abs(a), onDiagonal);
    }
    EXPECT_EQ(mismatches, 0);
}

TEST(BendHalves, AgreesWithTheAngleOnAndNextToTheBounds)
{
    const double eps = std::numeric_limits<double>::epsilon();
    const double tiny = std::numeric_limits<double>::denorm_min();
    int mismatches = 0, cases = 0;
    auto check = [&](double a, double b) {
        ++cases;
        if (bendHalf(a, b) != bendHalfByAngle(a, b)) {
            ++mismatches;
            ADD_FAILURE() << "a = " << a << ", b = " << b << ": " << bendHalf(a, b) << " against the angle's "
                          << bendHalfByAngle(a, b);
        }
    };
    for (const double s : {1e-300, 1e-6, 0.025, 1.0, 1e6}) {
        for (const double f : {0.0, tiny, eps, 1e-12, 1e-9 * (1 - 4 * eps), 1e-9, 1e-9 * (1 + 4 * eps), 1e-6}) {
            for (const double sign : {1.0, -1.0}) {
                check(sign * f * s, s);        // theta = 0
                check(s, sign * f * s);        // theta = 90
                check(sign * f * s, -s);       // theta = 180
                check(s * (1 + sign * f), s);  // theta = 45
                check(s, s * (1 + sign * f));
            }
        }
        check(0.0, -0.0);
        check(-0.0, s);
        check(-0.0, -s);
        check(0.0, 0.0);
    }
    EXPECT_EQ(mismatches, 0) << cases << " points";
}
