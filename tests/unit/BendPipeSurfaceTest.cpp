// The exact bend-pipe wall (BendPipeSurface.hpp): its wall points against a brute-force
// search over the surface, and the DEM on it: sliding along the R/D = 1 bend's outer wall
// (continuous contact, normal force = centripetal + gravity), resting at the bend and in
// the mitre's corner, a long random run that must not lose a particle through the wall,
// and the wear recorded on the CFD wall faces nearest the contacts.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <random>

using namespace demTest;

namespace {

constexpr double pipeRadius = 0.025;  // D = 0.05 m, the tutorials'
constexpr double radius = baseCase::meanRadius;
constexpr double g = 9.81;

BendPipeGeometry bendGeometry(double RbyD)
{
    BendPipeGeometry geometry;
    geometry.pipeRadius = pipeRadius;
    geometry.bendRadius = RbyD * 2.0 * pipeRadius;
    geometry.inletLength = 0.2;
    geometry.outletLength = 0.2;
    return geometry;
}

std::unique_ptr<DEMSystem> makeSystem(const BendPipeGeometry& geometry, const Vec3& gravity,
                                      const InteractionProperties& wall = baseCase::particleWall())
{
    auto dem = std::make_unique<DEMSystem>(settingsWithGravity(gravity));
    setMaterials(*dem, baseCase::particleParticle(), wall);
    dem->useBendPipeSurface(geometry);
    return dem;
}

/// Points of the exact surface on a parameter grid (spacing about `spacing`), written
/// from the pipe's definition (bendGeometry.py), not from BendPipeSurface's projections.
std::vector<Vec3> sampleSurface(const BendPipeGeometry& geometry, double spacing, double extent)
{
    const double r = geometry.pipeRadius, R = geometry.bendRadius;
    const int around = static_cast<int>(2.0 * pi * r / spacing) + 1;
    std::vector<Vec3> points;
    auto circle = [&](const Vec3& centre, const Vec3& e1, const Vec3& e2, auto&& keep) {
        for (int k = 0; k < around; ++k) {
            const double phi = 2.0 * pi * k / around;
            const Vec3 p = centre + r * (std::cos(phi) * e1 + std::sin(phi) * e2);
            if (keep(p)) points.push_back(p);
        }
    };
    const int axial = static_cast<int>(extent / spacing) + 1;
    if (R == 0.0) {
        for (int k = 0; k <= axial; ++k) {
            const double s = -extent + 2.0 * extent * k / axial;
            circle(Vec3(s, 0, 0), Vec3::UnitY(), Vec3::UnitZ(), [](const Vec3& p) { return p.x() + p.y() <= 0.0; });
            circle(Vec3(0, s, 0), Vec3::UnitX(), Vec3::UnitZ(), [](const Vec3& p) { return p.x() + p.y() >= 0.0; });
        }
        return points;
    }
    auto all = [](const Vec3&) { return true; };
    for (int k = 0; k <= axial; ++k) {
        const double s = extent * k / axial;
        circle(Vec3(-s, 0, 0), Vec3::UnitY(), Vec3::UnitZ(), all);
        circle(Vec3(R, R + s, 0), Vec3::UnitX(), Vec3::UnitZ(), all);
    }
    const int bend = static_cast<int>(0.5 * pi * (R + r) / spacing) + 1;
    for (int k = 0; k <= bend; ++k) {
        const double t = 0.5 * pi * k / bend;
        const Vec3 centre(R * std::sin(t), R - R * std::cos(t), 0);
        circle(centre, Vec3(-std::sin(t), std::cos(t), 0), Vec3::UnitZ(), all);
    }
    return points;
}

/// Random points inside the pipe near the bend (by the side of the mitre plane / the bend
/// angle and the distance from the pipe's axis, written out here).
bool insidePipe(const BendPipeGeometry& geometry, const Vec3& x)
{
    const double r = geometry.pipeRadius, R = geometry.bendRadius;
    if (R == 0.0) return (x.x() + x.y() <= 0.0 ? std::hypot(x.y(), x.z()) : std::hypot(x.x(), x.z())) < r;
    // distance from the centre line: the nearest of the two straight axes and the arc
    auto segment = [&x](const Vec3& a, const Vec3& b) {
        const Vec3 ab = b - a;
        const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        return (x - (a + s * ab)).norm();
    };
    double d = std::min(segment(Vec3(-1, 0, 0), Vec3(0, 0, 0)), segment(Vec3(R, R, 0), Vec3(R, R + 1, 0)));
    const double angle = std::atan2(x.x(), R - x.y());
    if (angle >= 0.0 && angle <= 0.5 * pi) d = std::min(d, std::hypot(std::hypot(x.x(), x.y() - R) - R, x.z()));
    return d < r;
}

void wallPointsMatchBruteForce(double RbyD)
{
    const BendPipeGeometry geometry = bendGeometry(RbyD);
    const BendPipeSurface wall(geometry);
    const double spacing = 2.5e-4;
    const std::vector<Vec3> samples = sampleSurface(geometry, spacing, 0.15);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-0.06, 0.11);
    int tested = 0, ridge = 0, corners = 0;
    double worstAbove = 0.0, worstBelow = 0.0, worstOnSurface = 0.0;
    while (tested < 300) {
        const Vec3 x(coordinate(random), coordinate(random) - 0.04, 0.5 * coordinate(random) - 0.02);
        if (!insidePipe(geometry, x) || x.norm() > 0.1) continue;
        WallPoint points[BendPipeSurface::maxWallPoints];
        const int count = wall.nearbyWallPoints(x, infinity, points);
        ASSERT_GE(count, 1) << "inside point " << x.transpose() << " has no wall point";
        double brute = infinity;
        for (const Vec3& s : samples) brute = std::min(brute, (s - x).norm());
        // The nearest wall point: no sample nearer (beyond rounding), and the grid's nearest
        // sample at most one spacing farther (the grid covers the surface at that spacing)
        worstBelow = std::max(worstBelow, points[0].distance - brute);
        worstAbove = std::max(worstAbove, brute - points[0].distance);
        for (int c = 0; c < count; ++c) {
            EXPECT_NEAR((points[c].point - x).norm(), points[c].distance, 1e-12);
            EXPECT_NEAR(points[c].inwardNormal.dot(x - points[c].point), points[c].distance, 1e-12);
            double nearestSample = infinity;
            for (const Vec3& s : samples) nearestSample = std::min(nearestSample, (s - points[c].point).norm());
            worstOnSurface = std::max(worstOnSurface, nearestSample);
        }
        if (count == 2) ++corners;
        if (RbyD == 0.0 && std::abs(points[0].point.x() + points[0].point.y()) < 1e-12) ++ridge;
        EXPECT_NEAR(wall.distanceToWall(x), points[0].distance, 1e-15);
        ++tested;
    }
    std::cout << "R/D = " << RbyD << ": nearest wall point - brute force in [" << -worstAbove << ", " << worstBelow
              << "] m, wall points off the sampled surface <= " << worstOnSurface << " m; " << ridge
              << " on the mitre's edge, " << corners << " with two points\n";
    EXPECT_LT(worstBelow, 1e-12);
    EXPECT_LT(worstAbove, spacing);
    EXPECT_LT(worstOnSurface, std::sqrt(2.0) * spacing);
}

} // namespace

// Tolerances: the brute-force search is over surface samples every 0.25 mm: the nearest
// sample is at most one spacing farther than the exact nearest point, and none nearer
// (1e-12 m: rounding); the wall points lie within a grid cell's diagonal (sqrt(2) spacing)
// of a sample (next to the mitre's cut the samples beyond it are dropped).
TEST(BendPipeSurface, WallPointsOfTheBendMatchABruteForceSearch) { wallPointsMatchBruteForce(1.0); }
TEST(BendPipeSurface, WallPointsOfTheMitreMatchABruteForceSearch) { wallPointsMatchBruteForce(0.0); }

// The mitre: in the outer (concave) corner two wall points 90 deg apart; past the inner
// (convex) ridge one, on the cut edge, with the normal from the ridge; a centre below the
// horizontal pipe is behind the wall.
TEST(BendPipeSurface, MitreCornerHasTwoWallPointsAndRidgeOne)
{
    const BendPipeSurface wall(bendGeometry(0.0));
    WallPoint points[BendPipeSurface::maxWallPoints];
    const double d = 1e-3;
    ASSERT_EQ(wall.nearbyWallPoints(Vec3(pipeRadius - d, -pipeRadius + d, 0), 2 * d, points), 2);
    EXPECT_NEAR(points[0].distance, d, 1e-15);
    EXPECT_NEAR(points[1].distance, d, 1e-15);
    EXPECT_NEAR(std::abs(points[0].inwardNormal.dot(points[1].inwardNormal)), 0.0, 1e-15);
    const Vec3 pastRidge(-pipeRadius + d, pipeRadius - d, 0);
    ASSERT_EQ(wall.nearbyWallPoints(pastRidge, 2 * d, points), 1);
    EXPECT_NEAR((points[0].point - Vec3(-pipeRadius, pipeRadius, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(points[0].distance, std::sqrt(2.0) * d, 1e-12);
    EXPECT_EQ(wall.nearbyWallPoints(Vec3(0.01, -pipeRadius - 1e-4, 0), 2 * d, points), -1);
    EXPECT_FALSE(wall.contains(Vec3(0.01, -pipeRadius - 1e-4, 0)));
    EXPECT_THROW(BendPipeSurface({pipeRadius, 0.5 * pipeRadius, 0.1, 0.1}), InvalidParameter);
}

// A particle launched at 10 m/s along the bottom (the outer side) of the horizontal pipe,
// resting on it at the Hertz static overlap, gravity, base-case wall friction, slides and
// rolls round the R/D = 1 bend's outer wall. On the exact surface it stays in contact from
// the start to the bend exit (one contact at every step, no new onset: on the faceted
// mesh it re-impacts every facet, in contact ~20 % of the time, WallMeshCaseTest), and at
// every step on bend angles 10-80 deg its normal force is m v_t^2 / rho + m g cos(theta)
// (radial momentum balance; rho = distance of the centre from the centre of curvature,
// v_t its speed along the path) within 1 %: the radial oscillation excited at the bend
// entry (curvature step) is damped within a few contact times (~0.1 ms) of the 1.5 ms
// before 10 deg.
TEST(BendPipeWall, SlidingAlongTheOuterBendWallStaysInContactWithCentripetalForce)
{
    const BendPipeGeometry geometry = bendGeometry(1.0);
    const double R = geometry.bendRadius;
    auto dem = makeSystem(geometry, Vec3(0, -g, 0));
    const double m = baseMass(radius);
    ParticleInit p;
    p.radius = radius;
    const double staticOverlap = formulas::hertzStaticOverlap(m * g, radius, wallEffectiveModulus());
    p.position = Vec3(-0.03, -pipeRadius + radius - staticOverlap, 0);
    p.velocity = Vec3(10.0, 0, 0);
    dem->addParticle(p);
    int stepsToExit = 0, stepsOutOfContact = 0, maxContacts = 0, samples = 0;
    double worstDeviation = 0.0, meanRatio = 0.0;
    for (int k = 0; k < 40000; ++k) {
        dem->step(1e-6);
        const Vec3& x = dem->particles().position[0];
        const double theta = std::atan2(x.x(), R - x.y());
        if (theta > 0.5 * pi) break;
        ++stepsToExit;
        const int contacts = dem->wallContactCount()[0];
        maxContacts = std::max(maxContacts, contacts);
        if (contacts == 0) ++stepsOutOfContact;
        if (theta < 10.0 * pi / 180.0 || theta > 80.0 * pi / 180.0) continue;
        const Vec3 tangent(std::cos(theta), std::sin(theta), 0);
        const double rho = std::hypot(x.x(), x.y() - R);
        const double vt = dem->particles().velocity[0].dot(tangent);
        const double expected = m * vt * vt / rho + m * g * std::cos(theta);
        const double ratio = dem->wallNormalForce()[0] / expected;
        worstDeviation = std::max(worstDeviation, std::abs(ratio - 1.0));
        meanRatio += ratio;
        ++samples;
    }
    meanRatio /= std::max(samples, 1);
    const std::uint64_t onsets = dem->contactStatistics().regions.at(0).pwOnsets;
    std::cout << "R/D = 1 exact wall sliding: " << stepsToExit << " steps to the bend exit, " << stepsOutOfContact
              << " out of contact, " << onsets << " wall onsets; normal force / (m vt^2/rho + m g cos theta) on 10-80 deg: "
              << "mean " << meanRatio << ", worst deviation " << worstDeviation << " over " << samples << " steps\n";
    ASSERT_GT(samples, 5000);
    EXPECT_EQ(stepsOutOfContact, 0);
    EXPECT_EQ(maxContacts, 1);
    EXPECT_LE(onsets, 1u);
    EXPECT_LT(worstDeviation, 0.01);
    EXPECT_EQ(dem->massAccount().lostCount, 0u);
}

// Resting at the bend: a particle on the pipe bottom at the bend entry (R/D = 1: the seam
// of cylinder and torus, x = 0; 0.5 mm before it), in the mitre's horizontal pipe 0.1 mm
// from the vertical pipe's outer wall, all at the static overlap with base-case friction and
// rolling friction, do not move: over 50 ms the centre moves < 1e-9 m (the wall's tangent
// plane is horizontal there, so nothing drives a creep; 1e-9 m is 1e-6 of the radius and
// many orders above rounding, a facet kink's creep would be far larger).
TEST(BendPipeWall, RestingOnTheBottomAtTheBendDoesNotCreep)
{
    for (const auto& [RbyD, x] : std::vector<std::pair<double, double>>{
             {1.0, 0.0}, {1.0, -5e-4}, {0.0, pipeRadius - radius - 1e-4}}) {
        auto dem = makeSystem(bendGeometry(RbyD), Vec3(0, -g, 0));
        const double moved = restOnThePipeBottom(*dem, x, radius, pipeRadius, g);
        std::cout << "R/D = " << RbyD << " resting at x = " << x << ": moved " << moved << " m in 50 ms\n";
        EXPECT_LT(moved, 1e-9);
    }
}

// The mitre's outer corner with gravity tilted 30 deg towards +x: the particle settles in
// the corner with two contacts (bottom and outer wall) whose forces balance its weight
// within 1e-3 (the damped settling's residual after 30 ms) and comes to rest.
TEST(BendPipeWall, MitreOuterCornerHoldsTheParticleWithTwoContacts)
{
    const Vec3 gravity = g * Vec3(std::sin(pi / 6), -std::cos(pi / 6), 0);
    auto dem = makeSystem(bendGeometry(0.0), gravity);
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(pipeRadius - radius - 2e-4, -pipeRadius + radius + 1e-4, 0);
    dem->addParticle(p);
    dem->run(1e-6, 30000);
    const Vec3 weight = baseMass(radius) * gravity;
    const Vec3 wallForce = dem->particles().contactForce[0];
    std::cout << "mitre corner: contacts " << int(dem->wallContactCount()[0]) << ", |F_wall + m g|/|m g| "
              << (wallForce + weight).norm() / weight.norm() << ", speed " << dem->particles().velocity[0].norm() << "\n";
    EXPECT_EQ(dem->wallContactCount()[0], 2);
    EXPECT_LT((wallForce + weight).norm(), 1e-3 * weight.norm());
    EXPECT_LT(dem->particles().velocity[0].norm(), 1e-3);
}

namespace {
/// The long random run (TestHelpers.hpp: throwParticlesAtTheWall) on the exact pipe: not one
/// particle may be lost or found outside the pipe (checked every 10 steps by the pipe's own
/// definition, insidePipe).
void noParticleLeavesThroughTheWall(double RbyD)
{
    const BendPipeGeometry geometry = bendGeometry(RbyD);
    auto dem = makeSystem(geometry, Vec3(0, -g, 0));
    const RandomWallRun run = throwParticlesAtTheWall(*dem, geometry, radius, 0.0,
                                                      [&](const Vec3& x) { return !insidePipe(geometry, x); });
    const RegionContactTotals& totals = dem->contactStatistics().regions.at(0);
    std::cout << "R/D = " << RbyD << " random run: " << run.steps << " steps, " << run.wallContacts
              << " wall contacts, " << totals.pwOnsets << " wall onsets (max approach speed " << totals.pwOnsetSpeedMax
              << " m/s), " << totals.ppOnsets << " pair onsets, at most " << run.maxContacts
              << " wall contacts at once, lost " << dem->massAccount().lostCount << ", outside " << run.outside << "\n";
    expectNothingLeftTheWall(*dem, run);
}
} // namespace

TEST(BendPipeWall, NoParticleLeavesTheBendThroughTheWallInAMillionWallContacts) { noParticleLeavesThroughTheWall(1.0); }
TEST(BendPipeWall, NoParticleLeavesTheMitreThroughTheWallInAMillionWallContacts) { noParticleLeavesThroughTheWall(0.0); }

// The wear is recorded on the CFD wall faces: a faceted horizontal pipe (32 faces round,
// 20 along, x in [-0.1, 0]) as the wall faces, the exact surface as the contact wall. A
// particle sliding along the bottom at 1 m/s wears only faces whose centre is the nearest
// face centre to the contact points it passed (the bottom row, below its path), every
// contact finds a face, and the wear field has one entry per face.
TEST(BendPipeWall, WearIsRecordedOnTheNearestWallFace)
{
    auto dem = makeSystem(bendGeometry(1.0), Vec3(0, -g, 0));
    const SurfaceMesh faces = sweptPipe(straightCentreline(Vec3(-0.1, 0, 0), Vec3(0.1, 0, 0), 20), pipeRadius, 32, 0,
                                        -Vec3::UnitY(), -pi / 32);
    addSurface(*dem, faces);
    dem->wallsChanged();
    const double m = baseMass(radius);
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(-0.08, -pipeRadius + radius - formulas::hertzStaticOverlap(m * g, radius, wallEffectiveModulus()), 0);
    p.velocity = Vec3(1.0, 0, 0);
    dem->addParticle(p);
    dem->run(1e-6, 50000);  // 50 mm along the bottom
    const std::vector<WallFaceWear>& wear = dem->wallWear();
    ASSERT_EQ(wear.size(), faces.faces.size());
    int worn = 0;
    for (std::size_t f = 0; f < wear.size(); ++f) {
        if (wear[f].tangentialWork + wear[f].normalWork == 0.0) continue;
        ++worn;
        Vec3 faceCentre = Vec3::Zero();
        for (int v : faces.faces[f]) faceCentre += faces.points[static_cast<std::size_t>(v)] / 4.0;
        // the face centre below the path: at the bottom (y ~ -r cos(pi/32)), x in the path
        EXPECT_LT(faceCentre.y(), -0.99 * pipeRadius) << "face " << f;
        EXPECT_NEAR(faceCentre.z(), 0.0, 1e-12) << "face " << f;
        EXPECT_GT(faceCentre.x(), -0.08 - 0.005 - 1e-12) << "face " << f;
    }
    std::cout << "wear on " << worn << " faces, unmapped contacts " << dem->unmappedWearContacts() << "\n";
    EXPECT_GE(worn, 9);  // 50 mm over 5 mm faces
    EXPECT_EQ(dem->unmappedWearContacts(), 0u);
}
