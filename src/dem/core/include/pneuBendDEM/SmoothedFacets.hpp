#pragma once
// SmoothedFacets: the smooth surface a triangulated wall approximates, for the contacts
// of a particle with a curved wall given as an STL (wallSurface triSurface, smoothing
// phong). Flat facets meeting at kinks make a particle sliding along a curved wall
// re-impact at every kink (the 0.5 deg STL of the bend: +10 % wall onsets in the upper
// bend half, benchmarks/wallSurface); this surface has no kinks where the wall is smooth.
//
//   vertex normals: the facets' corners are welded into vertices where they lie within
//     1e-3 of the shortest edge (an STL repeats each vertex per facet, in single precision
//     when binary); a corner's normal is the area-weighted mean of the inward normals of
//     the facets round its vertex whose normal lies within the feature angle of its own
//     facet's, so a feature edge (a mitre's cut, a flange) keeps its two sides' normals
//     and stays sharp. (Area weights: next to a long facet the normal leans towards it,
//     the long facet's smooth surface then stays near its plane; the normal's tilt where
//     facets of equal size meet a change of curvature, the seam of a straight pipe and a
//     bend, is a quarter of the kink angle: pneuBendMesh -stl grades its facets there.)
//   the wall point of a centre x on facet (A, B, C) with corner normals (nA, nB, nC): the
//     barycentric point P(u, v) = A + u (B - A) + v (C - A) and the interpolated normal
//     N(u, v) = nA + u (nB - nA) + v (nC - nA) with x = P + t N (the projection along the
//     interpolated normal field, Newton's method from the flat projection; along a shared
//     edge both facets' fields are the edge's, so the projection is continuous across it);
//     the surface lies beyond P by the Phong tessellation's height (Boubekeur & Alexa
//     2008) with shape factor 1/2,
//       h = 1/2 sum_i lambda_i ((P - X_i) . n_i)(n_i . N/|N|),
//     which reproduces a circle through the vertices with their exact normals to second
//     order in the facet's angle (shape factor 1 would double the chord's sagitta);
//     distance d = t |N| + h, contact normal N/|N|.
//   accepted when the projection lies in the facet (barycentrics >= -1e-10); elsewhere the
//     facet is flat (the contacts then use its closest point: a feature edge, an open rim).
// A plane of facets is its own smooth surface (all normals equal, h = 0). The smooth
// surface lies within heightBound(k) of facet k: with a_ij = (X_j - X_i) . n_i,
// |h| <= 1/2 sum_(i != j) lambda_i lambda_j |a_ij| <= 1/3 max |a_ij|, and since the flat
// distance is at most |x - P| = t |N|, d >= (flat distance) - heightBound. The contact
// search screens facet k at r + screenMargin(k) = r + 4 x the largest heightBound of k and
// the facets sharing a vertex with it (the facet the centre projects onto is found
// wherever a neighbour touches flat).

#include "pneuBendDEM/Types.hpp"

#include <cstddef>
#include <vector>

namespace pneuBend {
namespace dem {

class WallMesh;
struct WallFacet;

/// The smooth wall point of a centre on one facet.
struct SmoothWallPoint {
    double distance;   ///< from the centre to the smooth surface along the normal (< 0: behind it)
    Vec3 inwardNormal; ///< the interpolated normal there (unit)
};

class SmoothedFacets {
public:
    /// The Phong shape factor (1/2: a circle to second order).
    static constexpr double shapeFactor = 0.5;
    /// screenMargin over the largest heightBound round a facet.
    static constexpr double screenFactor = 4.0;

    /// Corner normals of every facet of `walls`; featureAngleDegrees in (0, 90] (facets
    /// whose normals differ by more are not smoothed across their edge). Throws
    /// InvalidParameter (featureAngle) outside that range.
    void build(const WallMesh& walls, double featureAngleDegrees);
    bool built() const { return !corners_.empty(); }
    double featureAngleDegrees() const { return featureAngleDegrees_; }

    /// The smooth wall point of `x` on facet `index` (= `facet`, of the walls built from);
    /// false when x projects outside the facet along the interpolated normals (or the
    /// projection does not converge: then the facet is taken flat).
    bool wallPoint(std::size_t index, const WallFacet& facet, const Vec3& x, SmoothWallPoint& point) const;
    /// An upper bound of the smooth surface's distance from facet `index` [m].
    double heightBound(std::size_t index) const { return heightBound_[index]; }
    /// The largest heightBound [m].
    double maxHeightBound() const { return maxHeightBound_; }
    /// The distance beyond r at which the contacts screen facet `index` [m].
    double screenMargin(std::size_t index) const { return screenMargin_[index]; }
    /// The largest screenMargin [m].
    double maxScreenMargin() const { return maxScreenMargin_; }

    // ---- what the welding found (diagnostics for the log) ----
    std::size_t vertexCount() const { return vertexCount_; }
    /// Edges with one facet (an open rim, or vertices that did not weld).
    std::size_t openEdgeCount() const { return openEdges_; }
    /// Edges whose two facets' normals differ by more than the feature angle.
    std::size_t featureEdgeCount() const { return featureEdges_; }
    /// Edges with more than two facets (a non-manifold surface).
    std::size_t nonManifoldEdgeCount() const { return nonManifoldEdges_; }

private:
    struct CornerNormals {
        Vec3 normal[3];
    };
    std::vector<CornerNormals> corners_;
    std::vector<double> heightBound_, screenMargin_;
    double maxHeightBound_ = 0.0, maxScreenMargin_ = 0.0;
    double featureAngleDegrees_ = 0.0;
    std::size_t vertexCount_ = 0, openEdges_ = 0, featureEdges_ = 0, nonManifoldEdges_ = 0;
};

} // namespace dem
} // namespace pneuBend
