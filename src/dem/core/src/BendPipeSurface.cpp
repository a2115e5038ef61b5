#include "pneuBendDEM/BendPipeSurface.hpp"

#include <algorithm>
#include <cmath>

namespace pneuBend {
namespace dem {

void BendPipeGeometry::validate() const
{
    requirePositive("bendPipe.pipeRadius", pipeRadius);
    if (!(bendRadius == 0.0 || bendRadius > pipeRadius) || !std::isfinite(bendRadius)) {
        throw InvalidParameter("bendPipe.bendRadius", bendRadius,
                               "0 (mitre) or (pipeRadius, inf) = (" + std::to_string(pipeRadius) + ", inf)");
    }
    requirePositive("bendPipe.inletLength", inletLength);
    requirePositive("bendPipe.outletLength", outletLength);
}

BendPipeSurface::BendPipeSurface(const BendPipeGeometry& geometry) : geometry_(geometry)
{
    geometry_.validate();
    const double r = geometry_.pipeRadius;
    const double R = geometry_.bendRadius;
    lower_ = Vec3(-geometry_.inletLength, -r, -r);
    upper_ = Vec3(R + r, R + geometry_.outletLength, r);
}

bool BendPipeSurface::bendWallPoint(const Vec3& x, WallPoint& wall) const
{
    const double r = geometry_.pipeRadius;
    double offset[3];
    if (!centreLineOffset(x, offset)) {
        wall.distance = r - geometry_.bendRadius;
        return false;
    }
    const double rho = std::sqrt(squaredLength(offset));
    wall.distance = r - rho;
    if (!(rho < r)) return false;
    fillWallPoint(x, offset, rho, wall);
    return true;
}

Vec3 BendPipeSurface::nearestEdgePoint(const Vec3& x) const
{
    // Edge e(p) = (-r cos p, r cos p, r sin p). |x - e|^2 has the derivative -2 r g(p) with
    // g = r cos p sin p - b sin p + z cos p, b = y - x; Newton on g from the angle that
    // minimises the distance when r -> 0.
    const double r = geometry_.pipeRadius;
    const double b = x.y() - x.x();
    const double z = x.z();
    double angle = std::atan2(z, b);
    for (int iteration = 0; iteration < 30; ++iteration) {
        const double c = std::cos(angle), s = std::sin(angle);
        const double g = r * c * s - b * s + z * c;
        const double slope = r * (c * c - s * s) - b * c - z * s;  // g'; the distance's curvature is -2 r g'
        double change = slope < 0.0 ? -g / slope : (g > 0.0 ? 0.1 : -0.1);  // downhill when not convex
        change = std::max(-0.5, std::min(0.5, change));
        angle += change;
        if (std::abs(change) < 1e-13) break;
    }
    return Vec3(-r * std::cos(angle), r * std::cos(angle), r * std::sin(angle));
}

int BendPipeSurface::mitreWallPoints(const Vec3& x, double reach, WallPoint* out) const
{
    const double r = geometry_.pipeRadius;
    const double rhoHorizontal = std::hypot(x.y(), x.z());
    const double rhoVertical = std::hypot(x.x(), x.z());
    const bool horizontalSide = x.x() + x.y() <= 0.0;
    if (!((horizontalSide ? rhoHorizontal : rhoVertical) < r)) return -1;
    int count = 0;
    bool anyValid = false;
    auto consider = [&](const WallPoint& wall) {
        if (wall.distance < reach) out[count++] = wall;
    };
    // Horizontal half: radial projection (x, r y/rho, r z/rho), valid on x + y <= 0
    if (rhoHorizontal > 1e-12 * r && x.x() + r * x.y() / rhoHorizontal <= 0.0) {
        anyValid = true;
        const double distance = r - rhoHorizontal;
        if (distance >= 0.0) {
            const Vec3 normal(0.0, -x.y() / rhoHorizontal, -x.z() / rhoHorizontal);
            consider({x - distance * normal, normal, distance});
        }
    }
    // Vertical half: (r x/rho, y, r z/rho), valid on x + y >= 0
    if (rhoVertical > 1e-12 * r && r * x.x() / rhoVertical + x.y() >= 0.0) {
        anyValid = true;
        const double distance = r - rhoVertical;
        if (distance >= 0.0) {
            const Vec3 normal(-x.x() / rhoVertical, 0.0, -x.z() / rhoVertical);
            consider({x - distance * normal, normal, distance});
        }
    }
    if (!anyValid) {  // past the convex ridge: the cut edge
        const Vec3 edge = nearestEdgePoint(x);
        const Vec3 offset = x - edge;
        const double distance = offset.norm();
        const Vec3 normal = distance > 1e-12 * r ? Vec3(offset / distance) : Vec3(Vec3(1.0, -1.0, 0.0).normalized());
        consider({edge, normal, distance});
    }
    if (count == 2 && out[1].distance < out[0].distance) std::swap(out[0], out[1]);
    return count;
}

double BendPipeSurface::distanceToWall(const Vec3& x) const
{
    if (isMitre()) {
        WallPoint points[maxWallPoints];
        const int count = mitreWallPoints(x, infinity, points);
        if (count < 0) {
            const double r = geometry_.pipeRadius;
            return r - (x.x() + x.y() <= 0.0 ? std::hypot(x.y(), x.z()) : std::hypot(x.x(), x.z()));
        }
        return count > 0 ? points[0].distance : 0.0;
    }
    WallPoint wall;
    bendWallPoint(x, wall);
    return wall.distance;
}

} // namespace dem
} // namespace pneuBend
