// Injection by mass, outlets, the mass account, size distributions, RNG state, particle files.

#include "TestHelpers.hpp"

#include "pneuBendDEM/ParticleFile.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

using namespace demTest;

namespace {
constexpr double pipeRadius = 0.025;
constexpr double pipeLength = 0.15;

void setUpPipe(DEMSystem& dem, double massFlowRate, const SizeDistribution& sizes)
{
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    addSurface(dem, sweptPipe(straightCentreline(Vec3::Zero(), Vec3(pipeLength, 0, 0), 15), pipeRadius, 40, 0,
                              -Vec3::UnitY()));
    dem.addOutlet(Outlet::plane("outlet", Vec3(pipeLength, 0, 0), Vec3::UnitX(), pipeRadius));
    dem.addOutlet(Outlet::plane("inlet", Vec3::Zero(), -Vec3::UnitX(), pipeRadius));
    InjectorSettings injector;
    injector.name = "inlet";
    injector.massFlowRate = massFlowRate;
    injector.velocity = Vec3(7.0, 0, 0);
    dem.addInjector(injector, InjectionRegion::disc(Vec3::Zero(), Vec3::UnitX(), pipeRadius), sizes);
}

// Checks that no particle created in the last step overlaps another particle or a wall.
int countNewOverlaps(const DEMSystem& dem, ParticleId firstNewId)
{
    const ParticleStore& p = dem.particles();
    int overlaps = 0;
    for (std::size_t i = 0; i < p.ownedCount(); ++i) {
        if (p.id[i] < firstNewId) continue;
        for (std::size_t j = 0; j < p.ownedCount(); ++j) {
            if (j == i) continue;
            if ((p.position[i] - p.position[j]).norm() < p.radius[i] + p.radius[j]) ++overlaps;
        }
        if (dem.walls().distanceToNearestFacet(p.position[i], p.radius[i]) < p.radius[i]) ++overlaps;
    }
    return overlaps;
}
} // namespace

// Base mass flow (Gs = 31.1 kg/m^2 s over pi D^2/4 -> 0.061 kg/s) for 30 ms, with 10x
// that for a crowded inlet. Delivered = requested mass minus the accumulator, exactly
// (round-off 1e-12 relative); the accumulator stays below one particle mass plus the
// carried-over deficit of failed placements (none at 1x; at 10x the deficit stays below
// 5 % of the requested mass). No new particle ever overlaps; the account balances.
TEST(Injection, DeliversRequestedMassFlowWithoutOverlaps)
{
    for (double factor : {1.0, 10.0}) {
        DEMSystem dem(settingsWithGravity(Vec3(0, -9.81, 0)));
        const double massFlowRate =
            factor * InjectorSettings::massFlowFromFlux(31.1, pi * 4.0 * pipeRadius * pipeRadius / 4.0);
        setUpPipe(dem, massFlowRate, SizeDistribution::baseCaseUniform());
        const double dt = 1e-6;
        const int steps = 30000;
        int overlaps = 0;
        for (int k = 0; k < steps; ++k) {
            ParticleId firstNew = 0;
            for (ParticleId id : dem.particles().id) firstNew = std::max(firstNew, id + 1);
            const std::uint64_t before = dem.injector(0).injectedCount();
            dem.step(dt);
            if (dem.injector(0).injectedCount() != before) overlaps += countNewOverlaps(dem, firstNew);
        }
        const Injector& injector = dem.injector(0);
        const double requested = massFlowRate * steps * dt;
        const double maxParticleMass = baseMass(1.65e-3);
        std::cout << "factor " << factor << ": requested " << requested << " kg, injected " << injector.injectedMass()
                  << " kg (" << injector.injectedCount() << " particles), accumulator " << injector.massAccumulator()
                  << ", failed attempts " << injector.failedAttempts() << "\n";
        EXPECT_EQ(overlaps, 0);
        EXPECT_NEAR(injector.injectedMass() + injector.massAccumulator(), requested, 1e-12 * requested);
        if (factor == 1.0) {
            EXPECT_LT(injector.massAccumulator(), maxParticleMass);
        } else {
            EXPECT_LT(injector.massAccumulator(), maxParticleMass + 0.05 * requested);
        }
        const MassAccount account = dem.massAccount();
        EXPECT_EQ(account.lostCount, 0u);
        EXPECT_NEAR(account.injectedMass, account.inDomainMass + account.exitedMass + account.lostMass,
                    1e-12 * account.injectedMass);
        EXPECT_EQ(account.injectedCount, account.inDomainCount + account.exitedCount + account.lostCount);
        EXPECT_DOUBLE_EQ(account.injectedMass, injector.injectedMass());
    }
}

// Particles leave through the outlet and are counted with their mass (long run: 0.04 s,
// transit 0.15 m at 7 m/s = 21 ms).
TEST(Injection, OutletRemovesAndCountsParticles)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setUpPipe(dem, 0.061, SizeDistribution::fixed(1.4e-3));
    dem.run(1e-6, 40000);
    const MassAccount account = dem.massAccount();
    EXPECT_GT(dem.outlets()[0].exitedCount, 50u);
    EXPECT_EQ(account.exitedCount, dem.outlets()[0].exitedCount + dem.outlets()[1].exitedCount);
    EXPECT_NEAR(account.injectedMass, account.inDomainMass + account.exitedMass, 1e-12 * account.injectedMass);
    const auto removed = dem.takeRemovedParticles();
    EXPECT_EQ(removed.size(), account.exitedCount);
    EXPECT_EQ(account.lostCount, 0u);
}

// Both readings of "1.4 +- 0.25 mm": sample means of r^3 agree with meanCubedRadius()
// within 0.5 % (200k samples: the standard error is ~0.07 %), and the two readings
// differ in mean particle mass (by more than 1 %).
TEST(SizeDistribution, BothReadingsMatchTheirMeanMass)
{
    RandomGenerator random(3);
    for (const SizeDistribution& d : {SizeDistribution::baseCaseUniform(), SizeDistribution::baseCaseTruncatedNormal()}) {
        double sum = 0.0;
        const int samples = 200000;
        for (int k = 0; k < samples; ++k) {
            const double r = d.sample(random);
            ASSERT_GE(r, d.minRadius());
            ASSERT_LE(r, d.maxRadius());
            sum += r * r * r;
        }
        EXPECT_NEAR(sum / samples / d.meanCubedRadius(), 1.0, 5e-3);
    }
    const double uniform = SizeDistribution::baseCaseUniform().meanCubedRadius();
    const double normal = SizeDistribution::baseCaseTruncatedNormal().meanCubedRadius();
    std::cout << "mean particle mass: uniform " << formulas::sphereMass(std::cbrt(uniform), 1123.0)
              << " kg, truncated normal " << formulas::sphereMass(std::cbrt(normal), 1123.0) << " kg\n";
    EXPECT_GT(std::abs(normal / uniform - 1.0), 0.01);
    EXPECT_THROW(SizeDistribution::byName("lognormal", {}), InvalidParameter);
    EXPECT_THROW(SizeDistribution::uniform(2e-3, 1e-3), InvalidParameter);
}

TEST(RandomGenerator, StateRoundTripIsExact)
{
    RandomGenerator random(99);
    for (int k = 0; k < 1000; ++k) random.uniform01();
    std::stringstream state;
    random.write(state);
    std::vector<double> expected;
    for (int k = 0; k < 10; ++k) expected.push_back(random.standardNormal());
    RandomGenerator restored(1);
    restored.read(state);
    for (int k = 0; k < 10; ++k) EXPECT_EQ(restored.standardNormal(), expected[k]);
}

TEST(ParticleFile, ReadsManualParticles)
{
    std::istringstream file("# x y z vx vy vz wx wy wz radius [material]\n"
                            "0 0.01 0  1 0 0  0 0 0  1.4e-3\n\n"
                            "0.005 0.01 0  -1 0 0  0 0 10  1.2e-3 0 # second\n");
    const std::vector<ParticleInit> particles = readParticleFile(file, "test");
    ASSERT_EQ(particles.size(), 2u);
    EXPECT_EQ(particles[1].radius, 1.2e-3);
    EXPECT_EQ(particles[1].angularVelocity.z(), 10.0);
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    dem.addParticles(particles);
    EXPECT_EQ(dem.particles().ownedCount(), 2u);
    std::istringstream bad("0 0 0 1 2\n");
    EXPECT_THROW(readParticleFile(bad, "bad"), InvalidParameter);
    std::istringstream negative("0 0 0 0 0 0 0 0 0 -1e-3\n");
    EXPECT_THROW(readParticleFile(negative, "neg"), InvalidParameter);
}
