// Rolling friction, static settling, energy conservation and a confined cluster.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <iostream>

using namespace demTest;

namespace {
constexpr double radius = 1.4e-3;
constexpr double g = 9.81;

void addFloor(DEMSystem& dem, int divisions = 8)
{
    addSurface(dem, planeSurface(Vec3(-0.05, 0, -0.05), Vec3(0.1, 0, 0), Vec3(0, 0, 0.1), divisions, divisions,
                                 Vec3::UnitY()));
}

double staticOverlap()
{
    return formulas::hertzStaticOverlap(baseMass(radius) * g, radius, wallEffectiveModulus());
}
} // namespace

// A sphere released touching the floor settles to the Hertz static overlap
// delta = (3 m g / (4 E* sqrt(R)))^(2/3). After 20 ms (about 50 damping times of the
// e = 0.4 contact) the residual oscillation is < 1e-6 of delta; tolerance 0.1 %.
TEST(Resting, SettlesToHertzStaticOverlap)
{
    DEMSystem dem(settingsWithGravity(Vec3(0, -g, 0)));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    addFloor(dem);
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0.001, radius, 0.002);
    dem.addParticle(p);
    dem.run(1e-6, 20000);
    const double overlap = radius - dem.particles().position[0].y();
    std::cout << "static overlap sim " << overlap << " theory " << staticOverlap() << "\n";
    EXPECT_NEAR(overlap / staticOverlap(), 1.0, 1e-3);
    EXPECT_EQ(dem.wallContactCount()[0], 1);
    EXPECT_TRUE(dem.checkState().healthy);
}

// Rolling on a floor with the CDT model: for rolling without slip the torque
// mu_r m g (R - delta) decelerates the sphere at a = mu_r g / (1 + I/(m R^2)) = (5/7) mu_r g
// (delta/R = 1.4e-4 is neglected). Tolerance 1 % on the measured deceleration over the
// first 80 % of the roll (the tangential spring adds a small start-up transient), 2 % on
// the stopping time; after stopping the speed stays below 1e-3 v0 (no oscillation).
TEST(RollingFriction, RollingSphereDeceleratesAndStopsWithoutOscillation)
{
    DEMSystem dem(settingsWithGravity(Vec3(0, -g, 0)));
    const double muR = 0.05;  // 10x the base value: a shorter test, same physics
    setMaterials(dem, interaction(0.4, 0.3, muR), interaction(0.4, 0.3, muR));
    addFloor(dem);
    const double v0 = 0.05;
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(-0.02, radius - staticOverlap(), 0);
    p.velocity = Vec3(v0, 0, 0);
    p.angularVelocity = Vec3(0, 0, -v0 / radius);
    dem.addParticle(p);
    const double dt = 1e-6;
    const double expectedDeceleration = 5.0 / 7.0 * muR * g;
    const double expectedStopTime = v0 / expectedDeceleration;
    double stopTime = -1.0, maxAfterStop = 0.0, v1 = 0.0, t1 = 0.0, v2 = 0.0, t2 = 0.0;
    const std::size_t steps = static_cast<std::size_t>(1.3 * expectedStopTime / dt);
    for (std::size_t k = 1; k <= steps; ++k) {
        dem.step(dt);
        const double t = k * dt;
        const double v = dem.particles().velocity[0].x();
        if (std::abs(t - 0.1 * expectedStopTime) < 0.5 * dt) { v1 = v; t1 = t; }
        if (std::abs(t - 0.8 * expectedStopTime) < 0.5 * dt) { v2 = v; t2 = t; }
        if (stopTime < 0.0 && v <= 1e-3 * v0) stopTime = t;
        if (stopTime > 0.0 && t > stopTime + 0.01) maxAfterStop = std::max(maxAfterStop, std::abs(v));
    }
    const double deceleration = (v1 - v2) / (t2 - t1);
    std::cout << "rolling deceleration sim " << deceleration << " theory " << expectedDeceleration
              << ", stop time sim " << stopTime << " theory " << expectedStopTime << ", max |v| after stop "
              << maxAfterStop << "\n";
    EXPECT_NEAR(deceleration / expectedDeceleration, 1.0, 0.01);
    EXPECT_NEAR(stopTime / expectedStopTime, 1.0, 0.02);
    EXPECT_LT(maxAfterStop, 1e-3 * v0);
    EXPECT_LT(dem.particles().angularVelocity[0].norm(), 1e-3 * v0 / radius);
}

// Free spin about the contact normal decays linearly under the CDT torque,
// I dw/dt = -mu_r m g R  =>  dw/dt = -(5/2) mu_r g / R, and stops without reversing
// (the torque is limited to what stops the spin within a step). Tolerance 0.5 % on the
// decay rate (delta/R = 1.4e-4), and w never changes sign.
TEST(RollingFriction, FreeSpinDecaysAndStops)
{
    DEMSystem dem(settingsWithGravity(Vec3(0, -g, 0)));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    addFloor(dem);
    const double w0 = 5.0;
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(0, radius - staticOverlap(), 0);
    p.angularVelocity = Vec3(0, w0, 0);
    dem.addParticle(p);
    const double rate = 2.5 * 0.005 * g / radius;
    const double stopTime = w0 / rate;
    const double dt = 1e-6;
    bool reversed = false;
    double wHalf = 0.0;
    const std::size_t steps = static_cast<std::size_t>(1.2 * stopTime / dt);
    for (std::size_t k = 1; k <= steps; ++k) {
        dem.step(dt);
        const double w = dem.particles().angularVelocity[0].y();
        if (w < 0.0) reversed = true;
        if (k == static_cast<std::size_t>(0.5 * stopTime / dt)) wHalf = w;
    }
    const double measuredRate = (w0 - wHalf) / (0.5 * stopTime);
    std::cout << "spin decay sim " << measuredRate << " theory " << rate << "\n";
    EXPECT_NEAR(measuredRate / rate, 1.0, 5e-3);
    EXPECT_FALSE(reversed);
    EXPECT_EQ(dem.particles().angularVelocity[0].norm(), 0.0);
}

// Energy with e = 1, mu = 0: five spheres bouncing in a closed box under gravity.
// Kinetic + potential + Hertz elastic energy is conserved by velocity Verlet to
// O(dt^2): tolerance 2e-4 relative over 50 ms (about 100 wall/particle impacts).
TEST(Energy, ConservedForElasticFrictionlessSpheresInABox)
{
    DEMSystem dem(settingsWithGravity(Vec3(0, -g, 0)));
    setMaterials(dem, interaction(1.0, 0.0, 0.0), interaction(1.0, 0.0, 0.0));
    addSurface(dem, boxSurface(Vec3(0, 0, 0), Vec3(0.012, 0.012, 0.012), 3));
    RandomGenerator random(7);
    for (int k = 0; k < 5; ++k) {
        ParticleInit p;
        p.radius = radius;
        p.position = Vec3(0.002 + 0.002 * k, 0.003 + 0.0015 * k, 0.006 + 0.0008 * (k % 3));
        p.velocity = Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        dem.addParticle(p);
    }
    const double dt = 1e-6;
    dem.step(dt);
    const double initial = dem.kineticEnergy() + dem.potentialEnergy() + dem.elasticEnergy();
    double maxDeviation = 0.0;
    std::uint64_t onsets = 0;
    for (int k = 0; k < 50000; ++k) {
        dem.step(dt);
        const double energy = dem.kineticEnergy() + dem.potentialEnergy() + dem.elasticEnergy();
        maxDeviation = std::max(maxDeviation, std::abs(energy - initial) / initial);
    }
    for (const auto& region : dem.contactStatistics().regions) onsets += region.ppOnsets + region.pwOnsets;
    std::cout << "energy max relative deviation " << maxDeviation << " over " << onsets << " impacts\n";
    EXPECT_LT(maxDeviation, 2e-4);
    EXPECT_GT(onsets, 50u);
    EXPECT_EQ(dem.massAccount().lostCount, 0u);
}

// A cluster of 125 base-case particles thrown around a closed box with gravity: none is
// lost (penetrated/escaped), all centres stay inside, the state stays healthy, and the
// mass account balances to round-off.
TEST(Cluster, ConfinedClusterLosesNoParticle)
{
    DEMSystem dem(settingsWithGravity(Vec3(0, -g, 0)));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    const double side = 0.025;
    addSurface(dem, boxSurface(Vec3(0, 0, 0), Vec3(side, side, side), 5));
    RandomGenerator random(11);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k) {
                ParticleInit p;
                p.radius = random.uniform(1.15e-3, 1.65e-3);
                p.position = Vec3(0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0.0025 + 0.005 * k);
                p.velocity = Vec3(random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-3, 3));
                dem.addParticle(p);
            }
    for (int k = 0; k < 60000; ++k) dem.step(1e-6);
    const MassAccount account = dem.massAccount();
    EXPECT_EQ(account.lostCount, 0u);
    EXPECT_EQ(account.inDomainCount, 125u);
    for (std::size_t i = 0; i < dem.particles().ownedCount(); ++i) {
        const Vec3& x = dem.particles().position[i];
        EXPECT_TRUE((x.array() > 0.0).all() && (x.array() < side).all());
    }
    EXPECT_TRUE(dem.checkState().healthy) << dem.checkState().summary();
    EXPECT_NEAR(account.injectedMass, account.inDomainMass + account.exitedMass + account.lostMass,
                1e-14 * account.injectedMass);
}
