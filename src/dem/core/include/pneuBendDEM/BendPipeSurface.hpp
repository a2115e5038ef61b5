#pragma once
// BendPipeSurface: the exact wall of the bend pipe family (system/bendGeometryDict's
// convention, applications/utilities/pneuBendMesh/bendGeometry.py), a contact surface that
// does not depend on the CFD mesh.
//
//   R > 0: horizontal cylinder y^2 + z^2 = r^2 (axis y = z = 0) for bend angles
//          theta = atan2(x, R - y) < 0, the torus section around the centre line
//          (R sin t, R - R cos t, 0) for 0 <= theta <= 90 deg, the vertical cylinder
//          (x - R)^2 + z^2 = r^2 for theta > 90 deg. The pieces meet tangentially, so the
//          wall point of a centre inside the pipe is the radial projection from the nearest
//          centre-line point: one smooth contact, distance r - rho (rho = distance of the
//          centre from the centre line).
//   R = 0: the mitre: the horizontal cylinder on the side x + y <= 0 of the mitre plane,
//          the vertical cylinder x^2 + z^2 = r^2 on x + y >= 0. A half-cylinder's radial
//          projection is its wall point when it lies on the half's side of the plane
//          (a "valid" projection). The cut edge (the ellipse (-r cos p, r cos p, r sin p))
//          belongs to both halves, so:
//            - both projections valid (the concave outer half of the cut): up to two
//              contacts, one per cylinder (a corner);
//            - one valid: that one (the other half's nearest point is on the edge, no
//              nearer than the valid one);
//            - none valid (past the convex inner ridge): one contact with the edge, its
//              nearest point found by Newton's method on the edge angle.
//   The straight cylinders continue beyond the inlet and outlet planes (a particle there is
//   removed by the outlet or the wall box, lowerCorner()/upperCorner(), not lost).
//
// Usage: BendPipeSurface wall({r, R, Lh, Lv}); wall.nearbyWallPoints(x, reach, points)
// gives the wall points within `reach` of x (-1: x is behind the wall, outside the fluid);
// wall.distanceToWall(x) the distance to the nearest wall point (negative behind the wall).
// No virtual calls, no allocation: the contact loop calls it per particle.

#include "pneuBendDEM/Types.hpp"

#include <cmath>

namespace pneuBend {
namespace dem {

/// The pipe of system/bendGeometryDict in metres: r = D/2, R = RbyD D, Lh = LhByD D, Lv = LvByD D.
struct BendPipeGeometry {
    double pipeRadius = 0.025;   ///< r > 0
    double bendRadius = 0.05;    ///< R: 0 (mitre) or > r
    double inletLength = 0.5;    ///< Lh > 0: inlet plane x = -Lh
    double outletLength = 1.0;   ///< Lv > 0: outlet plane y = R + Lv

    /// Throws InvalidParameter naming the entry and its allowed range.
    void validate() const;
};

/// A wall point near a particle centre.
struct WallPoint {
    Vec3 point;         ///< the wall point nearest the centre (on one piece of the wall)
    Vec3 inwardNormal;  ///< unit: from the wall point towards the centre (into the fluid)
    double distance;    ///< centre to wall point [m]
};

class BendPipeSurface {
public:
    /// Most wall points a centre can have within reach (the mitre's outer corner).
    static constexpr int maxWallPoints = 2;

    explicit BendPipeSurface(const BendPipeGeometry& geometry);

    /// The wall points closer than `reach` to x into out[0 .. count), the nearest first;
    /// -1 when x is outside the fluid (behind the wall).
    int nearbyWallPoints(const Vec3& x, double reach, WallPoint* out) const;
    /// Distance from x to the wall (negative: x behind the wall by that much).
    double distanceToWall(const Vec3& x) const;
    /// True if x is inside the fluid (strictly inside the wall).
    bool contains(const Vec3& x) const { return distanceToWall(x) > 0.0; }

    const BendPipeGeometry& geometry() const { return geometry_; }
    bool isMitre() const { return geometry_.bendRadius == 0.0; }
    /// The pipe's bounding box, inlet plane to outlet plane.
    Vec3 lowerCorner() const { return lower_; }
    Vec3 upperCorner() const { return upper_; }

private:
    /// R > 0: the one wall point of x; false if x is behind the wall.
    bool bendWallPoint(const Vec3& x, WallPoint& wall) const;
    /// R > 0: the offset of x from its nearest centre-line point; false at the centre of
    /// curvature (behind the inner wall).
    bool centreLineOffset(const Vec3& x, double (&offset)[3]) const;
    /// |offset|^2, summed in the order of Eigen's squaredNorm of a 3-vector.
    static double squaredLength(const double (&offset)[3]);
    /// R > 0: the wall point of x at `offset` (length rho < r) from the centre line.
    void fillWallPoint(const Vec3& x, const double (&offset)[3], double rho, WallPoint& wall) const;
    /// Mitre: the wall points of x (count), or -1 behind the wall; `reach` limits them.
    int mitreWallPoints(const Vec3& x, double reach, WallPoint* out) const;
    /// Mitre: nearest point of the cut edge to x.
    Vec3 nearestEdgePoint(const Vec3& x) const;

    BendPipeGeometry geometry_;
    Vec3 lower_;
    Vec3 upper_;
};

inline bool BendPipeSurface::centreLineOffset(const Vec3& x, double (&offset)[3]) const
{
    // (plain doubles, not a Vec3: the components are written one by one, and a packed load of
    // them stalls on the stores)
    const double R = geometry_.bendRadius;
    // The centre-line point nearest x and the offset of x from it (normal to the centre line)
    if (x.x() < 0.0) {  // theta < 0: horizontal pipe
        offset[0] = 0.0;
        offset[1] = x.y();
        offset[2] = x.z();
    } else if (x.y() > R) {  // theta > 90 deg: vertical pipe
        offset[0] = x.x() - R;
        offset[1] = 0.0;
        offset[2] = x.z();
    } else {  // the torus section: from (R sin t, R - R cos t, 0)
        const double inPlaneX = x.x();
        const double inPlaneY = x.y() - R;
        const double fromCentre = std::hypot(inPlaneX, inPlaneY);
        if (!(fromCentre > 0.0)) return false;  // the centre of curvature: behind the inner wall
        const double scale = R / fromCentre;
        offset[0] = x.x() - scale * inPlaneX;
        offset[1] = x.y() - (R + scale * inPlaneY);
        offset[2] = x.z();
    }
    return true;
}

inline double BendPipeSurface::squaredLength(const double (&offset)[3])
{
    return (offset[0] * offset[0] + offset[1] * offset[1]) + offset[2] * offset[2];
}

inline void BendPipeSurface::fillWallPoint(const Vec3& x, const double (&offset)[3], double rho, WallPoint& wall) const
{
    wall.distance = geometry_.pipeRadius - rho;
    wall.inwardNormal = rho > 1e-12 * geometry_.pipeRadius ? Vec3(-offset[0] / rho, -offset[1] / rho, -offset[2] / rho)
                                                           : Vec3(Vec3::UnitY());
    wall.point = x - wall.distance * wall.inwardNormal;
}

inline int BendPipeSurface::nearbyWallPoints(const Vec3& x, double reach, WallPoint* out) const
{
    if (isMitre()) return mitreWallPoints(x, reach, out);
    // (bendWallPoint's arithmetic; inline, and the root, the normal and the point only near
    // the reach: most calls are of particles within the contact list's skin of the wall,
    // not touching it. rho^2 below (1 - 1e-12) (r - reach)^2 puts r - rho beyond reach by
    // far more than its round-off: the test below would say the same.)
    const double r = geometry_.pipeRadius;
    double offset[3];
    if (!centreLineOffset(x, offset)) return -1;
    const double rhoSquared = squaredLength(offset);
    const double inner = r - reach;
    if (inner > 0.0 && rhoSquared < (1.0 - 1e-12) * inner * inner) return 0;
    const double rho = std::sqrt(rhoSquared);
    if (!(rho < r)) return -1;
    if (!(r - rho < reach)) return 0;
    fillWallPoint(x, offset, rho, out[0]);
    return 1;
}

} // namespace dem
} // namespace pneuBend
