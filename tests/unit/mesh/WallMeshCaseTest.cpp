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

/// Test 3: pushed into the outer corner by an external force F = 2 m g (no gravity),
/// starting 50 um off both walls, 30 ms: the mitre's outer corner at (D/2, -D/2, 0),
/// where the horizontal pipe's bottom meets the vertical pipe's outer wall at 90 deg,
/// is concave: TWO wall contacts; on R/D = 1 the same push (radially out at the bend's
/// 45 deg point) meets a smooth wall: ONE contact. In both the wall forces balance F
/// to 1e-3 of |F| once at rest (speed < 1 mm/s).
void cornerPush(Bend bend)
{
    auto dem = makeSystem(bend, Vec3::Zero());
    const Vec3 out = Vec3(1, -1, 0).normalized();
    ParticleInit p;
    p.radius = radius;
    const double gap = 5e-5;
    if (bend == Bend::r0) {
        p.position = Vec3(pipeRadius - radius - gap, -pipeRadius + radius + gap, 0);
    } else {
        p.position = Vec3(0, 0.05, 0) + (0.05 + pipeRadius - radius - gap) * out;
    }
    dem->addParticle(p);
    const Vec3 force = 2.0 * baseMass(radius) * g * out;
    dem->setExternalForceFunctor([force](const ParticleStore&, std::size_t, double) { return force; });
    dem->run(1e-6, 30000);
    const Vec3 wallForce = dem->particles().contactForce[0];
    const double speed = dem->particles().velocity[0].norm();
    std::cout << name(bend) << " corner push: contacts " << int(dem->wallContactCount()[0]) << ", |F_wall + F|/|F| "
              << (wallForce + force).norm() / force.norm() << ", speed " << speed << "\n";
    EXPECT_EQ(dem->wallContactCount()[0], bend == Bend::r0 ? 2 : 1);
    EXPECT_LT(speed, 1e-3);
    EXPECT_LT((wallForce + force).norm(), 1e-3 * force.norm());
    EXPECT_EQ(dem->massAccount().lostCount, 0u);
}

} // namespace

TEST(WallMeshR1, WallPointsOnPipe) { SKIP_WITHOUT_MESH(Bend::r1); wallPointsOnPipe(Bend::r1); }
TEST(WallMeshR0, WallPointsOnPipe) { SKIP_WITHOUT_MESH(Bend::r0); wallPointsOnPipe(Bend::r0); }
TEST(WallMeshR1, RestingAtBottomHasHertzOverlapAndOneContact) { SKIP_WITHOUT_MESH(Bend::r1); restingAtBottom(Bend::r1); }
TEST(WallMeshR0, RestingAtBottomHasHertzOverlapAndOneContact) { SKIP_WITHOUT_MESH(Bend::r0); restingAtBottom(Bend::r0); }
TEST(WallMeshR1, RandomCloudStaysInside) { SKIP_WITHOUT_MESH(Bend::r1); randomCloudStaysInside(Bend::r1); }
TEST(WallMeshR0, RandomCloudStaysInside) { SKIP_WITHOUT_MESH(Bend::r0); randomCloudStaysInside(Bend::r0); }

/// Test 2b (R/D = 1): a particle launched at 10 m/s along the horizontal pipe 20 um above
/// its bottom (the bend's outer side), no gravity, base-case wall friction, 30 ms.
/// The mesh's bend has ~10 cells along its 90 deg (bendCellSizeByD 0.16), i.e. concave
/// kinks of about 9 deg: the particle does not slide continuously but skips from facet
/// to facet, hitting each at ~ v sin(9 deg) (observed: in contact ~20 % of the steps).
/// Over the bend angles 10..80 deg: at most ONE contact at any time (no doubled contact
/// at facet edges), the time-mean normal force is the centripetal force m v^2 / rho
/// (rho = distance of the centre from the bend centre) within 10 % (impulse balance of
/// the polygonal path; the phase limits cut through single impacts, ~7 in the phase),
/// and the peak stays below the Hertz impact peak at the kink approach speed
/// 10 m/s sin(90/10 deg) plus the mean centripetal force: the inherent kick of a 9 deg
/// kink (a max/mean < 1.5 bound would need a finer bend mesh). It stays inside
/// (axis distance < D/2 - r/2) and is not lost.
TEST(WallMeshR1, SlidingAlongBendOuterWallHasNoForceSpikes)
{
    SKIP_WITHOUT_MESH(Bend::r1);
    auto dem = makeSystem(Bend::r1, Vec3::Zero());
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(-0.05, -pipeRadius + radius + 2e-5, 0);
    p.velocity = Vec3(10.0, 0, 0);
    dem->addParticle(p);
    const double m = baseMass(radius);
    double forceSum = 0.0, centripetalSum = 0.0, peak = 0.0, worst = 0.0;
    int samples = 0, maxContacts = 0;
    for (int k = 0; k < 30000; ++k) {
        dem->step(1e-6);
        const Vec3& x = dem->particles().position[0];
        worst = std::max(worst, axisDistance(Bend::r1, x));
        const Vec3 q = x - Vec3(0, 0.05, 0);
        const double angle = std::atan2(q.x(), -q.y()) * 180.0 / pi;
        if (angle < 10.0 || angle > 80.0) continue;
        const Vec3 v = dem->particles().velocity[0];
        const double rho = std::hypot(q.x(), q.y());
        const double vPlane = std::hypot(v.x(), v.y());
        const double force = dem->wallNormalForce()[0];
        forceSum += force;
        centripetalSum += m * vPlane * vPlane / rho;
        peak = std::max(peak, force);
        maxContacts = std::max<int>(maxContacts, dem->wallContactCount()[0]);
        ++samples;
    }
    ASSERT_GT(samples, 1000);
    const double mean = forceSum / samples, centripetal = centripetalSum / samples;
    std::cout << "R/D = 1 sliding: " << samples << " steps on the bend, mean normal force " << mean
              << " N, centripetal " << centripetal << " N, peak/mean " << peak / mean << ", max axis distance "
              << worst << ", speed at end " << dem->particles().velocity[0].norm() << "\n";
    EXPECT_EQ(maxContacts, 1);
    const double kinkSpeed = 10.0 * std::sin(0.5 * pi / 10.0);
    const double kinkPeak = formulas::hertzForce(radius, wallEffectiveModulus(),
                                                 formulas::hertzPeakOverlap(m, radius, wallEffectiveModulus(), kinkSpeed));
    std::cout << "  peak " << peak << " N, bound (kink impact + centripetal) " << kinkPeak + centripetal << " N\n";
    EXPECT_NEAR(mean / centripetal, 1.0, 0.10);
    EXPECT_LT(peak, kinkPeak + centripetal);
    EXPECT_LT(worst, pipeRadius - 0.5 * radius);
    EXPECT_EQ(dem->massAccount().lostCount, 0u);
    EXPECT_TRUE(dem->checkState().healthy) << dem->checkState().summary();
}

TEST(WallMeshR0, OuterMitreCornerGivesTwoContacts) { SKIP_WITHOUT_MESH(Bend::r0); cornerPush(Bend::r0); }
TEST(WallMeshR1, SmoothBendOuterWallGivesOneContact) { SKIP_WITHOUT_MESH(Bend::r1); cornerPush(Bend::r1); }

