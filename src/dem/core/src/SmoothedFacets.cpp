#include "pneuBendDEM/SmoothedFacets.hpp"

#include "pneuBendDEM/WallMesh.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace pneuBend {
namespace dem {

namespace {

using CellKey = std::array<std::int64_t, 3>;

struct CellKeyHash {
    std::size_t operator()(const CellKey& key) const
    {
        std::uint64_t h = 1469598103934665603ull;
        for (const std::int64_t word : key) h = (h ^ static_cast<std::uint64_t>(word)) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
};

const Vec3& vertexOf(const WallFacet& facet, int corner)
{
    return corner == 0 ? facet.vertexA : corner == 1 ? facet.vertexB : facet.vertexC;
}

} // namespace

void SmoothedFacets::build(const WallMesh& walls, double featureAngleDegrees)
{
    if (!(featureAngleDegrees > 0.0 && featureAngleDegrees <= 90.0)) {
        throw InvalidParameter("featureAngle", featureAngleDegrees, "(0, 90] degrees");
    }
    featureAngleDegrees_ = featureAngleDegrees;
    const double cosFeature = std::cos(featureAngleDegrees * pi / 180.0);
    const std::size_t n = walls.facetCount();

    // Weld the corners into vertices: points within 1e-3 of the shortest edge are one (an
    // STL stores each vertex once per facet, in single precision when binary, and two
    // computations of one point may differ in the last bits).
    double shortestEdge = infinity;
    for (std::size_t f = 0; f < n; ++f) {
        for (int c = 0; c < 3; ++c) {
            const double edge = (vertexOf(walls.facet(f), (c + 1) % 3) - vertexOf(walls.facet(f), c)).norm();
            if (edge > 0.0) shortestEdge = std::min(shortestEdge, edge);
        }
    }
    const double weldDistance = 1e-3 * shortestEdge;
    std::vector<std::uint32_t> cornerVertex(3 * n);
    std::vector<Vec3> vertices;
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellKeyHash> cells;
    cells.reserve(n);
    auto cellOf = [&](const Vec3& x) {
        return CellKey{static_cast<std::int64_t>(std::floor(x.x() / weldDistance)),
                       static_cast<std::int64_t>(std::floor(x.y() / weldDistance)),
                       static_cast<std::int64_t>(std::floor(x.z() / weldDistance))};
    };
    for (std::size_t f = 0; f < n; ++f) {
        for (int c = 0; c < 3; ++c) {
            const Vec3& x = vertexOf(walls.facet(f), c);
            const CellKey cell = cellOf(x);
            std::int64_t found = -1;
            for (int dx = -1; dx <= 1 && found < 0; ++dx) {
                for (int dy = -1; dy <= 1 && found < 0; ++dy) {
                    for (int dz = -1; dz <= 1 && found < 0; ++dz) {
                        const auto it = cells.find(CellKey{cell[0] + dx, cell[1] + dy, cell[2] + dz});
                        if (it == cells.end()) continue;
                        for (const std::uint32_t v : it->second) {
                            if ((vertices[v] - x).norm() <= weldDistance) {
                                found = v;
                                break;
                            }
                        }
                    }
                }
            }
            if (found < 0) {
                found = static_cast<std::int64_t>(vertices.size());
                vertices.push_back(x);
                cells[cell].push_back(static_cast<std::uint32_t>(found));
            }
            cornerVertex[3 * f + static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(found);
        }
    }
    vertexCount_ = vertices.size();

    // The corners round each vertex (CSR).
    std::vector<std::uint32_t> start(vertexCount_ + 1, 0);
    for (const std::uint32_t v : cornerVertex) ++start[v + 1];
    for (std::size_t v = 0; v < vertexCount_; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> cornersOf(3 * n);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < 3 * n; ++k) cornersOf[fill[cornerVertex[k]]++] = static_cast<std::uint32_t>(k);
    }

    // Corner normals: the area-weighted mean over the facets round the vertex within the
    // feature angle of the corner's own facet.
    std::vector<double> area(n);
    for (std::size_t f = 0; f < n; ++f) {
        const WallFacet& facet = walls.facet(f);
        area[f] = 0.5 * (facet.vertexB - facet.vertexA).cross(facet.vertexC - facet.vertexA).norm();
    }
    corners_.assign(n, CornerNormals{});
    heightBound_.assign(n, 0.0);
    maxHeightBound_ = 0.0;
    for (std::size_t f = 0; f < n; ++f) {
        const WallFacet& facet = walls.facet(f);
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = cornerVertex[3 * f + static_cast<std::size_t>(c)];
            Vec3 sum = Vec3::Zero();
            for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
                const std::uint32_t corner = cornersOf[k];
                const Vec3& other = walls.facet(corner / 3).inwardNormal;
                if (other.dot(facet.inwardNormal) >= cosFeature) sum += area[corner / 3] * other;
            }
            const double norm = sum.norm();
            corners_[f].normal[c] = norm > 0.0 ? Vec3(sum / norm) : facet.inwardNormal;
        }
        double bound = 0.0;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                bound = std::max(bound, std::abs((vertexOf(facet, j) - vertexOf(facet, i)).dot(corners_[f].normal[i])));
            }
        }
        heightBound_[f] = bound / 3.0;
        maxHeightBound_ = std::max(maxHeightBound_, heightBound_[f]);
    }
    screenMargin_.assign(n, 0.0);
    maxScreenMargin_ = 0.0;
    for (std::size_t f = 0; f < n; ++f) {
        double largest = heightBound_[f];
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = cornerVertex[3 * f + static_cast<std::size_t>(c)];
            for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
                largest = std::max(largest, heightBound_[cornersOf[k] / 3]);
            }
        }
        screenMargin_[f] = screenFactor * largest;
        maxScreenMargin_ = std::max(maxScreenMargin_, screenMargin_[f]);
    }

    // Edges: open, feature, non-manifold (diagnostics).
    std::unordered_map<std::uint64_t, std::array<std::uint32_t, 3>> edges;  // facets (up to 2) and the count
    edges.reserve(2 * n);
    for (std::size_t f = 0; f < n; ++f) {
        for (int c = 0; c < 3; ++c) {
            std::uint64_t a = cornerVertex[3 * f + static_cast<std::size_t>(c)];
            std::uint64_t b = cornerVertex[3 * f + static_cast<std::size_t>((c + 1) % 3)];
            if (a > b) std::swap(a, b);
            auto& entry = edges[(a << 32) | b];
            if (entry[2] < 2) entry[entry[2]] = static_cast<std::uint32_t>(f);
            ++entry[2];
        }
    }
    openEdges_ = featureEdges_ = nonManifoldEdges_ = 0;
    for (const auto& [key, entry] : edges) {
        (void)key;
        if (entry[2] == 1) {
            ++openEdges_;
        } else if (entry[2] > 2) {
            ++nonManifoldEdges_;
        } else if (walls.facet(entry[0]).inwardNormal.dot(walls.facet(entry[1]).inwardNormal) < cosFeature) {
            ++featureEdges_;
        }
    }
}

bool SmoothedFacets::wallPoint(std::size_t index, const WallFacet& facet, const Vec3& x, SmoothWallPoint& point) const
{
    const CornerNormals& n = corners_[index];
    const Vec3 e1 = facet.vertexB - facet.vertexA;
    const Vec3 e2 = facet.vertexC - facet.vertexA;
    const Vec3 dn1 = n.normal[1] - n.normal[0];
    const Vec3 dn2 = n.normal[2] - n.normal[0];
    // Start: the flat projection.
    const Vec3 w = x - facet.vertexA;
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
    const double inverseDet = 1.0 / (d11 * d22 - d12 * d12);
    const double b1 = w.dot(e1), b2 = w.dot(e2);
    double u = (d22 * b1 - d12 * b2) * inverseDet;
    double v = (d11 * b2 - d12 * b1) * inverseDet;
    double t = w.dot(facet.inwardNormal);
    // Newton on F(u, v, t) = P(u, v) + t N(u, v) - x = 0 (quadratic: once a step is below
    // 1e-9 of the facet's size, what remains is far below rounding).
    const double size = std::sqrt(std::max(d11, d22));
    const double tolerance = 1e-9 * size;
    bool converged = false;
    for (int iteration = 0; iteration < 8; ++iteration) {
        const Vec3 normal = n.normal[0] + u * dn1 + v * dn2;
        const Vec3 residual = facet.vertexA + u * e1 + v * e2 + t * normal - x;
        Eigen::Matrix3d jacobian;
        jacobian.col(0) = e1 + t * dn1;
        jacobian.col(1) = e2 + t * dn2;
        jacobian.col(2) = normal;
        const Vec3 delta = jacobian.inverse() * residual;
        u -= delta[0];
        v -= delta[1];
        t -= delta[2];
        if ((std::abs(delta[0]) + std::abs(delta[1])) * size + std::abs(delta[2]) < tolerance) {
            converged = true;
            break;
        }
    }
    constexpr double inside = -1e-10;
    if (!converged || !(u >= inside && v >= inside && 1.0 - u - v >= inside)) return false;
    const Vec3 normal = n.normal[0] + u * dn1 + v * dn2;
    const double normalLength = normal.norm();
    const Vec3 unitNormal = normal / normalLength;
    const Vec3 P = facet.vertexA + u * e1 + v * e2;
    const double lambda[3] = {1.0 - u - v, u, v};
    double height = 0.0;
    for (int i = 0; i < 3; ++i) {
        height += lambda[i] * (P - vertexOf(facet, i)).dot(n.normal[i]) * n.normal[i].dot(unitNormal);
    }
    point.distance = t * normalLength + shapeFactor * height;
    point.inwardNormal = unitNormal;
    return true;
}

} // namespace dem
} // namespace pneuBend
