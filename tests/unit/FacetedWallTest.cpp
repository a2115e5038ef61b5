// Contacts with triangulated/faceted wall surfaces: one contact on smooth or faceted
// walls, two at concave corners, history across facets, penetration detection.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <iostream>

using namespace demTest;

namespace {
constexpr double radius = 1.4e-3;
constexpr double g = 9.81;

/// Straight pipe along +x from x = 0, radius R, nTheta facets, with a facet centred at -y.
SurfaceMesh straightPipe(double pipeRadius, double length, int nTheta, int segments)
{
    return sweptPipe(straightCentreline(Vec3::Zero(), Vec3(length, 0, 0), segments), pipeRadius, nTheta, 0,
                     -Vec3::UnitY(), -pi / nTheta);
}

DEMSystem* makeSystem(const Vec3& gravity, const InteractionProperties& wall = baseCase::particleWall())
{
    auto* dem = new DEMSystem(settingsWithGravity(gravity));
    setMaterials(*dem, baseCase::particleParticle(), wall);
    return dem;
}
} // namespace

// The pipe builder's faces point out of the fluid (OpenFOAM convention).
TEST(FacetedWall, PipeSurfaceNormalsPointOutOfTheFluid)
{
    WallMesh walls;
    const SurfaceMesh pipe = straightPipe(0.025, 0.1, 40, 10);
    walls.addSurface(pipe.points, pipe.faces, pipe.facePatch, true);
    for (const WallFacet& facet : walls.facets()) {
        const Vec3 centroid = (facet.vertexA + facet.vertexB + facet.vertexC) / 3.0;
        const Vec3 towardsAxis = Vec3(centroid.x(), 0, 0) - centroid;
        EXPECT_GT(facet.inwardNormal.dot(towardsAxis.normalized()), 0.99);
    }
}

// A sphere resting on a triangulated plane exactly over a vertex shared by 8 triangles
// has ONE contact with the static Hertz overlap (tolerance 0.1 %, as for the plain floor).
TEST(FacetedWall, FlatTriangulatedPlaneGivesOneContactAtAVertex)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3(0, -g, 0)));
    addSurface(*dem, planeSurface(Vec3(-0.01, 0, -0.01), Vec3(0.02, 0, 0), Vec3(0, 0, 0.02), 4, 4, Vec3::UnitY()));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0, radius, 0);  // (0, 0, 0) is a grid vertex
    dem->addParticle(p);
    dem->run(1e-6, 20000);
    const double expected = formulas::hertzStaticOverlap(baseMass(radius) * g, radius, wallEffectiveModulus());
    EXPECT_EQ(dem->wallContactCount()[0], 1);
    EXPECT_NEAR((radius - dem->particles().position[0].y()) / expected, 1.0, 1e-3);
    EXPECT_LT(dem->particles().position[0].head<1>().norm() + std::abs(dem->particles().position[0].z()), 1e-12);
}

// A convex edge (a step down): a sphere touching only the edge gets one contact.
TEST(FacetedWall, ConvexEdgeGivesOneContact)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3::Zero()));
    addSurface(*dem, planeSurface(Vec3(-0.01, 0, -0.01), Vec3(0.01, 0, 0), Vec3(0, 0, 0.02), 2, 2, Vec3::UnitY()));
    addSurface(*dem, planeSurface(Vec3(0, -0.01, -0.01), Vec3(0, 0.01, 0), Vec3(0, 0, 0.02), 2, 2, Vec3::UnitX()));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0.5 * radius, 0.8 * radius, 0.0013);
    p.velocity = Vec3(-0.3, -0.3, 0);
    dem->addParticle(p);
    int maxContacts = 0;
    for (int k = 0; k < 400; ++k) {  // bounces off within 0.3 ms, leaves the open surfaces later
        dem->step(1e-6);
        maxContacts = std::max<int>(maxContacts, dem->wallContactCount()[0]);
    }
    EXPECT_EQ(maxContacts, 1);
    EXPECT_EQ(dem->massAccount().lostCount, 0u);
}

// A concave 90 degree corner (floor + wall): a sphere pushed into the corner by gravity
// and a horizontal force F has TWO contacts, the floor carrying m g and the wall F
// (tolerance 1e-3 relative after settling).
TEST(FacetedWall, ConcaveRightAngleCornerGivesTwoContacts)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3(0, -g, 0)));
    addSurface(*dem, planeSurface(Vec3(0, 0, -0.01), Vec3(0.02, 0, 0), Vec3(0, 0, 0.02), 3, 3, Vec3::UnitY()));
    addSurface(*dem, planeSurface(Vec3(0, 0, -0.01), Vec3(0, 0.02, 0), Vec3(0, 0, 0.02), 3, 3, Vec3::UnitX()));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(radius, radius, 0.001);
    dem->addParticle(p);
    const double mg = baseMass(radius) * g;
    dem->setExternalForceFunctor([mg](const ParticleStore&, std::size_t, double) { return Vec3(-0.5 * mg, 0, 0); });
    dem->run(1e-6, 30000);
    EXPECT_EQ(dem->wallContactCount()[0], 2);
    const Vec3 wallForce = dem->particles().contactForce[0];
    EXPECT_NEAR(wallForce.y() / mg, 1.0, 1e-3);
    EXPECT_NEAR(wallForce.x() / (0.5 * mg), 1.0, 1e-3);
}

// Resting at the bottom of a 40-facet pipe exactly over a facet EDGE (a 171 degree
// concave V between two facets): the two facets form ONE contact (merge angle 30 deg)
// with the static Hertz overlap of a single contact carrying m g (tolerance 1 %;
// a double-counted contact would give (1/(2 cos 4.5 deg))^(2/3) = 0.63 of it).
// The particle keeps rocking across the groove (z within +-2 um, the overlap within
// +-5 % of its mean), so the overlap is the mean over 10 ms after 30 ms of settling
// (single samples after 30 ms lay between 0.98 and 1.07 of the static overlap).
TEST(FacetedWall, PipeBottomEdgeGivesOneContact)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3(0, -g, 0)));
    const double pipeRadius = 0.025;
    // Facet edge at the bottom: no angle offset.
    const SurfaceMesh pipe = sweptPipe(straightCentreline(Vec3::Zero(), Vec3(0.1, 0, 0), 10), pipeRadius, 40, 0,
                                       -Vec3::UnitY(), 0.0);
    addSurface(*dem, pipe);
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0.05, -pipeRadius + radius, 0);
    dem->addParticle(p);
    dem->run(1e-6, 30000);
    const double expected = formulas::hertzStaticOverlap(baseMass(radius) * g, radius, wallEffectiveModulus());
    double meanOverlap = 0.0, largestOffset = 0.0;
    int largestCount = 0;
    const int samples = 1000;
    for (int k = 0; k < samples; ++k) {
        dem->run(1e-6, 10);
        const Vec3 x = dem->particles().position[0];
        meanOverlap += (radius - dem->walls().distanceToNearestFacet(x, radius)) / samples;
        largestOffset = std::max(largestOffset, std::abs(x.z()));
        largestCount = std::max(largestCount, static_cast<int>(dem->wallContactCount()[0]));
    }
    std::cout << "V-groove: |z offset| up to " << largestOffset << ", mean overlap/expected "
              << meanOverlap / expected << "\n";
    EXPECT_EQ(largestCount, 1);
    EXPECT_NEAR(meanOverlap / expected, 1.0, 0.01);
}

// Sliding around the inside of a straight 40-facet pipe (no gravity, mu = 0, e = 0.4)
// at 3 m/s for 2 revolutions. Checks: never more than one wall contact (the facets of
// the concave polygon are merged), never outside the pipe (lost = 0, centre distance
// from the axis < R), the time-mean normal force equals the centripetal force
// m <v^2> / (R - r) within 3 % (impulse balance of the polygonal path), and no spike at
// the facet edges beyond the bound of a Hertz impact at the kink approach speed
// v sin(2 pi / 40) plus the mean force (the inherent kick of a 9 degree kink; a doubled
// contact or a missed edge would exceed it).
TEST(FacetedWall, SlidingAroundFacetedPipeFeelsBoundedNormalForce)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3::Zero(), interaction(0.4, 0.0, 0.0)));
    const double pipeRadius = 0.025;
    const int nTheta = 40;
    addSurface(*dem, straightPipe(pipeRadius, 0.02, nTheta, 2));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0.01, -pipeRadius * std::cos(pi / nTheta) + radius, 0);
    const double speed = 3.0;
    p.velocity = Vec3(0, 0, speed);
    dem->addParticle(p);
    const double dt = 1e-6;
    const double pathRadius = pipeRadius - radius;
    const int steps = static_cast<int>(2.0 * 2.0 * pi * pathRadius / speed / dt);
    double forceSum = 0.0, speedSquaredSum = 0.0, peakForce = 0.0, maxAxisDistance = 0.0;
    int maxContacts = 0;
    for (int k = 0; k < steps; ++k) {
        dem->step(dt);
        const Vec3& x = dem->particles().position[0];
        maxAxisDistance = std::max(maxAxisDistance, std::hypot(x.y(), x.z()));
        const double force = dem->wallNormalForce()[0];
        forceSum += force;
        peakForce = std::max(peakForce, force);
        speedSquaredSum += dem->particles().velocity[0].squaredNorm();
        maxContacts = std::max<int>(maxContacts, dem->wallContactCount()[0]);
    }
    const double m = baseMass(radius);
    const double meanForce = forceSum / steps;
    const double centripetal = m * (speedSquaredSum / steps) / pathRadius;
    const double kinkSpeed = speed * std::sin(2.0 * pi / nTheta);
    const double kinkPeak = formulas::hertzForce(
        radius, wallEffectiveModulus(), formulas::hertzPeakOverlap(m, radius, wallEffectiveModulus(), kinkSpeed));
    std::cout << "pipe sliding: mean force " << meanForce << " centripetal " << centripetal << ", peak "
              << peakForce << " bound " << kinkPeak + centripetal << "\n";
    EXPECT_EQ(maxContacts, 1);
    EXPECT_LT(maxAxisDistance, pipeRadius);
    EXPECT_EQ(dem->massAccount().lostCount, 0u);
    EXPECT_NEAR(meanForce / centripetal, 1.0, 0.03);
    EXPECT_LT(peakForce, kinkPeak + centripetal);
}

// Rolling down an incline (gravity tilted by 10 deg) on a finely triangulated floor:
// rolling without slip needs the static friction (2/7) m g sin(theta) from the
// tangential spring, which must survive the contact point crossing facet edges (the wall
// history is kept per contact cluster, not per facet). After a 5 ms start-up the
// tangential force stays within 5 % of (2/7) m g sin(theta) at every step, and the
// acceleration is (5/7) g sin(theta) within 1 %; the sphere crosses > 5 facet edges.
TEST(FacetedWall, TangentialHistorySurvivesFacetEdges)
{
    const double theta = 10.0 * pi / 180.0;
    std::unique_ptr<DEMSystem> dem(
        makeSystem(Vec3(g * std::sin(theta), -g * std::cos(theta), 0), interaction(0.4, 0.3, 0.0)));
    addSurface(*dem, planeSurface(Vec3(-0.01, 0, -0.01), Vec3(0.03, 0, 0), Vec3(0, 0, 0.02), 120, 40, Vec3::UnitY()));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0.0001, radius - 1.9e-7, 0.0002);
    dem->addParticle(p);
    const double m = baseMass(radius);
    const double expectedFriction = 2.0 / 7.0 * m * g * std::sin(theta);
    double worst = 0.0;
    const double dt = 1e-6;
    double vAt10 = 0.0;
    for (int k = 1; k <= 60000; ++k) {
        dem->step(dt);
        if (k > 5000) {
            const double friction = -dem->particles().contactForce[0].x();
            worst = std::max(worst, std::abs(friction / expectedFriction - 1.0));
        }
        if (k == 10000) vAt10 = dem->particles().velocity[0].x();
    }
    const double acceleration = (dem->particles().velocity[0].x() - vAt10) / (50000 * dt);
    const double travelled = dem->particles().position[0].x() - 0.0001;
    std::cout << "incline: worst friction deviation " << worst << ", acceleration " << acceleration << " theory "
              << 5.0 / 7.0 * g * std::sin(theta) << ", travelled " << travelled << "\n";
    EXPECT_LT(worst, 0.05);
    EXPECT_NEAR(acceleration / (5.0 / 7.0 * g * std::sin(theta)), 1.0, 0.01);
    EXPECT_GT(travelled, 5 * 0.00025);
}

namespace {
/// The most wall contacts of a sphere driven into the outer (concave, 90 deg) corner of the
/// mitre of two faceted cylinders (40 round) over 3 ms; nothing may be lost.
int mitreCornerContacts(DEMSystem& dem)
{
    const double pipeRadius = 0.025;
    ParticleInit p;
    p.radius = radius;
    const double inset = pipeRadius * std::cos(pi / 40) - radius - 2e-4;
    p.position = Vec3(inset, -inset, 0);
    p.velocity = Vec3(0.5, -0.5, 0);
    dem.addParticle(p);
    int maxContacts = 0;
    for (int k = 0; k < 3000; ++k) {
        dem.step(1e-6);
        maxContacts = std::max<int>(maxContacts, dem.wallContactCount()[0]);
    }
    EXPECT_EQ(dem.massAccount().lostCount, 0u);
    return maxContacts;
}
} // namespace

// The mitre's outer corner on the CFD wall faces: two contacts.
TEST(FacetedWall, MitreOuterCornerGivesTwoContacts)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3::Zero()));
    addSurface(*dem, mitreBend(0.025, 0.06, 40, 6));
    EXPECT_EQ(mitreCornerContacts(*dem), 2);
}

// The same corner on the smoothed facets (wallSurface triSurface, smoothing phong,
// feature angle 30 deg): the cut, where the pipes' facets meet at up to 90 deg, is a
// feature edge and stays sharp (the welding finds feature edges along it and joins the
// two halves' points there: the only open edges are the two rims), so the particle still
// has two contacts in the corner.
TEST(FacetedWall, MitreOuterCornerStaysSharpWhenSmoothed)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3::Zero()));
    const SurfaceMesh mitre = mitreBend(0.025, 0.06, 40, 6);
    dem->triangulatedSurface().addSurface(mitre.points, mitre.faces, mitre.facePatch, true);
    dem->useTriangulatedSurface(30.0);
    EXPECT_GT(dem->smoothedFacets().featureEdgeCount(), 10u);
    EXPECT_EQ(dem->smoothedFacets().openEdgeCount(), 2u * 40u);
    EXPECT_EQ(dem->smoothedFacets().nonManifoldEdgeCount(), 0u);
    EXPECT_EQ(mitreCornerContacts(*dem), 2);
}

// A particle whose centre crosses a wall face within one step (absurd speed) is
// detected, removed and counted as lost; the mass account still balances and
// checkState reports it.
TEST(FacetedWall, PenetrationIsDetectedAndCountedAsLost)
{
    std::unique_ptr<DEMSystem> dem(makeSystem(Vec3::Zero()));
    addSurface(*dem, planeSurface(Vec3(-0.01, 0, -0.01), Vec3(0.02, 0, 0), Vec3(0, 0, 0.02), 2, 2, Vec3::UnitY()));
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0.001, 0.6e-3, 0.001);
    p.velocity = Vec3(0, -1000.0, 0);
    dem->addParticle(p);
    dem->step(1e-6);
    const MassAccount account = dem->massAccount();
    EXPECT_EQ(account.lostCount, 1u);
    EXPECT_EQ(account.inDomainCount, 0u);
    EXPECT_DOUBLE_EQ(account.lostMass, account.injectedMass);
    const StateDiagnosis diagnosis = dem->checkState();
    EXPECT_FALSE(diagnosis.healthy);
    EXPECT_NE(diagnosis.summary().find("lost"), std::string::npos);
    const auto removed = dem->takeRemovedParticles();
    ASSERT_EQ(removed.size(), 1u);
    EXPECT_EQ(removed[0].reason, "penetrated wall");
}
