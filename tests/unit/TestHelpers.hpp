#pragma once
// Shared set-up for the DEM core unit tests: base-case materials and simple wall surfaces.

#include "pneuBendDEM/ContactFormulas.hpp"
#include "pneuBendDEM/DEMSystem.hpp"
#include "pneuBendDEM/PipeSurface.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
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

/// The wall tests' long random run: 150 particles of `radius` in a harmonic trap (omega 300
/// rad/s) whose centre moves every 10000 steps from the bend's middle on the centre line to
/// half a radius behind the outer wall (mitre: the outer corner), the inner wall (mitre: the
/// inner ridge) and the side wall, pressing the particles onto it, velocities redrawn (8 m/s,
/// random directions) every 5000 steps, pair contacts and the DEM's own gravity: they hit
/// every part of the wall at all angles, until more than 1e6 wall contacts (contact-steps).
/// Placed at least `clearance` clear of `geometry`'s exact pipe; `outside(x)` counts a centre
/// outside the pipe (every 10 steps).
struct RandomWallRun {
    std::uint64_t wallContacts = 0;
    int steps = 0, outside = 0, maxContacts = 0;
};
template <class Outside>
RandomWallRun throwParticlesAtTheWall(DEMSystem& dem, const BendPipeGeometry& geometry, double radius,
                                      double clearance, Outside&& outside)
{
    const double R = geometry.bendRadius, pipeRadius = geometry.pipeRadius;
    const bool mitre = R == 0.0;
    const Vec3 middle = !mitre ? Vec3(R * std::sin(pi / 4), R - R * std::cos(pi / 4), 0) : Vec3::Zero();
    const Vec3 outward = Vec3(1, -1, 0).normalized();  // from the middle to the outer wall / corner
    const double toWall = !mitre ? pipeRadius : std::sqrt(2.0) * pipeRadius;
    const std::vector<Vec3> trapCentres{middle, middle + 1.5 * toWall * outward, middle - 1.5 * toWall * outward,
                                        middle + Vec3(0, 0, 1.5 * pipeRadius)};
    const BendPipeSurface exact(geometry);
    Vec3 centre = middle;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<ParticleInit> inits;
    while (inits.size() < 150) {
        ParticleInit p;
        p.radius = radius;
        p.position = centre + 0.02 * Vec3(unit(random), unit(random), unit(random));
        if (outside(p.position) || exact.distanceToWall(p.position) < radius + clearance) continue;
        bool free = true;
        for (const ParticleInit& q : inits) free = free && (q.position - p.position).norm() > 2 * radius;
        if (free) inits.push_back(p);
    }
    dem.addParticles(inits);
    const double omegaSquared = 300.0 * 300.0;
    dem.setExternalForceFunctor([&](const ParticleStore& particles, std::size_t i, double) {
        return Vec3(-particles.mass[i] * omegaSquared * (particles.position[i] - centre));
    });
    RandomWallRun run;
    for (; run.steps < 400000 && run.wallContacts < 1000000; ++run.steps) {
        const int step = run.steps;
        if (step % 10000 == 0) centre = trapCentres[static_cast<std::size_t>(step / 10000) % trapCentres.size()];
        if (step % 5000 == 0) {
            for (std::size_t i = 0; i < dem.particles().ownedCount(); ++i) {
                Vec3 direction(unit(random), unit(random), unit(random));
                dem.particles().velocity[i] = 8.0 * direction.normalized();
            }
        }
        dem.step(1e-6);
        for (std::size_t i = 0; i < dem.particles().ownedCount(); ++i) {
            run.wallContacts += dem.wallContactCount()[i];
            run.maxContacts = std::max<int>(run.maxContacts, dem.wallContactCount()[i]);
        }
        if (step % 10 == 0) {
            for (std::size_t i = 0; i < dem.particles().ownedCount(); ++i) {
                if (outside(dem.particles().position[i])) ++run.outside;
            }
        }
    }
    dem.setExternalForceFunctor(nullptr);
    return run;
}

/// What the long random run must give (gtest expectations): more than 1e6 wall contacts, not
/// one particle lost or outside, all 150 still there, a healthy state.
inline void expectNothingLeftTheWall(const DEMSystem& dem, const RandomWallRun& run)
{
    EXPECT_GE(run.wallContacts, 1000000u);
    EXPECT_EQ(dem.massAccount().lostCount, 0u);
    EXPECT_EQ(dem.particles().ownedCount(), 150u);
    EXPECT_EQ(run.outside, 0);
    EXPECT_TRUE(dem.checkState().healthy) << dem.checkState().summary();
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

/// A base-case particle of the radius placed on the bottom of a horizontal pipe of the
/// radius along x (axis y = z = 0) at x, at the static Hertz overlap under gravity g, left
/// for 50 ms at the DEM step 1e-6 s; the distance its centre moved [m] (gtest
/// expectations: still one wall contact, nothing lost).
inline double restOnThePipeBottom(DEMSystem& dem, double x, double radius, double pipeRadius, double g)
{
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(x, -pipeRadius + radius -
                             formulas::hertzStaticOverlap(baseMass(radius) * g, radius, wallEffectiveModulus()), 0);
    dem.addParticle(p);
    dem.run(1e-6, 50000);
    EXPECT_EQ(dem.wallContactCount()[0], 1);
    EXPECT_EQ(dem.massAccount().lostCount, 0u);
    return (dem.particles().position[0] - p.position).norm();
}

} // namespace demTest
