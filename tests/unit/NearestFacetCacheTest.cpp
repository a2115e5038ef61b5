// WallMesh::nearestFacetCached against the search it replaces (NearestFacetCache.hpp): along
// paths of contact points on the outer wall of a faceted R/D = 1 bend, sliding, jumping and
// sitting on facet edges and vertices (where two facets tie), every cached answer must be
// the search's own facet, and on a sliding path the cache must spare most searches.

#include "TestHelpers.hpp"

#include "pneuBendDEM/WallMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace demTest;

namespace {

constexpr double pipeRadius = 0.025;   // D = 0.05 m, base case A
constexpr double bendRadius = 0.05;    // R/D = 1
constexpr int nTheta = 64;             // facets around, 2.45 mm wide
constexpr int bendSegments = 10;       // 9 degree kinks along the bend, as the CFD mesh's
constexpr double reach = 1.9e-3;       // largest radius 1.65 mm + skin 0.25 mm

// The bend in the x-y plane: from the origin along +x, curving about (0, R, 0) to +y.
WallMesh facetedBend()
{
    const SurfaceMesh bend = sweptPipe(arcCentreline(Vec3(0, bendRadius, 0), Vec3::Zero(), Vec3::UnitZ(), 0.5 * pi,
                                                     bendSegments),
                                       pipeRadius, nTheta, 0, -Vec3::UnitY(), 0.0);
    WallMesh mesh;
    mesh.addSurface(bend.points, bend.faces, bend.facePatch, true);
    mesh.buildSearchGrid(reach);
    return mesh;
}

// A point of the exact torus wall: bend angle phi from the start, angle theta around the
// pipe from the outer side (theta = 0: the outer wall, radius R + D/2 from the curvature
// centre), at `offset` inside the wall.
Vec3 torusPoint(double phi, double theta, double offset)
{
    const Vec3 centre(0, bendRadius, 0);
    const Vec3 outward(std::sin(phi), -std::cos(phi), 0);   // from the curvature centre
    const double r = pipeRadius - offset;
    return centre + (bendRadius + r * std::cos(theta)) * outward + r * std::sin(theta) * Vec3::UnitZ();
}

struct PathResult {
    int queries = 0;
    int mismatches = 0;
    int searches = 0;
};

// Queries x through the cache and by the search; a search is seen as the cache's anchor
// moving to the query point.
void query(const WallMesh& mesh, const Vec3& x, NearestFacetCache& cache, PathResult& result)
{
    const Vec3 before = cache.anchor;
    const int cached = mesh.nearestFacetCached(x, cache);
    const int searched = mesh.nearestFacet(x, mesh.searchReach());
    ++result.queries;
    result.mismatches += (cached != searched);
    result.searches += (cache.anchor == x && !(before == x));
}

} // namespace

TEST(NearestFacetCache, SlidingAlongTheOuterBendWallGivesTheSearchsFacets)
{
    const WallMesh mesh = facetedBend();
    // A particle at 16 m/s slides 16 micrometres per 1e-6 s sub-step; the contact point lies
    // on the exact wall, outside the chords by up to the sag (0.21 mm along the outer bend).
    const double arcStep = 16e-6 / (bendRadius + pipeRadius);
    PathResult result;
    // Around the pipe, facet vertices lie at multiples of w from the outer wall (theta = 0):
    // paths through facet middles and off-middle (a path along an edge, where two facets tie
    // at every point, would search at every step: the next test has ties)
    const double w = 2.0 * pi / nTheta;
    for (const double theta : {0.5 * w, 3.3 * w, -6.6 * w, 10.5 * w}) {
        NearestFacetCache cache;
        for (double phi = 0.02; phi < 0.5 * pi - 0.02; phi += arcStep) {
            query(mesh, torusPoint(phi, theta, 0.0), cache, result);
        }
    }
    EXPECT_EQ(result.mismatches, 0) << result.queries << " queries";
    // Exact: any other facet is the search's. Spared: a search only where the point nears a
    // facet's edge; the bend's facets are 9 degrees (11.8 mm at the outer wall) long and 2.45 mm
    // wide, so fewer than 1 in 5 queries may search (the count below would be ~1 without the cache).
    EXPECT_GT(result.queries, 10000);
    EXPECT_LT(result.searches, result.queries / 5) << result.searches << " searches of " << result.queries;
}

TEST(NearestFacetCache, JumpsAndTiesOnEdgesAndVerticesGiveTheSearchsFacets)
{
    const WallMesh mesh = facetedBend();
    std::mt19937_64 random(20261217);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    PathResult result;
    NearestFacetCache cache;
    for (int k = 0; k < 20000; ++k) {
        const double u = unit(random);
        Vec3 x;
        if (u < 0.3) {
            // exactly on a facet vertex (the mesh's own points): facets tie
            const std::size_t f = static_cast<std::size_t>(unit(random) * mesh.facetCount()) % mesh.facetCount();
            x = mesh.facet(f).vertexA;
        } else if (u < 0.5) {
            // the midpoint of a facet edge shared by two facets
            const std::size_t f = static_cast<std::size_t>(unit(random) * mesh.facetCount()) % mesh.facetCount();
            x = 0.5 * (mesh.facet(f).vertexA + mesh.facet(f).vertexB);
        } else if (u < 0.7) {
            // a jump anywhere on or inside the wall, up to the reach from it
            x = torusPoint(0.5 * pi * unit(random), 2.0 * pi * unit(random), reach * unit(random));
        } else {
            // a small step from the last point (within a micrometre to 0.1 mm)
            const Vec3 step(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
            x = cache.anchor + std::pow(10.0, -6.0 + 2.0 * unit(random)) * step;
        }
        query(mesh, x, cache, result);
    }
    EXPECT_EQ(result.mismatches, 0) << result.queries << " queries";
    // Some points lie beyond the reach of every facet (none found): the cache must say so too
    NearestFacetCache farCache;
    const Vec3 axisPoint = torusPoint(0.25 * pi, 0.0, pipeRadius);
    EXPECT_EQ(mesh.nearestFacetCached(axisPoint, farCache), -1);
    EXPECT_EQ(mesh.nearestFacetCached(axisPoint, farCache), mesh.nearestFacet(axisPoint, reach));
}
