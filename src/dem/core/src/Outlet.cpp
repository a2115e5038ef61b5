#include "pneuBendDEM/Outlet.hpp"

#include <Eigen/Geometry>

#include <algorithm>

namespace pneuBend {
namespace dem {

Outlet Outlet::plane(const std::string& name, const Vec3& point, const Vec3& outwardNormal, double radius)
{
    requireFinite(name + ".point", point);
    if (!(outwardNormal.norm() > 0.0)) throw InvalidParameter(name + ".normal", "must be a non-zero vector");
    if (!(radius > 0.0)) throw InvalidParameter(name + ".radius", radius, "(0, inf]");
    Outlet outlet;
    outlet.name_ = name;
    outlet.point_ = point;
    outlet.normal_ = outwardNormal.normalized();
    outlet.radiusSquared_ = radius * radius;
    return outlet;
}

Outlet Outlet::fromFaces(const std::string& name, const std::vector<Vec3>& points,
                         const std::vector<std::vector<int>>& faces, bool normalsPointOutOfDomain)
{
    Vec3 areaVector = Vec3::Zero();
    Vec3 weightedCentre = Vec3::Zero();
    double total = 0.0;
    for (const auto& face : faces) {
        if (face.size() < 3) throw InvalidParameter(name + ".faces", "a face has fewer than 3 vertices");
        for (int v : face) {
            if (v < 0 || static_cast<std::size_t>(v) >= points.size()) {
                throw InvalidParameter(name + ".faces", "vertex index out of range");
            }
        }
        for (std::size_t k = 1; k + 1 < face.size(); ++k) {
            const Vec3 a = 0.5 * (points[face[k]] - points[face[0]]).cross(points[face[k + 1]] - points[face[0]]);
            areaVector += a;
            total += a.norm();
            weightedCentre += a.norm() * (points[face[0]] + points[face[k]] + points[face[k + 1]]) / 3.0;
        }
    }
    if (!(total > 0.0)) throw InvalidParameter(name + ".faces", "the faces have zero total area");
    const Vec3 centre = weightedCentre / total;
    double radius = 0.0;
    for (const auto& face : faces) {
        for (int v : face) radius = std::max(radius, (points[v] - centre).norm());
    }
    const Vec3 outward = (normalsPointOutOfDomain ? 1.0 : -1.0) * areaVector.normalized();
    return plane(name, centre, outward, radius * (1.0 + 1e-9));
}

} // namespace dem
} // namespace pneuBend
