#pragma once
// Shared set-up for the DEM core unit tests: base-case materials and simple wall surfaces.

#include "pneuBendDEM/ContactFormulas.hpp"
#include "pneuBendDEM/DEMSystem.hpp"
#include "pneuBendDEM/PipeSurface.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace demTest {

using namespace pneuBend::dem;

/// Settings without gravity unless given.
inline DEMSettings settingsWithGravity(const Vec3& gravity)
{
    DEMSettings settings;
    settings.gravity = gravity;
    settings.reserveParticles = 64;
    return settings;
}

/// Base-case particle material 0 and steel wall material 0 with the given pair properties.
inline void setMaterials(DEMSystem& dem, const InteractionProperties& particleParticle,
                         const InteractionProperties& particleWall,
                         const ElasticMaterial& wall = baseCase::steelWall())
{
    dem.materials().addParticleMaterial(baseCase::particleMaterial());
    dem.materials().addWallMaterial("wall", wall);
    dem.materials().setParticleParticle(0, 0, particleParticle);
    dem.materials().setParticleWall(0, 0, particleWall);
    dem.materials().finalise();
}

inline InteractionProperties interaction(double restitution, double slidingFriction, double rollingFriction)
{
    InteractionProperties p;
    p.restitution = restitution;
    p.slidingFriction = slidingFriction;
    p.rollingFriction = rollingFriction;
    return p;
}

/// Rectangle origin + s u + t v (s, t in [0, 1]) split into nu x nv quads; the face normals
/// point away from `fluidSide` (OpenFOAM convention: out of the domain).
inline SurfaceMesh planeSurface(const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv,
                                const Vec3& fluidSide, int patch = 0)
{
    SurfaceMesh mesh;
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            mesh.points.push_back(origin + (double(i) / nu) * u + (double(j) / nv) * v);
        }
    }
    const bool flip = u.cross(v).dot(fluidSide) > 0.0;
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const int a = j * (nu + 1) + i;
            std::vector<int> face{a, a + 1, a + nu + 2, a + nu + 1};
            if (flip) face = {a, a + nu + 1, a + nu + 2, a + 1};
            mesh.faces.push_back(face);
            mesh.facePatch.push_back(patch);
        }
    }
    return mesh;
}

/// Closed box [lo, hi], fluid inside, n x n quads per side.
inline SurfaceMesh boxSurface(const Vec3& lo, const Vec3& hi, int n)
{
    SurfaceMesh box;
    const Vec3 d = hi - lo;
    const Vec3 ex(d.x(), 0, 0), ey(0, d.y(), 0), ez(0, 0, d.z());
    box.append(planeSurface(lo, ex, ez, n, n, Vec3::UnitY()));
    box.append(planeSurface(lo + ey, ex, ez, n, n, -Vec3::UnitY()));
    box.append(planeSurface(lo, ey, ez, n, n, Vec3::UnitX()));
    box.append(planeSurface(lo + ex, ey, ez, n, n, -Vec3::UnitX()));
    box.append(planeSurface(lo, ex, ey, n, n, Vec3::UnitZ()));
    box.append(planeSurface(lo + ez, ex, ey, n, n, -Vec3::UnitZ()));
    return box;
}

/// 90 degree mitre: a horizontal pipe (-L < x, axis y = z = 0) meeting a vertical pipe
/// (axis x = z = 0, y < L) in the plane x + y = 0; nTheta facets, nAxial segments each.
inline SurfaceMesh mitreBend(double pipeRadius, double length, int nTheta, int nAxial)
{
    SurfaceMesh mesh;
    auto addPipe = [&](bool horizontal) {
        const int base = static_cast<int>(mesh.points.size());
        for (int k = 0; k <= nAxial; ++k) {
            const double s = static_cast<double>(k) / nAxial;
            for (int j = 0; j < nTheta; ++j) {
                const double phi = 2.0 * pi * (j + 0.5) / nTheta;
                const double c = pipeRadius * std::cos(phi), sn = pipeRadius * std::sin(phi);
                if (horizontal) {  // point (x, c, sn), x from -L to -c (mitre)
                    mesh.points.emplace_back(-length + s * (-c + length), c, sn);
                } else {  // point (-c, y, sn), y from c (mitre) to L
                    mesh.points.emplace_back(-c, c + s * (length - c), sn);
                }
            }
        }
        for (int k = 0; k < nAxial; ++k) {
            for (int j = 0; j < nTheta; ++j) {
                const int a = base + k * nTheta + j, b = base + k * nTheta + (j + 1) % nTheta;
                std::vector<int> face{a, b, b + nTheta, a + nTheta};
                // Orient outward: compare with the direction from the pipe axis.
                const Vec3 centroid = 0.25 * (mesh.points[a] + mesh.points[b] + mesh.points[b + nTheta] +
                                              mesh.points[a + nTheta]);
                const Vec3 axisPoint = horizontal ? Vec3(centroid.x(), 0, 0) : Vec3(0, centroid.y(), 0);
                const Vec3 normal = (mesh.points[b] - mesh.points[a]).cross(mesh.points[a + nTheta] - mesh.points[a]);
                if (normal.dot(centroid - axisPoint) < 0.0) face = {a, a + nTheta, b + nTheta, b};
                mesh.faces.push_back(face);
                mesh.facePatch.push_back(horizontal ? 0 : 1);
            }
        }
    };
    addPipe(true);
    addPipe(false);
    return mesh;
}

inline void addSurface(DEMSystem& dem, const SurfaceMesh& mesh)
{
    dem.walls().addSurface(mesh.points, mesh.faces, mesh.facePatch, true);
}

inline double baseMass(double radius) { return formulas::sphereMass(radius, 1123.0); }

/// E* of a base-case particle against the steel wall, and particle-particle.
inline double wallEffectiveModulus()
{
    const ElasticMaterial p = baseCase::particleMaterial().elastic;
    const ElasticMaterial w = baseCase::steelWall();
    return formulas::effectiveYoungsModulus(p.youngsModulus(), p.poissonRatio, w.youngsModulus(), w.poissonRatio);
}
inline double particleEffectiveModulus()
{
    const ElasticMaterial p = baseCase::particleMaterial().elastic;
    return formulas::effectiveYoungsModulus(p.youngsModulus(), p.poissonRatio, p.youngsModulus(), p.poissonRatio);
}

} // namespace demTest
