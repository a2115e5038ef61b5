#pragma once
// NearestFacetCache: the answer of a nearest-facet search (WallMesh::nearestFacet) kept for
// the next query near the same point (WallMesh::nearestFacetCached).
//
// A wall contact asks for the wear face under its contact point at every sub-step while the
// analysis records, and the point moves by a few micrometres per sub-step. The search visits
// every triangle listed in the point's grid cell (about 8 on base case A's wall). The cache
// keeps the facet found, the query point x0 and the distance d1 from x0 of the next nearest
// facet (capped at the search reach). At a later point x every other facet lies at least
// d1 - |x - x0| from x (triangle inequality), so the cached facet is still the nearest, and
// the search would return it, while its own distance is below d1 - |x - x0| - margin (margin
// 1 nm, far above the round-off of the distances, so that a tie or a near-tie always
// searches) and below the reach. The answer is the search's, bit for bit; only its cost changes.
// The cached facet's own distance need not even be measured while it provably passes: a
// distance moves no faster than its point (|d(x) - d(x0)| <= |x - x0|), so d(x0) + |x - x0|
// plus the margin below d1 - |x - x0| - margin and below the reach is that test passed.
// A cache of a search, not state: a contact without one (facet -1) searches.

#include "pneuBendDEM/Types.hpp"

#include <cstdint>

namespace pneuBend {
namespace dem {

struct NearestFacetCache {
    Vec3 anchor = Vec3::Zero();  ///< the query point of the last search [m]
    double clearance = 0.0;      ///< the next nearest facet's distance from anchor, at most the reach [m]
    double distance = 0.0;       ///< the cached facet's distance from anchor [m]
    std::int32_t facet = -1;     ///< the nearest facet found (-1: nothing cached)
};

} // namespace dem
} // namespace pneuBend
