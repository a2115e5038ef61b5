#pragma once
// Shared set-up of the stability-map programs: the base-case materials of the reference
// study (Material.hpp, baseCase::) and a flat floor y = 0 with the gas side above.

#include "pneuBendDEM/ContactFormulas.hpp"
#include "pneuBendDEM/DEMSystem.hpp"
#include "pneuBendDEM/TimeStepCheck.hpp"

#include <vector>

namespace stabilityMap {

using namespace pneuBend::dem;

/// Smallest particle radius of the base case (1.4 +- 0.25 mm): the guard's particle [m].
constexpr double smallestRadius = baseCase::meanRadius - baseCase::radiusSpread;

/// A system without gravity unless given, with the base-case particle material 0 and the
/// steel wall material 0, particle-particle and particle-wall pairs as in the base case.
inline DEMSettings settingsWithGravity(const Vec3& gravity)
{
    DEMSettings settings;
    settings.gravity = gravity;
    settings.reserveParticles = 16;
    return settings;
}

inline void setBaseMaterials(DEMSystem& dem)
{
    dem.materials().addParticleMaterial(baseCase::particleMaterial());
    dem.materials().addWallMaterial("steel", baseCase::steelWall());
    dem.materials().setParticleParticle(0, 0, baseCase::particleParticle());
    dem.materials().setParticleWall(0, 0, baseCase::particleWall());
    dem.materials().finalise();
}

/// The floor y = 0, 0.2 m x 0.2 m about the origin in 4 x 4 quads; face normals point
/// out of the domain (-y), the OpenFOAM convention WallMesh expects.
inline void addFloor(DEMSystem& dem)
{
    const int divisions = 4;
    const double half = 0.1, size = 2.0 * half;
    std::vector<Vec3> points;
    std::vector<std::vector<int>> faces;
    std::vector<int> facePatch;
    for (int j = 0; j <= divisions; ++j) {
        for (int i = 0; i <= divisions; ++i) {
            points.emplace_back(-half + size * i / divisions, 0.0, -half + size * j / divisions);
        }
    }
    for (int j = 0; j < divisions; ++j) {
        for (int i = 0; i < divisions; ++i) {
            const int a = j * (divisions + 1) + i;
            faces.push_back({a, a + 1, a + divisions + 2, a + divisions + 1});
            facePatch.push_back(0);
        }
    }
    dem.walls().addSurface(points, faces, facePatch, true);
}

/// E* of two base-case particles and of a base-case particle against the steel wall.
inline double particleParticleModulus()
{
    const ElasticMaterial p = baseCase::particleMaterial().elastic;
    return formulas::effectiveYoungsModulus(p.youngsModulus(), p.poissonRatio, p.youngsModulus(), p.poissonRatio);
}
inline double particleWallModulus()
{
    const ElasticMaterial p = baseCase::particleMaterial().elastic;
    const ElasticMaterial w = baseCase::steelWall();
    return formulas::effectiveYoungsModulus(p.youngsModulus(), p.poissonRatio, w.youngsModulus(), w.poissonRatio);
}

inline double rayleighTime(double radius)
{
    const ParticleMaterial p = baseCase::particleMaterial();
    return formulas::rayleighTime(radius, p.density, p.elastic.shearModulus, p.elastic.poissonRatio);
}

inline const char* statusName(TimeStepReport::Status status)
{
    return status == TimeStepReport::Status::ok ? "ok" : status == TimeStepReport::Status::warning ? "warning" : "error";
}

} // namespace stabilityMap
