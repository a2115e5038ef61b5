// The smoothed triangulated wall (SmoothedFacets.hpp, wallSurface triSurface with
// smoothing phong): its surface against the exact bend pipe, a plane unchanged, the
// welding's counts, and the DEM on STLs of the R/D = 1 bend: sliding along the outer
// wall in continuous contact with the centripetal force (where the flat facets' force
// jumps at each kink), resting without creep, and a long random run that loses nothing
// through the wall. (A mitre's corner kept sharp: FacetedWallTest.)

#include "TestHelpers.hpp"

#include "pneuBendDEM/SmoothedFacets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <random>

using namespace demTest;

namespace {

constexpr double pipeRadius = 0.025;  // D = 0.05 m, the tutorials'
constexpr double bendRadius = 0.05;   // R/D = 1
constexpr double radius = baseCase::meanRadius;
constexpr double g = 9.81;

/// The R/D = 1 bend (horizontal pipe along -x to x = 0, centre of curvature (0, R, 0),
/// vertical pipe up from (R, R, 0)) with `kinkDegrees` between neighbouring facets round
/// and along the bend (a facet centred at the bottom), as quads (two triangles each).
SurfaceMesh bendStl(double kinkDegrees)
{
    const int around = static_cast<int>(std::lround(360.0 / kinkDegrees));
    const int along = static_cast<int>(std::lround(90.0 / kinkDegrees));
    // (the straight pipes' facets as long as the bend's on its centreline, as pneuBendMesh
    // -stl grades them next to the bend)
    const int straight = static_cast<int>(std::ceil(0.1 / (bendRadius * kinkDegrees * pi / 180.0)));
    std::vector<CentrelineStation> stations = straightCentreline(Vec3(-0.1, 0, 0), Vec3(0.1, 0, 0), straight);
    const std::vector<CentrelineStation> arc =
        arcCentreline(Vec3(0, bendRadius, 0), Vec3::Zero(), Vec3::UnitZ(), 0.5 * pi, along);
    stations.insert(stations.end(), arc.begin() + 1, arc.end());
    const std::vector<CentrelineStation> up = straightCentreline(Vec3(bendRadius, bendRadius, 0), Vec3(0, 0.1, 0), straight);
    stations.insert(stations.end(), up.begin() + 1, up.end());
    return sweptPipe(stations, pipeRadius, around, 0, -Vec3::UnitY(), -pi / around);
}

BendPipeGeometry exactBend()
{
    BendPipeGeometry geometry;
    geometry.pipeRadius = pipeRadius;
    geometry.bendRadius = bendRadius;
    geometry.inletLength = 0.1;
    geometry.outletLength = 0.1;
    return geometry;
}

/// A DEM on `surface` as its triangulated contact wall, smoothed at `featureAngle` (0: flat).
std::unique_ptr<DEMSystem> makeSystem(const SurfaceMesh& surface, double featureAngle, const Vec3& gravity)
{
    auto dem = std::make_unique<DEMSystem>(settingsWithGravity(gravity));
    setMaterials(*dem, baseCase::particleParticle(), baseCase::particleWall());
    dem->triangulatedSurface().addSurface(surface.points, surface.faces, surface.facePatch, true);
    dem->useTriangulatedSurface(featureAngle);
    return dem;
}

/// The nearest smooth wall point of x over the facets within 3 mm (flat: the facets' own).
bool nearestWallPoint(const WallMesh& walls, const SmoothedFacets* smoothed, const Vec3& x, SmoothWallPoint& nearest)
{
    std::vector<std::uint32_t> facets;
    walls.candidateFacets(x, 3e-3, facets);
    bool found = false;
    for (const std::uint32_t k : facets) {
        const WallFacet& facet = walls.facet(k);
        SmoothWallPoint point;
        if (smoothed) {
            if (!smoothed->wallPoint(k, facet, x, point)) continue;
        } else {
            FacetFeature feature;
            const Vec3 offset = x - closestPointOnTriangle(x, facet.vertexA, facet.vertexB, facet.vertexC, feature);
            point.distance = offset.norm();
            point.inwardNormal = offset / point.distance;
        }
        if (!found || point.distance < nearest.distance) nearest = point;
        found = true;
    }
    return found;
}

/// Sliding along the outer wall (the set-up of BendPipeSurfaceTest's exact-wall test).
struct SlidingResult {
    int stepsToExit = 0, stepsOutOfContact = 0, maxContacts = 0, samples = 0;
    std::uint64_t onsets = 0, lost = 0;
    double worstDeviation = 0.0, meanRatio = 0.0;
};

SlidingResult slideRoundTheBend(DEMSystem& dem)
{
    const double m = baseMass(radius);
    ParticleInit p;
    p.radius = radius;
    const double staticOverlap = formulas::hertzStaticOverlap(m * g, radius, wallEffectiveModulus());
    p.position = Vec3(-0.03, -pipeRadius + radius - staticOverlap, 0);
    p.velocity = Vec3(10.0, 0, 0);
    dem.addParticle(p);
    SlidingResult result;
    for (int k = 0; k < 40000; ++k) {
        dem.step(1e-6);
        const Vec3& x = dem.particles().position[0];
        const double theta = std::atan2(x.x(), bendRadius - x.y());
        if (theta > 0.5 * pi) break;
        ++result.stepsToExit;
        const int contacts = dem.wallContactCount()[0];
        result.maxContacts = std::max(result.maxContacts, contacts);
        if (contacts == 0) ++result.stepsOutOfContact;
        if (theta < 10.0 * pi / 180.0 || theta > 80.0 * pi / 180.0) continue;
        const Vec3 tangent(std::cos(theta), std::sin(theta), 0);
        const double rho = std::hypot(x.x(), x.y() - bendRadius);
        const double vt = dem.particles().velocity[0].dot(tangent);
        const double ratio = dem.wallNormalForce()[0] / (m * vt * vt / rho + m * g * std::cos(theta));
        result.worstDeviation = std::max(result.worstDeviation, std::abs(ratio - 1.0));
        result.meanRatio += ratio;
        ++result.samples;
    }
    result.meanRatio /= std::max(result.samples, 1);
    result.onsets = dem.contactStatistics().regions.at(0).pwOnsets;
    result.lost = dem.massAccount().lostCount;
    return result;
}

} // namespace

// The 1 deg STL of the R/D = 1 bend, smoothed, against the exact pipe at 4000 random
// points within 0.05-1.5 mm of its wall. Inside the bend (bend angle 10-80 deg, away from
// its seams with the straight pipes) the smooth surface reproduces the torus through the
// vertices to second order in the kink angle theta: distance within 0.05 um and normal
// within 0.02 deg of the exact ones, where the flat facets are up to their sagitta off
// (R_c (1 - cos(theta/2)), 2.9 um on the outer wall, R_c = 75 mm) and their normals up to
// theta/2. At the seams the curvature jumps from 0 to 1/R_c and the vertex normals lean by
// about theta/4 (SmoothedFacets.hpp): there the distance is within R_c theta^2/16
// (1.4 um; the lean over a facet on either side, R_c theta^2/32, twice over) and the
// normal within theta/3 (0.33 deg). The welding finds the rims as the only open edges and
// no feature edge; the flat facets' errors are required to be larger (the test tells the
// two apart).
TEST(SmoothedFacets, BendStlMatchesTheExactPipe)
{
    const double kink = 1.0, theta = kink * pi / 180.0, outerRadius = bendRadius + pipeRadius;
    const SurfaceMesh surface = bendStl(kink);
    WallMesh walls;
    walls.addSurface(surface.points, surface.faces, surface.facePatch, true);
    walls.buildSearchGrid(3e-3);
    SmoothedFacets smoothed;
    smoothed.build(walls, 30.0);
    EXPECT_EQ(smoothed.openEdgeCount(), 2u * 360u);
    EXPECT_EQ(smoothed.featureEdgeCount(), 0u);
    EXPECT_EQ(smoothed.nonManifoldEdgeCount(), 0u);
    EXPECT_EQ(smoothed.vertexCount(), surface.points.size());

    const BendPipeSurface exact(exactBend());
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    struct Worst {
        double smooth = 0.0, flat = 0.0, smoothAngle = 0.0, flatAngle = 0.0;
        int samples = 0;
    } inside, seams;
    int uncovered = 0;
    auto degreesBetween = [](const Vec3& a, const Vec3& b) { return std::acos(std::min(1.0, a.dot(b))) * 180.0 / pi; };
    while (inside.samples + seams.samples < 4000) {
        // a point on the centreline (s from -0.08 m along the inlet, the bend, 0.08 m up)
        const double s = -0.08 + unit(random) * (0.16 + 0.5 * pi * bendRadius);
        Vec3 centre, tangent;
        if (s < 0.0) {
            centre = Vec3(s, 0, 0), tangent = Vec3::UnitX();
        } else if (s < 0.5 * pi * bendRadius) {
            const double angle = s / bendRadius;
            centre = Vec3(bendRadius * std::sin(angle), bendRadius * (1 - std::cos(angle)), 0);
            tangent = Vec3(std::cos(angle), std::sin(angle), 0);
        } else {
            centre = Vec3(bendRadius, bendRadius + s - 0.5 * pi * bendRadius, 0);
            tangent = Vec3::UnitY();
        }
        const Vec3 e1 = tangent.cross(Vec3::UnitZ()).normalized(), e2 = tangent.cross(e1);
        const double phi = 2.0 * pi * unit(random);
        const double depth = 0.05e-3 + 1.45e-3 * unit(random);
        const Vec3 x = centre + (pipeRadius - depth) * (std::cos(phi) * e1 + std::sin(phi) * e2);
        WallPoint exactPoints[BendPipeSurface::maxWallPoints];
        if (exact.nearbyWallPoints(x, 3e-3, exactPoints) != 1) continue;
        SmoothWallPoint smooth, flat;
        if (!nearestWallPoint(walls, &smoothed, x, smooth)) {
            ++uncovered;
            continue;
        }
        ASSERT_TRUE(nearestWallPoint(walls, nullptr, x, flat));
        const double bendAngle = s / bendRadius * 180.0 / pi;
        Worst& worst = bendAngle > 10.0 && bendAngle < 80.0 ? inside : seams;
        ++worst.samples;
        worst.smooth = std::max(worst.smooth, std::abs(smooth.distance - exactPoints[0].distance));
        worst.flat = std::max(worst.flat, std::abs(flat.distance - exactPoints[0].distance));
        worst.smoothAngle = std::max(worst.smoothAngle, degreesBetween(smooth.inwardNormal, exactPoints[0].inwardNormal));
        worst.flatAngle = std::max(worst.flatAngle, degreesBetween(flat.inwardNormal, exactPoints[0].inwardNormal));
    }
    for (const auto& [name, w] : {std::pair<const char*, const Worst&>{"inside the bend", inside}, {"elsewhere", seams}}) {
        std::cout << "1 deg bend STL against the exact pipe, " << name << " (" << w.samples
                  << " points): distance off by at most " << w.smooth << " m smoothed, " << w.flat
                  << " m flat; normal off by at most " << w.smoothAngle << " deg smoothed, " << w.flatAngle
                  << " deg flat\n";
    }
    std::cout << uncovered << " points on no facet; largest height bound " << smoothed.maxHeightBound() << " m\n";
    EXPECT_EQ(uncovered, 0);
    ASSERT_GT(inside.samples, 800);
    EXPECT_LT(inside.smooth, 0.05e-6);
    EXPECT_LT(inside.smoothAngle, 0.02);
    EXPECT_LT(seams.smooth, outerRadius * theta * theta / 16.0);
    EXPECT_LT(seams.smoothAngle, kink / 3.0);
    EXPECT_GT(inside.flat, 0.5 * outerRadius * (1.0 - std::cos(0.5 * theta)));
    EXPECT_GT(inside.flatAngle, 0.4 * kink);
}

// A plane of facets is its own smooth surface: at 1000 random centres above a triangulated
// square the smoothed distance and normal are the flat ones to rounding (1e-15 m), and a
// feature angle outside (0, 90] is refused naming the entry.
TEST(SmoothedFacets, APlaneIsItsOwnSmoothSurface)
{
    const SurfaceMesh plane = planeSurface(Vec3(-0.05, 0, -0.05), Vec3(0.1, 0, 0), Vec3(0, 0, 0.1), 7, 5, Vec3::UnitY());
    WallMesh walls;
    walls.addSurface(plane.points, plane.faces, plane.facePatch, true);
    walls.buildSearchGrid(3e-3);
    SmoothedFacets smoothed;
    smoothed.build(walls, 30.0);
    EXPECT_EQ(smoothed.maxHeightBound(), 0.0);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const Vec3 x(0.04 * unit(random), 1.5e-3 * (1.0 + unit(random)), 0.04 * unit(random));
        SmoothWallPoint point;
        ASSERT_TRUE(nearestWallPoint(walls, &smoothed, x, point));
        EXPECT_NEAR(point.distance, x.y(), 1e-15);
        EXPECT_NEAR((point.inwardNormal - Vec3::UnitY()).norm(), 0.0, 1e-15);
    }
    try {
        smoothed.build(walls, 0.0);
        FAIL() << "a feature angle of 0 was accepted";
    } catch (const InvalidParameter& error) {
        EXPECT_EQ(error.parameter(), "featureAngle");
    }
    EXPECT_THROW(smoothed.build(walls, 91.0), InvalidParameter);
}

// The test of the exact wall (BendPipeSurfaceTest: 10 m/s along the bottom, gravity,
// base-case friction, round the R/D = 1 bend's outer wall) on the 0.5 deg STL (the
// default of pneuBendMesh -stl): smoothed, the particle stays in contact from the start
// to the bend exit (one contact at every step, at most one onset) and its normal force
// on 10-80 deg is m v_t^2/rho + m g cos(theta) within 1 % at every step, as on the exact
// wall. On the same facets taken flat the force jumps at every kink (by more than 10 % of
// it; the test requires it, so it tells the two apart). At 2 deg the flat facets also
// lose the contact at the kinks (more than 1000 steps, 10 onsets), the smoothed ones keep
// the force within 1 % inside the bend and lose the contact only at the seams with the
// straight pipes (where the vertex normals lean by up to theta/4).
TEST(SmoothedFacets, SlidingRoundTheBendStaysInContactWithCentripetalForce)
{
    for (const double kink : {0.5, 2.0}) {
        const SurfaceMesh surface = bendStl(kink);
        auto smoothDem = makeSystem(surface, 30.0, Vec3(0, -g, 0));
        const SlidingResult smooth = slideRoundTheBend(*smoothDem);
        auto flatDem = makeSystem(surface, 0.0, Vec3(0, -g, 0));
        const SlidingResult flat = slideRoundTheBend(*flatDem);
        for (const auto& [name, r] : {std::pair<const char*, const SlidingResult&>{"smoothed", smooth}, {"flat", flat}}) {
            std::cout << kink << " deg STL, " << name << ": " << r.stepsToExit << " steps to the bend exit, "
                      << r.stepsOutOfContact << " out of contact, " << r.onsets << " wall onsets, at most "
                      << r.maxContacts << " contact(s); normal force / (m vt^2/rho + m g cos theta) on 10-80 deg: mean "
                      << r.meanRatio << ", worst " << r.worstDeviation << " over " << r.samples << " steps\n";
        }
        ASSERT_GT(smooth.samples, 5000);
        EXPECT_EQ(smooth.maxContacts, 1);
        EXPECT_LT(smooth.worstDeviation, 0.01);
        EXPECT_EQ(smooth.lost, 0u);
        EXPECT_GT(flat.worstDeviation, 0.1);
        if (kink == 0.5) {
            EXPECT_EQ(smooth.stepsOutOfContact, 0);
            EXPECT_LE(smooth.onsets, 1u);
        } else {
            EXPECT_GT(flat.stepsOutOfContact, 1000);
            EXPECT_GT(flat.onsets, 10u);
        }
    }
}

// Resting on the bottom of the smoothed 0.5 deg STL at the bend entry (x = 0, and 0.5 mm
// before it) at the static overlap, base-case friction and rolling friction: over 50 ms the
// centre moves < 1e-9 m, as on the exact wall (BendPipeSurfaceTest). (The vertex normals'
// lean at the seam, theta/4 at most, is within the friction cone: it does not drive a
// creep; at 1 deg it does, by micrometres.)
TEST(SmoothedFacets, RestingOnTheBottomAtTheBendDoesNotCreep)
{
    const SurfaceMesh surface = bendStl(0.5);
    for (const double x : {0.0, -5e-4}) {
        auto dem = makeSystem(surface, 30.0, Vec3(0, -g, 0));
        const double moved = restOnThePipeBottom(*dem, x, radius, pipeRadius, g);
        std::cout << "smoothed 0.5 deg STL, resting at x = " << x << ": moved " << moved << " m in 50 ms\n";
        EXPECT_LT(moved, 1e-9);
    }
}

// The long random run (TestHelpers.hpp: throwParticlesAtTheWall, 150 particles pressed onto
// the outer wall or corner, the inner wall or ridge and the side at 8 m/s in random
// directions, until more than 1e6 wall contacts) on the smoothed STL of the R/D = 1 bend
// (2 deg) and of the mitre (2 deg round, its cut sharp): not one lost, none behind the exact
// pipe by more than 1 um (the smooth surface's distance from it; checked every 10 steps).
namespace {
void noParticleLeavesTheSmoothedWall(double RbyD)
{
    BendPipeGeometry geometry = exactBend();
    geometry.bendRadius = RbyD * 2.0 * pipeRadius;
    SurfaceMesh surface;
    if (RbyD > 0.0) {
        surface = bendStl(2.0);
    } else {
        surface = mitreBend(pipeRadius, 0.1, 180, 40);
    }
    auto dem = makeSystem(surface, 30.0, Vec3(0, -g, 0));
    const BendPipeSurface exact(geometry);
    const RandomWallRun run = throwParticlesAtTheWall(
        *dem, geometry, radius, 1e-4, [&](const Vec3& x) { return exact.distanceToWall(x) < -1e-6; });
    std::cout << "R/D = " << RbyD << ", smoothed 2 deg STL (" << dem->smoothedFacets().featureEdgeCount()
              << " feature edges) random run: " << run.steps << " steps, " << run.wallContacts << " wall contacts, "
              << dem->contactStatistics().regions.at(0).pwOnsets << " wall onsets, lost "
              << dem->massAccount().lostCount << ", outside " << run.outside << "\n";
    expectNothingLeftTheWall(*dem, run);
}
} // namespace

TEST(SmoothedFacets, NoParticleLeavesTheSmoothedBendInAMillionWallContacts) { noParticleLeavesTheSmoothedWall(1.0); }
TEST(SmoothedFacets, NoParticleLeavesTheSmoothedMitreInAMillionWallContacts) { noParticleLeavesTheSmoothedWall(0.0); }
