#pragma once
// The wall surface: the case mesh's own wall boundary faces, triangulated, with a
// static search grid.
//
// Usage: addSurface(points, faces, facePatch, normalsPointOutOfDomain) for each batch of
// polygon faces (quads/triangles/polygons, e.g. the wall patches of an OpenFOAM mesh,
// whose face normals point OUT of the fluid: normalsPointOutOfDomain = true), then
// buildSearchGrid(reach) with reach >= max particle radius + Verlet skin. Each polygon is
// fan-triangulated (faces are assumed planar-ish and star-shaped about vertex 0, true for
// mesh faces). candidateFacets(x, reach) returns the facets within `reach` of point x
// using the per-cell facet lists (each grid cell lists the facets within `reach` of the
// cell box), so the cost does not grow with the wall size.

#include "pneuBendDEM/NearestFacetCache.hpp"
#include "pneuBendDEM/Types.hpp"

#include <cstdint>
#include <vector>

namespace pneuBend {
namespace dem {

/// One triangle of the wall surface.
struct WallFacet {
    Vec3 vertexA, vertexB, vertexC;
    Vec3 inwardNormal;     ///< unit normal pointing into the fluid domain
    std::int32_t patch = 0;  ///< patch index of the parent face
    std::int32_t face = 0;   ///< index of the parent polygon face (over all addSurface calls)
};

/// Which feature of a triangle holds the closest point.
enum class FacetFeature : std::uint8_t { interior, edge, vertex };

/// Closest point on triangle (a, b, c) to p (Voronoi-region method, Ericson,
/// Real-Time Collision Detection, sec. 5.1.5); `feature` reports the region.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, FacetFeature& feature);

class WallMesh {
public:
    /// Adds polygon faces over `points`; facePatch[k] is the patch of face k (>= 0).
    /// Throws InvalidParameter for faces with < 3 vertices, bad vertex indices or zero area.
    void addSurface(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& faces,
                    const std::vector<int>& facePatch, bool normalsPointOutOfDomain);

    /// Builds the search grid; `reach` = largest distance a query will ask for
    /// (max particle radius + skin). cellSize <= 0 chooses 2 * reach.
    void buildSearchGrid(double reach, double cellSize = 0.0);
    bool hasSearchGrid() const { return !cellStart_.empty(); }
    double searchReach() const { return reach_; }

    /// Appends to `out` the facets whose distance to x is < reach (<= searchReach()).
    /// Points outside the grid get no facets.
    void candidateFacets(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const;
    /// Distance from x to the nearest facet if below maxDistance (<= searchReach()), else infinity.
    double distanceToNearestFacet(const Vec3& x, double maxDistance) const;
    /// Index of the facet nearest x if closer than maxDistance (<= searchReach()), else -1.
    int nearestFacet(const Vec3& x, double maxDistance) const;
    /// nearestFacet(x, searchReach()), the cached facet while it provably is the answer
    /// (NearestFacetCache.hpp), else by the search, which refills the cache.
    int nearestFacetCached(const Vec3& x, NearestFacetCache& cache) const;
    /// Squared distance from x to facet `index`, as the searches compute it.
    double squaredDistanceToFacet(std::size_t index, const Vec3& x) const;
    /// True if x is inside the grid box (wall bounding box + reach).
    bool insideSearchBox(const Vec3& x) const;

    std::size_t facetCount() const { return facets_.size(); }
    std::size_t faceCount() const { return faceCount_; }
    const WallFacet& facet(std::size_t index) const { return facets_[index]; }
    const std::vector<WallFacet>& facets() const { return facets_; }
    int patchCount() const { return patchCount_; }
    Vec3 lowerCorner() const { return lower_; }
    Vec3 upperCorner() const { return upper_; }
    /// Total number of facet entries over all cells (diagnostics).
    std::size_t cellFacetEntries() const { return cellFacets_.size(); }

private:
    std::int64_t cellOf(const Vec3& x) const;
    /// Index of the nearest facet closer than maxDistance (-1: none) and its squared distance.
    int nearestFacetWithin(const Vec3& x, double maxDistance, double& distanceSquared) const;
    /// The same, and the squared distance of the next nearest (maxDistance^2 if none).
    int nearestFacetWithin(const Vec3& x, double maxDistance, double& distanceSquared,
                           double& runnerUpSquared) const;

    std::vector<WallFacet> facets_;
    std::size_t faceCount_ = 0;
    int patchCount_ = 0;
    Vec3 lower_ = Vec3::Constant(infinity);
    Vec3 upper_ = Vec3::Constant(-infinity);
    // search grid (CSR: facets of cell c are cellFacets_[cellStart_[c] .. cellStart_[c+1]))
    double reach_ = 0.0;
    double cellSize_ = 0.0;
    Vec3 gridOrigin_ = Vec3::Zero();
    std::int64_t cellsX_ = 0, cellsY_ = 0, cellsZ_ = 0;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> cellFacets_;
};

} // namespace dem
} // namespace pneuBend
