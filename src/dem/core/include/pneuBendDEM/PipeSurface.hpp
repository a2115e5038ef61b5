#pragma once
// Procedural faceted pipe walls (for tests and benchmarks; a case passes its mesh's own
// wall faces instead): a circle of radius R swept along a centreline, with nTheta quads
// around, like the wall of a blockMesh O-grid pipe. Face normals point OUT of the fluid
// (OpenFOAM convention): add with WallMesh::addSurface(..., normalsPointOutOfDomain = true).

#include "pneuBendDEM/Types.hpp"

#include <vector>

namespace pneuBend {
namespace dem {

/// Points + polygon faces + a patch index per face.
struct SurfaceMesh {
    std::vector<Vec3> points;
    std::vector<std::vector<int>> faces;
    std::vector<int> facePatch;

    /// Appends another surface (renumbering its points).
    void append(const SurfaceMesh& other);
};

/// Centreline stations: point and unit tangent.
struct CentrelineStation {
    Vec3 point;
    Vec3 tangent;
};

/// Stations of a straight segment from `start` along `direction` (length = |direction|).
std::vector<CentrelineStation> straightCentreline(const Vec3& start, const Vec3& direction, int segments);
/// Stations of a circular arc: centre of curvature, start point, rotation axis, angle [rad].
std::vector<CentrelineStation> arcCentreline(const Vec3& curvatureCentre, const Vec3& start, const Vec3& axis,
                                             double angle, int segments);

/// Sweeps a circle of `radius` (nTheta facets, first vertex at angle `angleOffset` from
/// the frame's first axis) along the stations; the frame is parallel-transported.
/// `referenceNormal` fixes the first frame axis (must not be parallel to the first tangent).
SurfaceMesh sweptPipe(const std::vector<CentrelineStation>& stations, double radius, int nTheta, int patch,
                      const Vec3& referenceNormal, double angleOffset = 0.0);

} // namespace dem
} // namespace pneuBend
