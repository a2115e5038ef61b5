// The DEM core on the wall patches of the tutorials' blockMesh bend meshes:
// R/D = 1 (baseCaseA) and the mitre R/D = 0 (verificationCaseB). The meshes are named
// by PNEUBEND_TEST_MESH_R1 / PNEUBEND_TEST_MESH_R0 (a case folder or its
// constant/polyMesh, ascii); unset: the tests skip (tests/cases/dem_wallMeshes.sh
// makes the meshes and sets them).
//
// Geometry (tutorials): D = 0.05 m; horizontal pipe on y = z = 0 from x = -0.5 to 0;
// R/D = 1: bend centre (0, 0.05, 0), vertical pipe on x = 0.05, z = 0 from y = 0.05 up;
// mitre: vertical pipe on x = z = 0, the two pipes meet in the plane x + y = 0.

#include "FoamPolyMeshReader.hpp"
#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>

using namespace demTest;

namespace {

constexpr double pipeRadius = 0.025;
constexpr double radius = baseCase::meanRadius;  // 1.4 mm
constexpr double g = 9.81;

enum class Bend { r1, r0 };

const char* variable(Bend bend) { return bend == Bend::r1 ? "PNEUBEND_TEST_MESH_R1" : "PNEUBEND_TEST_MESH_R0"; }

/// The polyMesh folder named by the variable, or "" if unset.
std::string polyMeshDir(Bend bend)
{
    const char* value = std::getenv(variable(bend));
    if (!value || !*value) return "";
    const std::string dir(value);
    if (std::ifstream(dir + "/constant/polyMesh/boundary")) return dir + "/constant/polyMesh";
    return dir;
}

#define SKIP_WITHOUT_MESH(bend)                                                           \
    if (polyMeshDir(bend).empty()) GTEST_SKIP() << variable(bend) << " not set (no mesh)"

/// Distance of x from the pipe axis curve (R/D = 1), or, for the mitre, from the axis of
/// the leg on whose side of the mitre plane x lies (the mitre pipe is exactly the union
/// of {x + y <= 0, y^2 + z^2 <= R^2} and {x + y >= 0, x^2 + z^2 <= R^2}).
double axisDistance(Bend bend, const Vec3& x)
{
    if (bend == Bend::r0) return x.x() + x.y() < 0.0 ? std::hypot(x.y(), x.z()) : std::hypot(x.x(), x.z());
    auto segment = [&x](const Vec3& a, const Vec3& b) {
        const Vec3 ab = b - a;
        const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        return (x - (a + s * ab)).norm();
    };
    double d = std::min(segment(Vec3(-0.5, 0, 0), Vec3(0, 0, 0)), segment(Vec3(0.05, 0.05, 0), Vec3(0.05, 1.05, 0)));
    const Vec3 q = x - Vec3(0, 0.05, 0);
    if (q.x() >= 0.0 && q.y() <= 0.0) d = std::min(d, std::hypot(std::hypot(q.x(), q.y()) - 0.05, q.z()));
    return d;
}

std::unique_ptr<DEMSystem> makeSystem(Bend bend, const Vec3& gravity,
                                      const InteractionProperties& wall = baseCase::particleWall())
{
    auto dem = std::make_unique<DEMSystem>(settingsWithGravity(gravity));
    setMaterials(*dem, baseCase::particleParticle(), wall);
    const pneuBendTest::FoamPatchSurface surface = pneuBendTest::readFoamPatch(polyMeshDir(bend), "wall");
    dem->walls().addSurface(surface.points, surface.faces, std::vector<int>(surface.faces.size(), 0), true);
    return dem;
}

const char* name(Bend bend) { return bend == Bend::r1 ? "R/D = 1" : "R/D = 0"; }

// ---------------------------------------------------------------------------------------

/// The reader: every wall point lies on the pipe surface of the stated geometry
/// (|axis distance - D/2| < 1e-6 m: blockMesh projects the wall points onto the
/// cylinders/torus, written with 10 significant digits).
void wallPointsOnPipe(Bend bend)
{
    const pneuBendTest::FoamPatchSurface surface = pneuBendTest::readFoamPatch(polyMeshDir(bend), "wall");
    ASSERT_GT(surface.faces.size(), 100u);
    double worst = 0.0;
    for (const Vec3& p : surface.points) worst = std::max(worst, std::abs(axisDistance(bend, p) - pipeRadius));
    std::cout << name(bend) << ": " << surface.faces.size() << " wall faces, " << surface.points.size()
              << " points, max |axis distance - D/2| = " << worst << " m\n";
    EXPECT_LT(worst, 1e-6);
}

/// Test 1: resting at the bottom of the horizontal pipe (x = -0.25) under gravity,
/// dropped from 0.1 mm: ONE wall contact with the core's static Hertz overlap
/// (3 m g / (4 E* sqrt(r)))^(2/3), R* = r, within 2 %. The facets are flat, so the
/// core's flat-wall formula is the exact model answer on a facet; the O-grid's bottom
/// may be a facet edge (a shallow V of two facets merged into one contact: 1 % in
/// FacetedWallTest), hence 2 %. (The real curved pipe, R* = r/(1 - r/R_pipe), would
/// give 1.9 % less: the faceted wall deliberately does not model that.) A doubled
/// contact at an edge would be 37 % off.
void restingAtBottom(Bend bend)
{
    auto dem = makeSystem(bend, Vec3(0, -g, 0));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(-0.25, -pipeRadius + radius + 1e-4, 0);
    dem->addParticle(p);
    dem->run(1e-6, 40000);
    const double expected = formulas::hertzStaticOverlap(baseMass(radius) * g, radius, wallEffectiveModulus());
    const Vec3 x = dem->particles().position[0];
    const double overlap = radius - dem->walls().distanceToNearestFacet(x, radius);
    std::cout << name(bend) << " resting: overlap/Hertz " << overlap / expected << ", contacts "
              << int(dem->wallContactCount()[0]) << ", z " << x.z() << "\n";
    EXPECT_EQ(dem->wallContactCount()[0], 1);
    EXPECT_NEAR(overlap / expected, 1.0, 0.02);
    EXPECT_TRUE(dem->checkState().healthy) << dem->checkState().summary();
}

/// Test 2a: a cloud of 40 particles, random non-overlapping positions in the last 0.15 m
/// of the horizontal pipe, random velocities up to 15 m/s, gravity, 0.05 s at dt = 1e-6:
/// none lost, healthy state, every centre inside the pipe (axis distance < D/2 - r/2:
/// a touching centre is at D/2 - r + overlap, overlap << r/2).
void randomCloudStaysInside(Bend bend)
{
    auto dem = makeSystem(bend, Vec3(0, -g, 0));
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<Vec3> positions;
    while (positions.size() < 40) {
        const Vec3 x(-0.075 + 0.075 * uniform(random), pipeRadius * uniform(random), pipeRadius * uniform(random));
        if (std::hypot(x.y(), x.z()) > pipeRadius - 1.5 * radius) continue;
        bool free = true;
        for (const Vec3& y : positions) free = free && (x - y).norm() > 2.2 * radius;
        if (!free) continue;
        positions.push_back(x);
        ParticleInit p;
        p.radius = radius;
        p.position = x;
        Vec3 v;
        do v = Vec3(uniform(random), uniform(random), uniform(random));
        while (v.norm() > 1.0 || v.norm() < 1e-3);
        p.velocity = 15.0 * v;
        dem->addParticle(p);
    }
    double worst = 0.0;
    for (int k = 0; k < 50000; ++k) {
        dem->step(1e-6);
        const ParticleStore& particles = dem->particles();
        for (std::size_t i = 0; i < particles.size(); ++i) {
            worst = std::max(worst, axisDistance(bend, particles.position[i]));
        }
    }
    const MassAccount account = dem->massAccount();
    std::cout << name(bend) << " cloud: max axis distance " << worst << " (bound " << pipeRadius - 0.5 * radius
              << "), in domain " << account.inDomainCount << ", lost " << account.lostCount << "\n";
    EXPECT_EQ(account.lostCount, 0u);
    EXPECT_EQ(account.inDomainCount, 40u);
    EXPECT_TRUE(dem->checkState().healthy) << dem->checkState().summary();
    EXPECT_LT(worst, pipeRadius - 0.5 * radius);
}

} // namespace

TEST(WallMeshR1, WallPointsOnPipe) { SKIP_WITHOUT_MESH(Bend::r1); wallPointsOnPipe(Bend::r1); }
TEST(WallMeshR0, WallPointsOnPipe) { SKIP_WITHOUT_MESH(Bend::r0); wallPointsOnPipe(Bend::r0); }
TEST(WallMeshR1, RestingAtBottomHasHertzOverlapAndOneContact) { SKIP_WITHOUT_MESH(Bend::r1); restingAtBottom(Bend::r1); }
TEST(WallMeshR0, RestingAtBottomHasHertzOverlapAndOneContact) { SKIP_WITHOUT_MESH(Bend::r0); restingAtBottom(Bend::r0); }
TEST(WallMeshR1, RandomCloudStaysInside) { SKIP_WITHOUT_MESH(Bend::r1); randomCloudStaysInside(Bend::r1); }
TEST(WallMeshR0, RandomCloudStaysInside) { SKIP_WITHOUT_MESH(Bend::r0); randomCloudStaysInside(Bend::r0); }
