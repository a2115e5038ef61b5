#pragma once
// BendHalves: which half of the bend a point lies in, by its bend angle
//
//   theta = atan2(a, b) [deg],  a = x - xc,  b = yc - y,  (xc, yc) = (0, R) the centre of
//   curvature of the bend in the plane z = 0 (bendGeometryDict's convention):
//   -1 for theta < 0 (the horizontal pipe) or theta > 90 (the riser), 0 for the lower half
//   0 <= theta < 45, 1 for the upper half 45 <= theta <= 90.
//
// The run analysis classifies every recorded contact so at every DEM sub-step. The clear
// cases need no angle: a < 0 or b < 0 beyond 1e-9 of the other coordinate puts theta outside
// [0, 90] by more than 5e-8 deg, and a, b > 0 with a below or above b by more than 1e-9 of
// b puts it on one side of 45 deg by as much; the angle's round-off (a few 1e-14 deg) cannot
// reach those bounds, so the answer is the formula's, bit for bit. Points nearer a bound
// than that take the formula itself. (Tested: BendHalvesTest.cpp, against the formula.)

#include "pneuBendDEM/Types.hpp"

#include <cmath>

namespace pneuBend {
namespace dem {

/// The formula: -1 outside the bend, 0 the lower half, 1 the upper half.
inline int bendHalfByAngle(double a, double b)
{
    const double theta = std::atan2(a, b) * 180.0 / pi;
    if (theta < 0 || theta > 90) return -1;
    return theta < 45 ? 0 : 1;
}

/// bendHalfByAngle(a, b), the clear cases without the angle.
inline int bendHalf(double a, double b)
{
    constexpr double clear = 1e-9;
    if (a < -clear * std::abs(b) || b < -clear * std::abs(a)) return -1;
    if (a > 0 && b > clear * a) {
        if (a < (1 - clear) * b) return 0;
        if (a > (1 + clear) * b) return 1;
    }
    return bendHalfByAngle(a, b);
}

} // namespace dem
} // namespace pneuBend
