#pragma once
// An outlet: particles whose centre has crossed it are removed and counted as exited.
//
// An outlet is a plane (point, outward normal) limited to a disc of `radius` around the
// point (infinite by default), or built from the faces of a planar outlet patch (centroid,
// area-weighted normal, radius = largest vertex distance). A particle has left when
// (x - point) . n > 0 and its in-plane distance from the point is <= radius.

#include "pneuBendDEM/Types.hpp"

#include <string>
#include <vector>

namespace pneuBend {
namespace dem {

class Outlet {
public:
    /// Plane through `point` with `outwardNormal` (pointing out of the domain).
    static Outlet plane(const std::string& name, const Vec3& point, const Vec3& outwardNormal,
                        double radius = infinity);
    /// From the faces of a planar patch; normalsPointOutOfDomain as in WallMesh.
    static Outlet fromFaces(const std::string& name, const std::vector<Vec3>& points,
                            const std::vector<std::vector<int>>& faces, bool normalsPointOutOfDomain);

    bool hasLeft(const Vec3& x) const
    {
        const Vec3 offset = x - point_;
        const double normalDistance = offset.dot(normal_);
        if (normalDistance <= 0.0) return false;
        return (offset - normalDistance * normal_).squaredNorm() <= radiusSquared_;
    }

    const std::string& name() const { return name_; }
    const Vec3& point() const { return point_; }
    const Vec3& outwardNormal() const { return normal_; }

    std::uint64_t exitedCount = 0;  ///< particles removed through this outlet
    double exitedMass = 0.0;        ///< their mass [kg]

private:
    std::string name_;
    Vec3 point_ = Vec3::Zero();
    Vec3 normal_ = Vec3::UnitX();
    double radiusSquared_ = infinity;
};

} // namespace dem
} // namespace pneuBend
