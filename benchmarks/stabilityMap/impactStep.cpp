// Stability map, DEM half: head-on particle-particle and particle-wall impacts of the
// base-case material with the DEM step swept from 1e-7 s to 1e-4 s.
//
// Per step it measures, worst over four contact-onset phases (the surfaces first touch
// at 1/8, 3/8, 5/8, 7/8 of a step's travel, since at coarse steps the result depends
// on where in a step the contact begins):
//   restitution e against its value at the smallest step (e_ref),
//   kinetic energy after / before (> 1: the integration created energy),
//   peak overlap against the elastic Hertz peak overlap (Johnson eq. 11.23,
//   formulas::hertzPeakOverlap), and the overlap / radius,
//   non-finite state, lost particles (a wall passed), what DEMSystem::checkState says,
// and the verdict of the core's time-step check (TimeStepCheck.hpp) for that particle and
// impact speed. The step is given as dt / T_R (Rayleigh time of the particle) and as
// steps per Hertz contact t_c / dt (formulas::hertzContactTime of the pair).
// Both ratios are independent of the radius for one material (T_R and t_c scale with R,
// the overlap / R does not depend on R), so one radius, the smallest of the base case
// (1.15 mm, the one the guard checks), stands for all.
//
// Output: a text table on stdout (rows per case and step, then the boundary per case).

#include "StabilitySetup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace stabilityMap;

namespace {

struct ImpactCase {
    bool wall;     ///< particle-wall (else two equal particles head-on)
    double speed;  ///< approach (relative) normal speed [m/s]
};

struct ImpactOutcome {
    double restitution = std::numeric_limits<double>::quiet_NaN();
    double energyRatio = std::numeric_limits<double>::quiet_NaN();  ///< kinetic after / before
    double peakOverlap = 0.0;                                       ///< [m]
    bool nonFinite = false, lost = false, separated = false;
    std::string caught;  ///< problems DEMSystem::checkState reported during the run ("" = none)
};

// The kinds of problem checkState names, by a keyword of its message.
std::string problemKinds(const StateDiagnosis& diagnosis)
{
    std::string kinds;
    auto add = [&kinds](const char* kind) {
        if (kinds.find(kind) == std::string::npos) kinds += (kinds.empty() ? "" : "+") + std::string(kind);
    };
    for (const std::string& problem : diagnosis.problems) {
        if (problem.find("NaN") != std::string::npos) add("NaN");
        else if (problem.find("speed") != std::string::npos) add("speed");
        else if (problem.find("overlap") != std::string::npos) add("overlap");
        else if (problem.find("lost") != std::string::npos) add("lost");
        else add("other");
    }
    return kinds;
}

ImpactOutcome runImpact(const ImpactCase& impact, double radius, double dt, double onsetPhase,
                        double contactTime)
{
    DEMSystem dem(settingsWithGravity(Vec3::Zero()));
    setBaseMaterials(dem);
    // Surface gap closed in (1 - onsetPhase) of one step: contact begins at that phase.
    const double gap = onsetPhase * impact.speed * dt + 1e-12;
    if (impact.wall) {
        addFloor(dem);
        ParticleInit p;
        p.radius = radius;
        p.position = Vec3(0.0, radius + gap, 0.0);
        p.velocity = Vec3(0.0, -impact.speed, 0.0);
        dem.addParticle(p);
    } else {
        ParticleInit a, b;
        a.radius = b.radius = radius;
        a.position = Vec3(-radius - 0.5 * gap, 0.0, 0.0);
        b.position = Vec3(radius + 0.5 * gap, 0.0, 0.0);
        a.velocity = Vec3(0.5 * impact.speed, 0.0, 0.0);
        b.velocity = Vec3(-0.5 * impact.speed, 0.0, 0.0);
        dem.addParticle(a);
        dem.addParticle(b);
    }
    const std::size_t count = dem.particles().ownedCount();
    const double energyBefore = dem.kineticEnergy();
    ImpactOutcome outcome;
    bool touched = false;
    // A contact lasts about t_c; 10 t_c plus 20 steps is ample for any stable run.
    const std::size_t maxSteps = static_cast<std::size_t>(10.0 * contactTime / dt) + 20;
    for (std::size_t k = 0; k < maxSteps; ++k) {
        dem.step(dt);
        const StateDiagnosis diagnosis = dem.checkState();
        if (!diagnosis.healthy) {
            const std::string kinds = problemKinds(diagnosis);
            if (outcome.caught.find(kinds) == std::string::npos) {
                outcome.caught += (outcome.caught.empty() ? "" : "+") + kinds;
            }
        }
        const ParticleStore& p = dem.particles();
        if (p.ownedCount() < count) {
            outcome.lost = true;
            break;
        }
        double overlap = 0.0, normalVelocity = 0.0;
        bool finite = true;
        for (std::size_t i = 0; i < p.ownedCount(); ++i) {
            finite = finite && p.position[i].allFinite() && p.velocity[i].allFinite();
        }
        if (!finite) {
            outcome.nonFinite = true;
            break;
        }
        if (impact.wall) {
            overlap = radius - p.position[0].y();
            normalVelocity = p.velocity[0].y();
        } else {
            const std::size_t ia = static_cast<std::size_t>(p.indexOf(0));
            const std::size_t ib = static_cast<std::size_t>(p.indexOf(1));
            overlap = 2.0 * radius - (p.position[ib] - p.position[ia]).norm();
            normalVelocity = p.velocity[ib].x() - p.velocity[ia].x();
        }
        if (overlap > 0.0) {
            touched = true;
            outcome.peakOverlap = std::max(outcome.peakOverlap, overlap);
        } else if (touched) {
            outcome.separated = true;
            outcome.restitution = normalVelocity / impact.speed;
            outcome.energyRatio = dem.kineticEnergy() / energyBefore;
            break;
        }
    }
    return outcome;
}

std::string caseName(const ImpactCase& impact)
{
    char name[64];
    std::snprintf(name, sizeof name, "%s_%g", impact.wall ? "pw" : "pp", impact.speed);
    return name;
}

constexpr double restitutionTolerance = 0.05;  // accuracy failure: |e / e_ref - 1| > 5 %
constexpr double overlapLimit = 1.5;           // failure: peak overlap > 1.5 x elastic Hertz

/// One case at one step, worst over the onset phases.
struct StepResult {
    double restitution = 0.0;       ///< of the phase with the largest error
    double restitutionError = 0.0;  ///< max |e / e_ref - 1|
    double energyRatio = 0.0;       ///< max kinetic after / before
    double peakOverlap = 0.0;       ///< max [m]
    bool nonFinite = false, lost = false, stuck = false;
    std::string caught;             ///< checkState problem kinds during the runs
    std::string verdict;            ///< "" = stable, else the failed criteria
    bool separated() const { return !nonFinite && !lost && !stuck; }
    /// Energy created, NaN, wall passed or no separation: the integration is unstable,
    /// not only inaccurate.
    bool unstable() const { return !separated() || energyRatio > 1.0; }
};

struct CaseConstants {
    double radius, contactTime, hertzOverlap;
};

StepResult evaluateStep(const ImpactCase& impact, const CaseConstants& constants, double dt,
                        double referenceRestitution, const std::vector<double>& phases)
{
    StepResult result;
    double restitutionSum = 0.0;
    for (double phase : phases) {
        const ImpactOutcome o = runImpact(impact, constants.radius, dt, phase, constants.contactTime);
        result.nonFinite = result.nonFinite || o.nonFinite;
        result.lost = result.lost || o.lost;
        result.stuck = result.stuck || (!o.separated && !o.nonFinite && !o.lost);
        if (!o.caught.empty() && result.caught.find(o.caught) == std::string::npos) {
            result.caught += (result.caught.empty() ? "" : "+") + o.caught;
        }
        result.peakOverlap = std::max(result.peakOverlap, o.peakOverlap);
        if (!o.separated) continue;
        restitutionSum += o.restitution;
        result.energyRatio = std::max(result.energyRatio, o.energyRatio);
        const double error = referenceRestitution > 0.0 ? std::abs(o.restitution / referenceRestitution - 1.0) : 0.0;
        if (error >= result.restitutionError) {
            result.restitutionError = error;
            result.restitution = o.restitution;
        }
    }
    if (referenceRestitution <= 0.0) result.restitution = restitutionSum / phases.size();  // the reference itself
    auto fail = [&result](const char* reason) {
        result.verdict += (result.verdict.empty() ? "" : ",") + std::string(reason);
    };
    if (result.nonFinite) fail("NaN");
    if (result.lost) fail("lost");
    if (result.stuck) fail("noSeparation");
    if (result.separated() && result.restitutionError > restitutionTolerance) fail("e");
    if (result.separated() && result.energyRatio > 1.0) fail("energy");
    if (result.peakOverlap > overlapLimit * constants.hertzOverlap) fail("overlap");
    return result;
}

/// Smallest failing dt between a passing and a failing step (log bisection, 10 halvings:
/// 0.1 % of the bracket ratio); `fails` decides.
template <class Fails>
double bisectBoundary(double passing, double failing, Fails fails)
{
    for (int k = 0; k < 10; ++k) {
        const double middle = std::sqrt(passing * failing);
        (fails(middle) ? failing : passing) = middle;
    }
    return failing;
}

} // namespace

int main()
{
    const double radius = smallestRadius;
    const double mass = formulas::sphereMass(radius, baseCase::particleMaterial().density);
    const double rayleigh = rayleighTime(radius);
    // The analytic restitution of the model as the unit tests document it
    // (tests/unit/ImpactTest.cpp, Restitution.AchievedAgainstInputCurve: input e = 0.4 with
    // the default clipped normal force gives e = 0.472 at dt = 1e-7 s).
    const double documentedRestitution = 0.472;
    const std::vector<double> phases{0.125, 0.375, 0.625, 0.875};
    const std::vector<double> boundaryPhases{0.0625, 0.1875, 0.3125, 0.4375, 0.5625, 0.6875, 0.8125, 0.9375};
    std::vector<double> steps;
    for (int k = 0; k <= 18; ++k) steps.push_back(1e-7 * std::pow(10.0, k / 6.0));
    std::vector<ImpactCase> cases;
    for (bool wall : {false, true}) {
        for (double speed : {1.0, 5.0, 10.0, 15.0}) cases.push_back({wall, speed});
    }

    DEMSystem guardSystem(settingsWithGravity(Vec3::Zero()));
    setBaseMaterials(guardSystem);
    const MaterialPairTable& table = guardSystem.materials();
    // The deployed guard: smallest particle 1.15 mm, maxImpactSpeed 15 m/s (demCloud default
    // and base case A). Its limits as steps: warning above min(0.2 T_R, t_c / 20), error
    // above min(0.3 T_R, t_c / 10), t_c the shorter of the pair and the wall contact.
    const TimeStepReport deployed = checkTimeStep(1e-6, radius, 0, table, 15.0);
    const double deployedWarning = std::min(0.2 * deployed.rayleighTime, deployed.contactTime / 20.0);
    const double deployedError = std::min(0.3 * deployed.rayleighTime, deployed.contactTime / 10.0);

    std::printf("# radius %.3g m (smallest of the base case), mass %.4g kg, T_R %.4g s\n", radius, mass, rayleigh);
    std::printf("# material: rho 1123 kg/m^3, G 1e7 Pa, nu 0.3, e 0.4, mu_s 0.3, mu_r 0.005; wall G 7.93e10 Pa,"
                " nu 0.3; clipped normal force (default)\n");
    std::printf("# e_doc: restitution the unit tests document for input e = 0.4 (clipped): %.3f\n",
                documentedRestitution);
    std::printf("# worst of %zu contact-onset phases per row; steps/contact = t_c(pair, speed) / dt;"
                " guard = core's checkTimeStep for this particle at this speed\n", phases.size());
    std::printf("# failure: |e/e_ref - 1| > %.0f %% | KE after/before > 1 | overlap > %.1f x Hertz | NaN | lost |"
                " no separation\n", 100.0 * restitutionTolerance, overlapLimit);
    std::printf("# deployed guard (R 1.15 mm, 15 m/s): %s\n", deployed.message.c_str());
    std::printf("#   -> warning above dt = %.3g s (dt/T_R %.3g), error above dt = %.3g s (dt/T_R %.3g)\n",
                deployedWarning, deployedWarning / rayleigh, deployedError, deployedError / rayleigh);
    std::printf("# columns: case speed[m/s] dt[s] dt/T_R steps/contact guard e_ref e_worst |e/e_ref-1|max "
                "KEafter/before_max overlap/Hertz_max overlap/overlap_ref overlap/R_max checkState verdict\n");

    struct Boundary {
        std::string name;
        double contactTime = 0.0, guardError = 0.0, guardWarning = 0.0;
        double accuracy = 0.0, stability = 0.0;  // bisected first failing dt (0: none in the sweep)
        std::string accuracyReason, stabilityReason, caughtAtStability;
        StepResult reference;
        double referenceRestitution = 0.0, referenceOverlap = 0.0, hertzOverlap = 0.0;
    };
    std::vector<Boundary> boundaries;

    for (const ImpactCase& impact : cases) {
        const double effectiveMass = impact.wall ? mass : 0.5 * mass;
        const double effectiveRadius = impact.wall ? radius : 0.5 * radius;
        const double modulus = impact.wall ? particleWallModulus() : particleParticleModulus();
        const CaseConstants constants{
            radius, formulas::hertzContactTime(effectiveMass, effectiveRadius, modulus, impact.speed),
            formulas::hertzPeakOverlap(effectiveMass, effectiveRadius, modulus, impact.speed)};
        const TimeStepReport guardLimits = checkTimeStep(1e-6, radius, 0, table, impact.speed);
        Boundary boundary;
        boundary.name = caseName(impact);
        boundary.contactTime = constants.contactTime;
        boundary.hertzOverlap = constants.hertzOverlap;
        boundary.guardWarning = std::min(0.2 * guardLimits.rayleighTime, guardLimits.contactTime / 20.0);
        boundary.guardError = std::min(0.3 * guardLimits.rayleighTime, guardLimits.contactTime / 10.0);
        double lastAccurate = 0.0, lastStable = 0.0;
        for (std::size_t s = 0; s < steps.size(); ++s) {
            const double dt = steps[s];
            const StepResult r = evaluateStep(impact, constants, dt, boundary.referenceRestitution, phases);
            if (s == 0) {
                boundary.referenceRestitution = r.restitution;
                boundary.referenceOverlap = r.peakOverlap;
            }
            const TimeStepReport guard = checkTimeStep(dt, radius, 0, table, impact.speed);
            char e[16] = "nan", error[16] = "nan", energy[16] = "nan";
            if (r.separated()) {
                std::snprintf(e, sizeof e, "%.4f", r.restitution);
                std::snprintf(error, sizeof error, "%.5f", r.restitutionError);
                std::snprintf(energy, sizeof energy, "%.4g", r.energyRatio);
            }
            std::printf("%s %4.0f %9.3e %8.4f %9.2f %-7s %.4f %7s %8s %9s %7.4f %7.4f %7.4f %-18s %s\n",
                        impact.wall ? "pw" : "pp", impact.speed, dt, dt / rayleigh, constants.contactTime / dt,
                        statusName(guard.status), boundary.referenceRestitution, e, error, energy,
                        r.peakOverlap / constants.hertzOverlap, r.peakOverlap / boundary.referenceOverlap,
                        r.peakOverlap / radius, r.caught.empty() ? "healthy" : r.caught.c_str(),
                        r.verdict.empty() ? "stable" : ("FAIL:" + r.verdict).c_str());
            if (std::abs(dt / 1e-6 - 1.0) < 1e-9) boundary.reference = r;
            if (r.verdict.empty() && boundary.accuracy == 0.0) lastAccurate = dt;
            if (!r.verdict.empty() && boundary.accuracy == 0.0) boundary.accuracy = dt;
            if (!r.unstable() && boundary.stability == 0.0) lastStable = dt;
            if (r.unstable() && boundary.stability == 0.0) boundary.stability = dt;
        }
        // Refine both boundaries with twice the onset phases.
        if (boundary.accuracy > 0.0) {
            boundary.accuracy = bisectBoundary(lastAccurate, boundary.accuracy, [&](double dt) {
                return !evaluateStep(impact, constants, dt, boundary.referenceRestitution, boundaryPhases).verdict.empty();
            });
            boundary.accuracyReason =
                evaluateStep(impact, constants, boundary.accuracy, boundary.referenceRestitution, boundaryPhases).verdict;
        }
        if (boundary.stability > 0.0) {
            boundary.stability = bisectBoundary(lastStable, boundary.stability, [&](double dt) {
                return evaluateStep(impact, constants, dt, boundary.referenceRestitution, boundaryPhases).unstable();
            });
            const StepResult r =
                evaluateStep(impact, constants, boundary.stability, boundary.referenceRestitution, boundaryPhases);
            boundary.stabilityReason = r.verdict;
            boundary.caughtAtStability = r.caught.empty() ? "not caught" : r.caught;
        }
        boundaries.push_back(boundary);
    }

    std::printf("#\n# reference dt = 1e-6 s (dt/T_R %.4f):\n", 1e-6 / rayleigh);
    for (const Boundary& b : boundaries) {
        std::printf("#   %-6s e %.4f (e_ref %.4f, %+.2f %%; e_doc %.3f), KE after/before %.4f, overlap/Hertz %.4f"
                    " (damped e = 0.4: the elastic peak is not reached), overlap/R %.4f (elastic Hertz %.4f)\n",
                    b.name.c_str(), b.reference.restitution, b.referenceRestitution,
                    100.0 * (b.reference.restitution / b.referenceRestitution - 1.0), documentedRestitution,
                    b.reference.energyRatio, b.reference.peakOverlap / b.hertzOverlap, b.reference.peakOverlap / radius,
                    b.hertzOverlap / radius);
    }
    std::printf("#   deployed guard at dt = 1e-6 s: %s\n", deployed.message.c_str());
    std::printf("#\n# boundaries per case, bisected (10 halvings, %zu onset phases):\n", boundaryPhases.size());
    std::printf("#   accuracy: first dt with |e/e_ref - 1| > 5 %% (or any other failure)\n");
    std::printf("#   stability: first dt with energy created, NaN, a lost particle or no separation\n");
    std::printf("# case accuracy_dt dt/T_R steps/contact reason stability_dt dt/T_R steps/contact reason checkState"
                " guardError_dt guardWarning_dt accuracy/guardError stability/guardError\n");
    for (const Boundary& b : boundaries) {
        std::printf("boundary %-6s %9.3e %7.4f %6.2f %-8s %9.3e %7.4f %6.2f %-18s %-14s %9.3e %9.3e %5.2f %5.2f\n",
                    b.name.c_str(), b.accuracy, b.accuracy / rayleigh, b.contactTime / b.accuracy,
                    b.accuracyReason.c_str(), b.stability, b.stability / rayleigh, b.contactTime / b.stability,
                    b.stabilityReason.c_str(), b.caughtAtStability.c_str(), b.guardError, b.guardWarning,
                    b.accuracy / b.guardError, b.stability / b.guardError);
    }
    std::printf("deployed %9.3e %9.3e %9.3e\n", deployedWarning, deployedError, rayleigh);
    return 0;
}
