#include "pneuBendDEM/PipeSurface.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace pneuBend {
namespace dem {

void SurfaceMesh::append(const SurfaceMesh& other)
{
    const int offset = static_cast<int>(points.size());
    points.insert(points.end(), other.points.begin(), other.points.end());
    for (const auto& face : other.faces) {
        std::vector<int> shifted(face);
        for (int& v : shifted) v += offset;
        faces.push_back(shifted);
    }
    facePatch.insert(facePatch.end(), other.facePatch.begin(), other.facePatch.end());
}

std::vector<CentrelineStation> straightCentreline(const Vec3& start, const Vec3& direction, int segments)
{
    requireInRange("segments", segments, 1, 1e9, true, true);
    std::vector<CentrelineStation> stations;
    const Vec3 tangent = direction.normalized();
    for (int k = 0; k <= segments; ++k) {
        stations.push_back({start + (static_cast<double>(k) / segments) * direction, tangent});
    }
    return stations;
}

std::vector<CentrelineStation> arcCentreline(const Vec3& curvatureCentre, const Vec3& start, const Vec3& axis,
                                             double angle, int segments)
{
    requireInRange("segments", segments, 1, 1e9, true, true);
    std::vector<CentrelineStation> stations;
    const Vec3 unitAxis = axis.normalized();
    const Vec3 arm = start - curvatureCentre;
    for (int k = 0; k <= segments; ++k) {
        const double a = angle * static_cast<double>(k) / segments;
        const Eigen::AngleAxisd rotation(a, unitAxis);
        const Vec3 rotatedArm = rotation * arm;
        stations.push_back({curvatureCentre + rotatedArm, unitAxis.cross(rotatedArm).normalized()});
    }
    return stations;
}

SurfaceMesh sweptPipe(const std::vector<CentrelineStation>& stations, double radius, int nTheta, int patch,
                      const Vec3& referenceNormal, double angleOffset)
{
    requirePositive("pipe.radius", radius);
    requireInRange("pipe.nTheta", nTheta, 3, 1e9, true, true);
    SurfaceMesh mesh;
    Vec3 frameA = (referenceNormal - referenceNormal.dot(stations.front().tangent) * stations.front().tangent);
    if (!(frameA.norm() > 0.0)) throw InvalidParameter("pipe.referenceNormal", "parallel to the centreline");
    frameA.normalize();
    Vec3 previousTangent = stations.front().tangent;
    for (const CentrelineStation& station : stations) {
        // Parallel transport of the frame: rotate by the tangent change.
        const Vec3 t = station.tangent.normalized();
        const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(previousTangent, t);
        frameA = (turn * frameA);
        frameA = (frameA - frameA.dot(t) * t).normalized();
        previousTangent = t;
        const Vec3 frameB = t.cross(frameA);
        for (int j = 0; j < nTheta; ++j) {
            const double phi = angleOffset + 2.0 * pi * j / nTheta;
            mesh.points.push_back(station.point + radius * (std::cos(phi) * frameA + std::sin(phi) * frameB));
        }
    }
    for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
        for (int j = 0; j < nTheta; ++j) {
            const int a = static_cast<int>(k) * nTheta + j;
            const int b = static_cast<int>(k) * nTheta + (j + 1) % nTheta;
            const int c = b + nTheta;
            const int d = a + nTheta;
            // (b-a) is along +phi, (d-a) along +t: e_phi x t = e_r, so (a, b, c, d) has an
            // outward normal (checked by a unit test).
            mesh.faces.push_back({a, b, c, d});
            mesh.facePatch.push_back(patch);
        }
    }
    return mesh;
}

} // namespace dem
} // namespace pneuBend
