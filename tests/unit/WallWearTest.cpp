// Wall wear accounting per wall face: a normal impact deposits the particle's normal
// kinetic energy 1/2 m v_n^2 on the face it hits and nothing on the others; a particle
// sliding along a face does tangential (friction) work mu N times the sliding distance.
#include "TestHelpers.hpp"

#include "pneuBendDEM/DEMSystem.hpp"
#include "pneuBendDEM/Material.hpp"

#include <gtest/gtest.h>

using namespace pneuBend::dem;
using namespace demTest;

namespace {

// The floor y = 0 as two faces: x < 0 (face 0) and x > 0 (face 1), normals down (out of
// the fluid above).
void addSplitFloor(DEMSystem& dem)
{
    const std::vector<Vec3> points = {
        Vec3(-0.01, 0, -0.01), Vec3(0, 0, -0.01), Vec3(0.01, 0, -0.01),
        Vec3(-0.01, 0, 0.01),  Vec3(0, 0, 0.01),  Vec3(0.01, 0, 0.01)};
    // Ordered so that the right-hand normals point to -y (out of the domain y > 0)
    const std::vector<std::vector<int>> faces = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    dem.walls().addSurface(points, faces, {0, 0}, true);
}

} // namespace

TEST(WallWear, NormalImpactDepositsItsKineticEnergyOnTheHitFace)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), interaction(0.4, 0.3, 0.0));
    addSplitFloor(dem);
    ParticleInit init;
    init.radius = 1.4e-3;
    init.position = Vec3(0.005, 1.5e-3, 0);   // above face 1, 0.1 mm from the floor
    init.velocity = Vec3(0, -2.0, 0);
    dem.addParticle(init);
    dem.run(1e-6, 400);                       // contact and rebound (~0.1 ms)

    const double mass = baseMass(init.radius);
    ASSERT_EQ(dem.wallWear().size(), 2u);
    EXPECT_EQ(dem.wallWear()[0].impacts, 0u);
    EXPECT_EQ(dem.wallWear()[0].impactEnergy, 0.0);
    EXPECT_EQ(dem.wallWear()[1].impacts, 1u);
    // The onset step sees the approach speed of 2 m/s (no force before contact):
    // 1e-9 relative covers round-off.
    EXPECT_NEAR(dem.wallWear()[1].impactEnergy, 0.5 * mass * 4.0, 1e-9 * mass);
    // Normal work of loading plus unloading lies between the elastic loading work
    // (<= 1/2 m v^2) and twice the impact energy.
    EXPECT_GT(dem.wallWear()[1].normalWork, 0.0);
    EXPECT_LT(dem.wallWear()[1].normalWork, 2.0 * mass * 4.0);

    dem.resetWallWear();
    EXPECT_EQ(dem.wallWear()[1].impacts, 0u);
}

TEST(WallWear, SlidingDoesFrictionWork)
{
    // A non-rotating particle pressed on the floor by gravity and sliding at 0.5 m/s: in
    // gross sliding |F_t| = mu |F_n| = mu m g, so the tangential work over a time T of
    // sliding is mu m g times the distance slid at the contact point.  Rolling resistance
    // off; the sphere spins up under friction, so the slip speed is integrated from the run
    // itself (gross sliding lasts 2 v0 / (7 mu g) = 49 ms, longer than the 10 ms run).
    DEMSystem dem(settingsWithGravity(Vec3(0, -9.81, 0)));
    const double mu = 0.3;
    setMaterials(dem, baseCase::particleParticle(), interaction(0.4, mu, 0.0));
    addSplitFloor(dem);
    ParticleInit init;
    init.radius = 1.4e-3;
    const double mass = baseMass(init.radius);
    init.position = Vec3(-0.008, init.radius, 0);
    dem.addParticle(init);
    dem.run(1e-6, 20000);                 // settle on face 0
    dem.particles().velocity[0] = Vec3(0.5, 0, 0);
    dem.particles().angularVelocity[0] = Vec3::Zero();
    dem.resetWallWear();

    // Contact-point slip speed v - R w, summed over the steps while sliding
    double slipDistance = 0.0;
    const double dt = 1e-6;
    for (int step = 0; step < 10000; ++step) {
        const Vec3 v = dem.particles().velocity[0];
        const Vec3 w = dem.particles().angularVelocity[0];
        const double slip = (v - init.radius * w.cross(Vec3(0, 1, 0))).norm();
        slipDistance += slip * dt;
        dem.step(dt);
    }
    const double expected = mu * mass * 9.81 * slipDistance;
    const double work = dem.wallWear()[0].tangentialWork + dem.wallWear()[1].tangentialWork;
    // 3 %: the slip rate sampled at the step start against the force of the step, and the
    // overlap-reduced lever arm R - delta (the slip rate uses R)
    EXPECT_NEAR(work, expected, 0.03 * expected);
    EXPECT_GT(expected, 0.0);
}
