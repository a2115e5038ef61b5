#include "pneuBendDEM/WallMesh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace pneuBend {
namespace dem {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, FacetFeature& feature)
{
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;
    const Vec3 ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) {
        feature = FacetFeature::vertex;
        return a;
    }
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) {
        feature = FacetFeature::vertex;
        return b;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        feature = FacetFeature::edge;
        return a + (d1 / (d1 - d3)) * ab;
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) {
        feature = FacetFeature::vertex;
        return c;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        feature = FacetFeature::edge;
        return a + (d2 / (d2 - d6)) * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        feature = FacetFeature::edge;
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    }
    feature = FacetFeature::interior;
    const double denominator = 1.0 / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

void WallMesh::addSurface(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& faces,
                          const std::vector<int>& facePatch, bool normalsPointOutOfDomain)
{
    if (facePatch.size() != faces.size()) {
        throw InvalidParameter("wall.facePatch", "needs one patch index per face (" +
                                                     std::to_string(faces.size()) + " faces, " +
                                                     std::to_string(facePatch.size()) + " patch indices)");
    }
    const double orientation = normalsPointOutOfDomain ? -1.0 : 1.0;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const std::vector<int>& face = faces[f];
        if (face.size() < 3) {
            throw InvalidParameter("wall.faces", "face " + std::to_string(f) + " has fewer than 3 vertices");
        }
        if (facePatch[f] < 0) {
            throw InvalidParameter("wall.facePatch", facePatch[f], "[0, inf)");
        }
        for (int vertex : face) {
            if (vertex < 0 || static_cast<std::size_t>(vertex) >= points.size()) {
                throw InvalidParameter("wall.faces", "face " + std::to_string(f) + " has vertex index " +
                                                         std::to_string(vertex) + " outside [0, " +
                                                         std::to_string(points.size()) + ")");
            }
        }
        // Polygon area vector (Newell) for the face orientation.
        Vec3 areaVector = Vec3::Zero();
        for (std::size_t k = 1; k + 1 < face.size(); ++k) {
            areaVector += (points[face[k]] - points[face[0]]).cross(points[face[k + 1]] - points[face[0]]);
        }
        const double area = 0.5 * areaVector.norm();
        if (!(area > 0.0)) {
            throw InvalidParameter("wall.faces", "face " + std::to_string(f) + " has zero area");
        }
        const Vec3 faceNormal = orientation * areaVector.normalized();
        for (std::size_t k = 1; k + 1 < face.size(); ++k) {
            WallFacet facet;
            facet.vertexA = points[face[0]];
            facet.vertexB = points[face[k]];
            facet.vertexC = points[face[k + 1]];
            const Vec3 triangleNormal = (facet.vertexB - facet.vertexA).cross(facet.vertexC - facet.vertexA);
            if (triangleNormal.squaredNorm() == 0.0) {
                continue;  // degenerate sliver of a polygon
            }
            facet.inwardNormal = triangleNormal.normalized();
            if (facet.inwardNormal.dot(faceNormal) < 0.0) {
                facet.inwardNormal = -facet.inwardNormal;
            }
            facet.patch = facePatch[f];
            facet.face = static_cast<std::int32_t>(faceCount_ + f);
            for (const Vec3* v : {&facet.vertexA, &facet.vertexB, &facet.vertexC}) {
                lower_ = lower_.cwiseMin(*v);
                upper_ = upper_.cwiseMax(*v);
            }
            facets_.push_back(facet);
        }
        patchCount_ = std::max(patchCount_, facePatch[f] + 1);
    }
    faceCount_ += faces.size();
    cellStart_.clear();
    cellFacets_.clear();
}

void WallMesh::buildSearchGrid(double reach, double cellSize)
{
    requirePositive("wall.searchReach", reach);
    reach_ = reach;
    if (facets_.empty()) {
        cellStart_.clear();
        cellFacets_.clear();
        return;
    }
    cellSize_ = cellSize > 0.0 ? cellSize : 2.0 * reach;
    gridOrigin_ = lower_ - Vec3::Constant(reach);
    const Vec3 extent = upper_ + Vec3::Constant(reach) - gridOrigin_;
    constexpr std::int64_t maxCells = 8'000'000;
    for (;;) {
        cellsX_ = static_cast<std::int64_t>(extent.x() / cellSize_) + 1;
        cellsY_ = static_cast<std::int64_t>(extent.y() / cellSize_) + 1;
        cellsZ_ = static_cast<std::int64_t>(extent.z() / cellSize_) + 1;
        if (cellsX_ * cellsY_ * cellsZ_ <= maxCells) break;
        cellSize_ *= 1.5;
    }
    const std::int64_t cellCount = cellsX_ * cellsY_ * cellsZ_;
    // Two passes (count, fill) over facet x cells of its inflated bounding box, keeping a
    // cell when the facet is within reach of the cell box: conservative test = distance
    // from the cell centre to the triangle < reach + half the cell diagonal.
    const double halfDiagonal = 0.5 * std::sqrt(3.0) * cellSize_;
    std::vector<std::uint32_t> counts(static_cast<std::size_t>(cellCount) + 1, 0);
    auto forEachCell = [&](const WallFacet& facet, auto&& action) {
        const Vec3 lo = facet.vertexA.cwiseMin(facet.vertexB).cwiseMin(facet.vertexC) - Vec3::Constant(reach);
        const Vec3 hi = facet.vertexA.cwiseMax(facet.vertexB).cwiseMax(facet.vertexC) + Vec3::Constant(reach);
        const auto clampCell = [](double v, std::int64_t n) {
            return std::min(std::max<std::int64_t>(static_cast<std::int64_t>(v), 0), n - 1);
        };
        const std::int64_t x0 = clampCell((lo.x() - gridOrigin_.x()) / cellSize_, cellsX_);
        const std::int64_t x1 = clampCell((hi.x() - gridOrigin_.x()) / cellSize_, cellsX_);
        const std::int64_t y0 = clampCell((lo.y() - gridOrigin_.y()) / cellSize_, cellsY_);
        const std::int64_t y1 = clampCell((hi.y() - gridOrigin_.y()) / cellSize_, cellsY_);
        const std::int64_t z0 = clampCell((lo.z() - gridOrigin_.z()) / cellSize_, cellsZ_);
        const std::int64_t z1 = clampCell((hi.z() - gridOrigin_.z()) / cellSize_, cellsZ_);
        for (std::int64_t z = z0; z <= z1; ++z)
            for (std::int64_t y = y0; y <= y1; ++y)
                for (std::int64_t x = x0; x <= x1; ++x) {
                    const Vec3 centre = gridOrigin_ + cellSize_ * Vec3(x + 0.5, y + 0.5, z + 0.5);
                    FacetFeature feature;
                    const Vec3 closest =
                        closestPointOnTriangle(centre, facet.vertexA, facet.vertexB, facet.vertexC, feature);
                    if ((closest - centre).norm() < reach + halfDiagonal) {
                        action((z * cellsY_ + y) * cellsX_ + x);
                    }
                }
    };
    for (const WallFacet& facet : facets_) {
        forEachCell(facet, [&](std::int64_t cell) { ++counts[static_cast<std::size_t>(cell) + 1]; });
    }
    for (std::size_t c = 1; c < counts.size(); ++c) {
        counts[c] += counts[c - 1];
    }
    cellStart_ = counts;
    cellFacets_.assign(cellStart_.back(), 0);
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t f = 0; f < facets_.size(); ++f) {
        forEachCell(facets_[f], [&](std::int64_t cell) {
            cellFacets_[fill[static_cast<std::size_t>(cell)]++] = static_cast<std::uint32_t>(f);
        });
    }
}

bool WallMesh::insideSearchBox(const Vec3& x) const
{
    return hasSearchGrid() && (x.array() >= (lower_ - Vec3::Constant(reach_)).array()).all() &&
           (x.array() <= (upper_ + Vec3::Constant(reach_)).array()).all();
}

std::int64_t WallMesh::cellOf(const Vec3& x) const
{
    if (!hasSearchGrid()) return -1;
    const Vec3 local = (x - gridOrigin_) / cellSize_;
    if (!(local.x() >= 0.0 && local.y() >= 0.0 && local.z() >= 0.0)) return -1;
    const std::int64_t cx = static_cast<std::int64_t>(local.x());
    const std::int64_t cy = static_cast<std::int64_t>(local.y());
    const std::int64_t cz = static_cast<std::int64_t>(local.z());
    if (cx >= cellsX_ || cy >= cellsY_ || cz >= cellsZ_) return -1;
    return (cz * cellsY_ + cy) * cellsX_ + cx;
}

void WallMesh::candidateFacets(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const
{
    const std::int64_t cell = cellOf(x);
    if (cell < 0) return;
    const double reachSquared = reach * reach;
    for (std::uint32_t k = cellStart_[static_cast<std::size_t>(cell)]; k < cellStart_[static_cast<std::size_t>(cell) + 1];
         ++k) {
        if (squaredDistanceToFacet(cellFacets_[k], x) < reachSquared) {
            out.push_back(cellFacets_[k]);
        }
    }
}

int WallMesh::nearestFacetWithin(const Vec3& x, double maxDistance, double& distanceSquared) const
{
    double runnerUpSquared = 0.0;
    return nearestFacetWithin(x, maxDistance, distanceSquared, runnerUpSquared);
}

int WallMesh::nearestFacetWithin(const Vec3& x, double maxDistance, double& distanceSquared,
                                 double& runnerUpSquared) const
{
    const std::int64_t cell = cellOf(x);
    distanceSquared = maxDistance * maxDistance;
    runnerUpSquared = distanceSquared;
    if (cell < 0) return -1;
    int nearest = -1;
    for (std::uint32_t k = cellStart_[static_cast<std::size_t>(cell)]; k < cellStart_[static_cast<std::size_t>(cell) + 1];
         ++k) {
        const double d2 = squaredDistanceToFacet(cellFacets_[k], x);
        if (d2 < distanceSquared) {
            runnerUpSquared = distanceSquared;
            distanceSquared = d2;
            nearest = static_cast<int>(cellFacets_[k]);
        } else if (d2 < runnerUpSquared) {
            runnerUpSquared = d2;
        }
    }
    return nearest;
}

double WallMesh::squaredDistanceToFacet(std::size_t index, const Vec3& x) const
{
    const WallFacet& facet = facets_[index];
    FacetFeature feature;
    return (closestPointOnTriangle(x, facet.vertexA, facet.vertexB, facet.vertexC, feature) - x).squaredNorm();
}

double WallMesh::distanceToNearestFacet(const Vec3& x, double maxDistance) const
{
    double distanceSquared = 0.0;
    return nearestFacetWithin(x, maxDistance, distanceSquared) >= 0 ? std::sqrt(distanceSquared) : infinity;
}

int WallMesh::nearestFacet(const Vec3& x, double maxDistance) const
{
    double distanceSquared = 0.0;
    return nearestFacetWithin(x, maxDistance, distanceSquared);
}

int WallMesh::nearestFacetCached(const Vec3& x, NearestFacetCache& cache) const
{
    if (cache.facet >= 0) {
        constexpr double margin = 1e-9;  // [m], NearestFacetCache.hpp
        const double moved = (x - cache.anchor).norm();
        const double bound = cache.clearance - moved - margin;
        if (bound > 0.0) {
            // (the cached facet within d(anchor) + moved: passes unmeasured, NearestFacetCache.hpp)
            const double farthest = cache.distance + moved + margin;
            if (farthest < bound && farthest < reach_) return cache.facet;
            const double distanceSquared = squaredDistanceToFacet(static_cast<std::size_t>(cache.facet), x);
            if (distanceSquared < bound * bound && distanceSquared < reach_ * reach_) return cache.facet;
        }
    }
    double nearestSquared = 0.0, runnerUpSquared = 0.0;
    const int facet = nearestFacetWithin(x, reach_, nearestSquared, runnerUpSquared);
    cache.anchor = x;
    cache.clearance = std::sqrt(runnerUpSquared);
    cache.distance = std::sqrt(nearestSquared);
    cache.facet = facet;
    return facet;
}

} // namespace dem
} // namespace pneuBend
