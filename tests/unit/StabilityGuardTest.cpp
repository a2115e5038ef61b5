// The stability map's regression tests (benchmarks/stabilityMap): a DEM step past the
// time-step guard's limits is refused with the parameter and the limit named, the guard's
// error limit lies inside the stable region, and a run at a step far beyond stability is
// caught by DEMSystem::checkState instead of running on with garbage.
// Numbers quoted from benchmarks/stabilityMap/results/impactStep.txt (R = 1.15 mm).

#include "TestHelpers.hpp"

#include "pneuBendDEM/TimeStepCheck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

using namespace demTest;

namespace {

constexpr double smallestRadius = 1.15e-3;  // base case 1.4 +- 0.25 mm: the guard's particle

struct StabilityImpact {
    double restitution = 0.0;    ///< normal speed after / before (0 if it never separated)
    double energyRatio = 0.0;    ///< kinetic energy after / before
    double maxOverlapRatio = 0.0;
    bool lost = false;
    StateDiagnosis firstUnhealthy;  ///< the first failed checkState, if any
    StateDiagnosis finalState;      ///< checkState when the run ended
};

// One head-on impact of base-case particles (two equal ones, or one against the floor
// y = 0), surfaces 1e-9 m apart at the start; checkState after every step.
StabilityImpact impact(bool wall, double speed, double dt)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    ParticleInit a, b;
    a.radius = b.radius = smallestRadius;
    if (wall) {
        addSurface(dem, planeSurface(Vec3(-0.05, 0, -0.05), Vec3(0.1, 0, 0), Vec3(0, 0, 0.1), 4, 4, Vec3::UnitY()));
        a.position = Vec3(0, smallestRadius + 1e-9, 0);
        a.velocity = Vec3(0, -speed, 0);
        dem.addParticle(a);
    } else {
        a.position = Vec3(-smallestRadius - 0.5e-9, 0, 0);
        b.position = Vec3(smallestRadius + 0.5e-9, 0, 0);
        a.velocity = Vec3(0.5 * speed, 0, 0);
        b.velocity = Vec3(-0.5 * speed, 0, 0);
        dem.addParticle(a);
        dem.addParticle(b);
    }
    const std::size_t count = dem.particles().ownedCount();
    const double energyBefore = dem.kineticEnergy();
    StabilityImpact result;
    result.firstUnhealthy.healthy = true;
    bool touched = false;
    for (int k = 0; k < 200'000; ++k) {
        dem.step(dt);
        const StateDiagnosis diagnosis = dem.checkState();
        if (!diagnosis.healthy && result.firstUnhealthy.healthy) result.firstUnhealthy = diagnosis;
        const ParticleStore& p = dem.particles();
        if (p.ownedCount() < count) {
            result.lost = true;
            break;
        }
        result.maxOverlapRatio = std::max(result.maxOverlapRatio, dem.maxOverlapRatio());
        const double overlap = wall ? smallestRadius - p.position[0].y()
                                    : 2.0 * smallestRadius - (p.position[1] - p.position[0]).norm();
        if (overlap > 0.0) {
            touched = true;
        } else if (touched) {
            result.restitution = wall ? p.velocity[0].y() / speed : (p.velocity[1].x() - p.velocity[0].x()) / speed;
            result.energyRatio = dem.kineticEnergy() / energyBefore;
            break;
        }
    }
    result.finalState = dem.checkState();
    return result;
}

bool mentions(const StateDiagnosis& diagnosis, const std::string& word)
{
    return std::any_of(diagnosis.problems.begin(), diagnosis.problems.end(),
                       [&word](const std::string& problem) { return problem.find(word) != std::string::npos; });
}

TimeStepReport guard(double dt, double maxImpactSpeed)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    ParticleInit p;
    p.radius = smallestRadius;
    dem.addParticle(p);
    return dem.checkTimeStep(dt, maxImpactSpeed);
}

} // namespace

// A step past 0.3 T_R is refused even when the contacts are resolved (1 mm/s impacts:
// t_c is 4x the 15 m/s value, 27 steps per contact at 0.35 T_R), and the message names
// dt/T_R and the limit. Exact: the classification has no tolerance; 0.25 T_R warns.
TEST(StabilityGuard, RefusesStepPastRayleighLimitNamingIt)
{
    const double slowImpact = 1e-3;
    const double rayleighTime = guard(1e-6, slowImpact).rayleighTime;
    const TimeStepReport refused = guard(0.35 * rayleighTime, slowImpact);
    std::cout << refused.message << "\n";
    EXPECT_EQ(refused.status, TimeStepReport::Status::error);
    EXPECT_GT(refused.stepsPerContact, 20.0);  // the contact criterion alone would pass
    EXPECT_NE(refused.message.find("error: "), std::string::npos);
    EXPECT_NE(refused.message.find("dt/T_R = 0.35"), std::string::npos);
    EXPECT_NE(refused.message.find("limit 0.2 warning / 0.3 error"), std::string::npos);
    EXPECT_EQ(guard(0.25 * rayleighTime, slowImpact).status, TimeStepReport::Status::warning);
    // A non-positive step is no step at all: InvalidParameter naming "timeStep".
    try {
        guard(0.0, slowImpact);
        ADD_FAILURE() << "dt = 0 accepted";
    } catch (const InvalidParameter& error) {
        EXPECT_EQ(error.parameter(), "timeStep");
    }
}

// Fewer than 10 steps per Hertz contact at maxImpactSpeed (the deployed 15 m/s) is
// refused although dt/T_R is below 0.2; the message names the steps and the limit.
TEST(StabilityGuard, RefusesTooFewStepsPerContactNamingIt)
{
    const double contactTime = guard(1e-6, 15.0).contactTime;
    const TimeStepReport refused = guard(contactTime / 8.0, 15.0);
    std::cout << refused.message << "\n";
    EXPECT_EQ(refused.status, TimeStepReport::Status::error);
    EXPECT_LT(refused.rayleighRatio, 0.2);  // the Rayleigh criterion alone would pass
    EXPECT_NEAR(refused.stepsPerContact, 8.0, 1e-9);
    EXPECT_NE(refused.message.find("steps per Hertz contact at 15 m/s"), std::string::npos);
    EXPECT_NE(refused.message.find("limit 20 warning / 10 error"), std::string::npos);
    EXPECT_EQ(guard(contactTime / 15.0, 15.0).status, TimeStepReport::Status::warning);
    // The reference setting is accepted: dt = 1e-6 s gives dt/T_R = 0.024, 59 steps.
    EXPECT_EQ(guard(1e-6, 15.0).status, TimeStepReport::Status::ok);
}

// The largest step the deployed guard accepts without error (t_c / 10 of the wall contact
// at 15 m/s, 5.9e-6 s) is inside the stable region: the map finds energy created only
// above 2.2e-5 s (3.7x) and the 5 % restitution error above 6.5e-6 s. At the limit the
// impacts lose energy as at dt = 1e-7 s (e^2 = 0.223): tolerance KE after/before < 0.25
// (> 1 would be energy created), and |e/e_fine - 1| < 6 % (the map: at most 4.6 % over
// four contact-onset phases; 6 % leaves room for the onset phase of this one run).
TEST(StabilityGuard, ErrorLimitLiesInsideTheStableRegion)
{
    const TimeStepReport limits = guard(1e-6, 15.0);
    const double largestAccepted = 0.999 * std::min(0.3 * limits.rayleighTime, limits.contactTime / 10.0);
    EXPECT_NE(guard(largestAccepted, 15.0).status, TimeStepReport::Status::error);
    for (bool wall : {false, true}) {
        const StabilityImpact fine = impact(wall, 15.0, 1e-7);
        const StabilityImpact coarse = impact(wall, 15.0, largestAccepted);
        std::cout << (wall ? "pw" : "pp") << " 15 m/s: e(1e-7) " << fine.restitution << ", e(" << largestAccepted
                  << ") " << coarse.restitution << ", KE ratio " << coarse.energyRatio << "\n";
        EXPECT_FALSE(coarse.lost);
        EXPECT_TRUE(coarse.firstUnhealthy.healthy) << coarse.firstUnhealthy.summary();
        EXPECT_LT(coarse.energyRatio, 0.25);
        EXPECT_NEAR(coarse.restitution / fine.restitution, 1.0, 0.06);
    }
}

// A 15 m/s wall impact at dt = 5e-5 s (1.2 T_R, 1.2 steps per contact): the particle ends
// up behind the wall. On the way checkState reports the overlap (0.65 R > 0.5 R), then
// the core removes the particle as lost and checkState reports that; the guard refuses
// that step in the first place. Exact (yes/no outcomes).
TEST(StabilityCheckState, CatchesParticleThroughWallAtUnstableStep)
{
    const double dt = 5e-5;
    EXPECT_EQ(guard(dt, 15.0).status, TimeStepReport::Status::error);
    const StabilityImpact result = impact(true, 15.0, dt);
    std::cout << "first: " << result.firstUnhealthy.summary() << "\nfinal: " << result.finalState.summary() << "\n";
    EXPECT_TRUE(result.lost);
    EXPECT_FALSE(result.firstUnhealthy.healthy);
    EXPECT_TRUE(mentions(result.firstUnhealthy, "overlapRatioLimit"));
    EXPECT_FALSE(result.finalState.healthy);
    EXPECT_TRUE(mentions(result.finalState, "lost"));
}

// A 15 m/s particle-particle impact at dt = 1e-4 s (2.4 T_R, 0.7 steps per contact): the
// overlap reaches about 1.1 R (the map), past overlapRatioLimit 0.5; checkState names it.
// Tolerance: only "above the limit" is asserted (the exact overlap depends on the onset).
TEST(StabilityCheckState, CatchesRunawayOverlapAtUnstableStep)
{
    const double dt = 1e-4;
    EXPECT_EQ(guard(dt, 15.0).status, TimeStepReport::Status::error);
    const StabilityImpact result = impact(false, 15.0, dt);
    std::cout << "max overlap/R " << result.maxOverlapRatio << ": " << result.firstUnhealthy.summary() << "\n";
    EXPECT_GT(result.maxOverlapRatio, 0.5);
    EXPECT_FALSE(result.firstUnhealthy.healthy);
    EXPECT_TRUE(mentions(result.firstUnhealthy, "overlapRatioLimit"));
}

// A 1 m/s particle-particle impact at dt = 1e-4 s creates energy (the map: KE x 100 and
// more) while speed (~10 m/s < speedLimit 200) and overlap (0.08 R < 0.5 R) stay within
// checkState's limits: its energy check (contact work plus stored Hertz energy, which
// contacts can only dissipate) catches it, and the start-up guard refuses the step. At the
// reference step 1e-6 s the same check stays quiet at every impact speed and for the wall.
// Tolerance: energy ratio > 2 (clearly created, not round-off).
TEST(StabilityCheckState, EnergyCreatingSlowImpactIsCaughtAndRefused)
{
    const double dt = 1e-4;
    const StabilityImpact result = impact(false, 1.0, dt);
    std::cout << "1 m/s at dt 1e-4: e " << result.restitution << ", KE after/before " << result.energyRatio
              << ", checkState " << (result.firstUnhealthy.healthy ? "healthy" : result.firstUnhealthy.summary())
              << "\n";
    EXPECT_GT(result.energyRatio, 2.0);
    EXPECT_FALSE(result.firstUnhealthy.healthy);
    EXPECT_TRUE(mentions(result.firstUnhealthy, "energyCreationLimit"));
    const TimeStepReport refused = guard(dt, 1.0);
    EXPECT_EQ(refused.status, TimeStepReport::Status::error);
    EXPECT_GT(refused.rayleighRatio, 0.3);
    for (const bool wall : {false, true}) {
        for (const double speed : {1.0, 5.0, 10.0, 15.0}) {
            const StabilityImpact reference = impact(wall, speed, 1e-6);
            EXPECT_TRUE(reference.firstUnhealthy.healthy)
                << (wall ? "wall " : "pair ") << speed << " m/s at 1e-6 s: " << reference.firstUnhealthy.summary();
        }
    }
}
