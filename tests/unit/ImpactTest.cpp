// Binary impacts against Hertz theory and rigid-body impact theory.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

using namespace demTest;

namespace {

constexpr double radius = 1.4e-3;

struct ImpactResult {
    double contactDuration = 0.0;
    double peakOverlap = 0.0;
    double peakForce = 0.0;
    Vec3 velocityAfter = Vec3::Zero();
    Vec3 angularVelocityAfter = Vec3::Zero();
};

// Two equal spheres approaching head-on along x with relative speed `speed`.
// gap: the distance between the surfaces at the start [m] (it sets where in a step the touch falls).
ImpactResult particleParticleImpact(double speed, const InteractionProperties& properties, NormalDamping damping,
                                    double dt, double gap = 2e-6)
{
    DEMSettings settings = settingsWithGravity(Vec3::Zero());
    settings.contactModel.normalDamping = damping;
    DEMSystem dem(settings);
    setMaterials(dem, properties, properties);
    ParticleInit a, b;
    a.radius = b.radius = radius;
    a.position = Vec3(-radius - 0.5 * gap, 0, 0);
    b.position = Vec3(radius + 0.5 * gap, 0, 0);
    a.velocity = Vec3(0.5 * speed, 0, 0);
    b.velocity = Vec3(-0.5 * speed, 0, 0);
    dem.addParticle(a);
    dem.addParticle(b);
    ImpactResult result;
    bool touched = false;
    for (int k = 0; k < 10'000'000; ++k) {
        dem.step(dt);
        const ParticleStore& p = dem.particles();
        const std::size_t ia = static_cast<std::size_t>(p.indexOf(0));
        const std::size_t ib = static_cast<std::size_t>(p.indexOf(1));
        const double overlap = 2.0 * radius - (p.position[ia] - p.position[ib]).norm();
        if (overlap > 0.0) {
            touched = true;
            result.contactDuration += dt;
            result.peakOverlap = std::max(result.peakOverlap, overlap);
            result.peakForce = std::max(result.peakForce, p.contactForce[ia].norm());
        } else if (touched) {
            result.velocityAfter = p.velocity[ia] - p.velocity[ib];
            break;
        }
    }
    return result;
}

// A sphere hitting a plane wall y = 0 with velocity (vt, -vn, 0).
ImpactResult particleWallImpact(double normalSpeed, double tangentialSpeed, const InteractionProperties& properties,
                                NormalDamping damping, double dt, double gap = 1e-6)
{
    DEMSettings settings = settingsWithGravity(Vec3::Zero());
    settings.contactModel.normalDamping = damping;
    DEMSystem dem(settings);
    setMaterials(dem, properties, properties);
    addSurface(dem, planeSurface(Vec3(-0.05, 0, -0.05), Vec3(0.1, 0, 0), Vec3(0, 0, 0.1), 4, 4, Vec3::UnitY()));
    ParticleInit a;
    a.radius = radius;
    a.position = Vec3(0, radius + gap, 0);
    a.velocity = Vec3(tangentialSpeed, -normalSpeed, 0);
    dem.addParticle(a);
    ImpactResult result;
    bool touched = false;
    for (int k = 0; k < 10'000'000; ++k) {
        dem.step(dt);
        const ParticleStore& p = dem.particles();
        const double overlap = radius - p.position[0].y();
        if (overlap > 0.0) {
            touched = true;
            result.contactDuration += dt;
            result.peakOverlap = std::max(result.peakOverlap, overlap);
            result.peakForce = std::max(result.peakForce, p.contactForce[0].norm());
        } else if (touched) {
            result.velocityAfter = p.velocity[0];
            result.angularVelocityAfter = p.angularVelocity[0];
            break;
        }
    }
    return result;
}

constexpr NormalDamping clippedReference = NormalDamping::clippedReference;

} // namespace

// Elastic head-on impact, 1 m/s, dt = 1e-7 s (about 1400 steps per contact).
// Tolerance 0.5 %: the duration is resolved to dt/t_c = 0.07 %, the peak overlap/force
// sampled at steps to O((dt/t_c)^2); 0.5 % leaves room for the contact onset/offset
// quantisation. The constant of the contact time is 2.868 (Johnson eq. 11.24, equal to
// 2.94 delta_max / v); the value 3.21 in the issue does not hold for E* defined with
// (1 - nu^2)/E and is not used - the simulation confirms 2.87.
TEST(HertzImpact, ParticleParticleMatchesHertzTheory)
{
    const double speed = 1.0, dt = 1e-7;
    const ImpactResult result = particleParticleImpact(speed, interaction(1.0, 0.0, 0.0), clippedReference, dt);
    const double m = baseMass(radius);
    const double effectiveMass = 0.5 * m, effectiveRadius = 0.5 * radius;
    const double effectiveModulus = particleEffectiveModulus();
    const double peakOverlap = formulas::hertzPeakOverlap(effectiveMass, effectiveRadius, effectiveModulus, speed);
    const double peakForce = formulas::hertzForce(effectiveRadius, effectiveModulus, peakOverlap);
    const double contactTime = formulas::hertzContactTime(effectiveMass, effectiveRadius, effectiveModulus, speed);
    const double scale = std::pow(effectiveMass * effectiveMass /
                                      (effectiveRadius * effectiveModulus * effectiveModulus * speed), 0.2);
    std::cout << "pp: t_c sim " << result.contactDuration << " theory " << contactTime << " (constant "
              << result.contactDuration / scale << "), delta_max sim " << result.peakOverlap << " theory "
              << peakOverlap << ", F_max sim " << result.peakForce << " theory " << peakForce << "\n";
    EXPECT_NEAR(result.contactDuration / contactTime, 1.0, 5e-3);
    EXPECT_NEAR(result.peakOverlap / peakOverlap, 1.0, 5e-3);
    EXPECT_NEAR(result.peakForce / peakForce, 1.0, 5e-3);
    // Elastic: the relative velocity reverses with |e| = 1 (Verlet, tolerance 1e-4).
    EXPECT_NEAR(result.velocityAfter.x() / -speed, -1.0 * -1.0, 1e-4);
}

TEST(HertzImpact, ParticleWallMatchesHertzTheory)
{
    const double speed = 1.0, dt = 1e-7;
    const ImpactResult result = particleWallImpact(speed, 0.0, interaction(1.0, 0.0, 0.0), clippedReference, dt);
    const double m = baseMass(radius);
    const double effectiveModulus = wallEffectiveModulus();
    const double peakOverlap = formulas::hertzPeakOverlap(m, radius, effectiveModulus, speed);
    const double peakForce = formulas::hertzForce(radius, effectiveModulus, peakOverlap);
    const double contactTime = formulas::hertzContactTime(m, radius, effectiveModulus, speed);
    std::cout << "pw: t_c sim " << result.contactDuration << " theory " << contactTime << ", delta_max sim "
              << result.peakOverlap << " theory " << peakOverlap << ", F_max sim " << result.peakForce
              << " theory " << peakForce << "\n";
    EXPECT_NEAR(result.contactDuration / contactTime, 1.0, 5e-3);
    EXPECT_NEAR(result.peakOverlap / peakOverlap, 1.0, 5e-3);
    EXPECT_NEAR(result.peakForce / peakForce, 1.0, 5e-3);
    EXPECT_NEAR(result.velocityAfter.y() / speed, 1.0, 1e-4);
}

// The reference case: a 10 m/s particle-particle impact reaches about 22 % of the radius
// overlap and the time step check accepts dt = 1e-6 s (the guards must not refuse it).
TEST(HertzImpact, ReferenceCaseTenMetresPerSecondIsAccepted)
{
    const ImpactResult result = particleParticleImpact(10.0, baseCase::particleParticle(), clippedReference, 1e-6);
    const double ratio = result.peakOverlap / radius;
    std::cout << "10 m/s pp: peak overlap / R = " << ratio << "\n";
    EXPECT_GT(ratio, 0.15);
    EXPECT_LT(ratio, 0.30);
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setMaterials(dem, baseCase::particleParticle(), baseCase::particleWall());
    ParticleInit p;
    p.radius = 1.15e-3;
    dem.addParticle(p);
    const TimeStepReport report = dem.checkTimeStep(1e-6, 10.0);
    std::cout << report.message << "\n";
    EXPECT_EQ(report.status, TimeStepReport::Status::ok);
    EXPECT_LT(report.rayleighRatio, 0.05);
    EXPECT_GT(report.stepsPerContact, 50.0);
    EXPECT_EQ(dem.checkTimeStep(2e-5, 10.0).status, TimeStepReport::Status::error);
}

// The delivered normal restitution of each form of the normal law (ContactModel.hpp:
// normalDamping), particle-particle and particle-wall, head-on at 5 m/s (a bend impact),
// written to restitution_curve.txt.
//  - At 1e-8 s, 100x finer than the reference DEM step (the law itself, resolved in 7000
//    steps): calibrated and unclipped deliver the set e, clippedReference the curve the
//    solver delivered before the calibration (0.1 -> 0.2527, 0.2 -> 0.3249, 0.4 -> 0.4720,
//    0.6 -> 0.6323, 0.8 -> 0.8081, 0.9 -> 0.9020: the scaled ODE's values,
//    RestitutionCalibration), each impact within 0.5 %.
//  - At the tutorials' DEM steps, 1e-6 s (reference) and 4e-6 s (fast), 25-100 steps a
//    contact: where in a step the touch falls changes a single impact's e (the damping's
//    dn^(1/4) start is not resolved within a step); the bend's impacts touch at every
//    point of a step, so the delivered e is their mean over the touch's place in the step:
//    8 impacts with the touch spread evenly over a step. Their mean is within 0.5 % of
//    the set e for calibrated and unclipped (the step form of the damping,
//    HertzMindlinNormal.hpp; with the damping at the half-step velocity instead, one
//    impact at e = 0.1 delivered 0.098 at 1e-6 s and 0.096 at 4e-6 s). The single impacts' spread
//    is written to the curve file, not asserted (a property of the step, stated in the
//    README's contact model section).
//  - The clip's step: in the step where the separating force turns negative the clipped
//    laws take the step's mean of max(0, F) (HertzMindlinNormal.hpp); with the clip of the
//    step's mean instead the calibrated law delivered 0.1989 for e = 0.2 particle-wall at
//    4e-6 s (-0.56 %), now 0.1991 (-0.47 %, the largest deviation of the table; 64 places
//    of the touch give the same mean as 8 to 1e-4, so it is the step's, not the sampling's).
TEST(Restitution, DeliveredAgainstSetForEveryNormalDamping)
{
    struct Expected {
        double set, clippedReference;
    };
    const Expected values[] = {{0.1, 0.2527}, {0.2, 0.3249}, {0.4, 0.4720},
                               {0.6, 0.6323}, {0.8, 0.8081}, {0.9, 0.9020}};
    const double speed = 5.0;
    const int phases = 8;
    std::ofstream curve("restitution_curve.txt");
    curve << "# dt e_set, then for calibrated, unclipped, clippedReference: pp (mean min max), pw (mean min max)"
             " over "
          << phases << " places of the touch in a step (one at 1e-8 s)\n";
    for (double dt : {1e-8, 1e-6, 4e-6}) {
        const int count = dt < 1e-7 ? 1 : phases;
        for (const Expected& value : values) {
            const InteractionProperties properties = interaction(value.set, 0.0, 0.0);
            curve << dt << ' ' << value.set;
            for (NormalDamping damping :
                 {NormalDamping::calibrated, NormalDamping::unclipped, NormalDamping::clippedReference}) {
                const double expected =
                    damping == NormalDamping::clippedReference ? value.clippedReference : value.set;
                for (const bool wall : {false, true}) {
                    double sum = 0.0, smallest = 1e300, largest = -1e300;
                    for (int k = 0; k < count; ++k) {
                        // the touch at (k + 1/2)/count of a step after a whole step of approach
                        const double gap = speed * dt * (1.0 + (k + 0.5) / count);
                        const double e =
                            wall ? particleWallImpact(speed, 0.0, properties, damping, dt, gap).velocityAfter.y() / speed
                                 : -particleParticleImpact(speed, properties, damping, dt, gap).velocityAfter.x() / speed;
                        sum += e;
                        smallest = std::min(smallest, e);
                        largest = std::max(largest, e);
                    }
                    const double mean = sum / count;
                    curve << ' ' << mean << ' ' << smallest << ' ' << largest;
                    if (damping == NormalDamping::clippedReference && dt > 1e-7) {
                        continue;  // the uncalibrated law's curve is the fine step's
                    }
                    EXPECT_NEAR(mean / expected, 1.0, 5e-3)
                        << nameOf(damping) << (wall ? " pw" : " pp") << ", e = " << value.set << ", dt = " << dt
                        << ": mean " << mean << " over " << count << " (" << smallest << " .. " << largest << ")";
                }
            }
            curve << '\n';
        }
    }
}

// The unclipped law pulls near separation (the price of its exact e); the clipped ones
// never do: the smallest normal force over the contact at e = 0.1.
TEST(Restitution, OnlyTheUnclippedLawPulls)
{
    const InteractionProperties properties = interaction(0.1, 0.0, 0.0);
    for (NormalDamping damping :
         {NormalDamping::calibrated, NormalDamping::unclipped, NormalDamping::clippedReference}) {
        DEMSettings settings = settingsWithGravity(Vec3::Zero());
        settings.contactModel.normalDamping = damping;
        DEMSystem dem(settings);
        setMaterials(dem, properties, properties);
        addSurface(dem, planeSurface(Vec3(-0.05, 0, -0.05), Vec3(0.1, 0, 0), Vec3(0, 0, 0.1), 4, 4, Vec3::UnitY()));
        ParticleInit a;
        a.radius = radius;
        a.position = Vec3(0, radius + 1e-6, 0);
        a.velocity = Vec3(0, -5.0, 0);
        dem.addParticle(a);
        double smallest = 0.0;
        bool touched = false;
        for (int k = 0; k < 1'000'000; ++k) {
            dem.step(1e-7);
            const double overlap = radius - dem.particles().position[0].y();
            if (overlap > 0.0) {
                touched = true;
                smallest = std::min(smallest, dem.particles().contactForce[0].y());
            } else if (touched) {
                break;
            }
        }
        if (damping == NormalDamping::unclipped) {
            EXPECT_LT(smallest, 0.0) << "the unclipped law pulls near separation";
        } else {
            EXPECT_EQ(smallest, 0.0) << nameOf(damping) << " must never pull";
        }
    }
}

TEST(Restitution, NormalDampingNames)
{
    for (const std::string& name : normalDampingNames()) {
        EXPECT_EQ(nameOf(normalDampingByName(name)), name);
    }
    EXPECT_THROW(normalDampingByName("linear"), InvalidParameter);
}

// Oblique impact in the gross-sliding regime (vt/vn well above 7/2 mu (1+e)): rigid-body
// impulse theory gives vt'/vt = 1 - mu (1+e) vn/vt (= 1 - mu(1+e)/tan(theta) with theta
// measured from the wall NORMAL) and w' = 2.5 mu (1+e) vn / R, e the achieved normal
// restitution. Tolerances: vt ratio 0.5 % absolute (the normal impulse is exact, the
// friction impulse follows it); spin 4 % (the lever arm is R - delta with delta/R up to
// 3 % at 1 m/s instead of R).
TEST(ObliqueImpact, GrossSlidingMatchesRigidBodyTheory)
{
    const double mu = 0.3, vn = 1.0;
    const InteractionProperties properties = interaction(0.4, mu, 0.0);
    for (double ratio : {2.5, 3.5, 5.0}) {
        const double vt = ratio * vn;
        const ImpactResult result = particleWallImpact(vn, vt, properties, clippedReference, 2e-7);
        const double e = result.velocityAfter.y() / vn;
        const double expectedRatio = 1.0 - mu * (1.0 + e) * vn / vt;
        const double expectedSpin = 2.5 * mu * (1.0 + e) * vn / radius;
        std::cout << "vt/vn " << ratio << ": vt'/vt " << result.velocityAfter.x() / vt << " theory "
                  << expectedRatio << ", |w'| " << result.angularVelocityAfter.norm() << " theory "
                  << expectedSpin << "\n";
        EXPECT_NEAR(result.velocityAfter.x() / vt, expectedRatio, 5e-3);
        EXPECT_NEAR(result.angularVelocityAfter.norm() / expectedSpin, 1.0, 0.04);
        // The spin sense: rolling forward (w_z < 0 for motion along +x on a floor).
        EXPECT_LT(result.angularVelocityAfter.z(), 0.0);
    }
}

// Small impact angles (stick regime) behave smoothly: sweeping vt/vn from 0.05 to 4 the
// tangential velocity ratio stays in [-1, 1] and changes by less than 0.15 between
// neighbouring angles (step 0.05 in vt/vn) - no jumps. Curve: oblique_impact_curve.txt.
TEST(ObliqueImpact, StickRegimeIsSmoothAndBounded)
{
    const InteractionProperties properties = interaction(0.4, 0.3, 0.0);
    std::ofstream curve("oblique_impact_curve.txt");
    curve << "# vt/vn vt'/vt (R w')/vt\n";
    double previous = 0.0;
    bool first = true;
    for (int k = 1; k <= 80; ++k) {
        const double ratio = 0.05 * k;
        const ImpactResult result = particleWallImpact(1.0, ratio, properties, clippedReference, 1e-6);
        const double tangentialRatio = result.velocityAfter.x() / ratio;
        curve << ratio << ' ' << tangentialRatio << ' ' << -radius * result.angularVelocityAfter.z() / ratio << '\n';
        EXPECT_LE(std::abs(tangentialRatio), 1.0 + 1e-9) << "vt/vn = " << ratio;
        if (!first) {
            EXPECT_LT(std::abs(tangentialRatio - previous), 0.15) << "jump at vt/vn = " << ratio;
        }
        previous = tangentialRatio;
        first = false;
    }
}
