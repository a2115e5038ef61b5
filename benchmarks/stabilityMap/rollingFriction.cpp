// Stability map, DEM half: the constant directional torque (CDT) rolling resistance at
// small spin, with the DEM step swept from 1e-7 s to 3e-4 s.
//
// A base-case sphere (R = 1.4 mm) rests on the floor under gravity at the Hertz static
// overlap and starts with a small spin w0, in two motions:
//   spin: about the wall normal. The CDT torque mu_r N R alone decelerates it:
//         dw/dt = -mu_r R N / I, I = (2/5) m R^2, N = m g  =>  (5/2) mu_r g / R.
//   roll: rolling without slip along x (v0 = w0 R). The torque acts about the contact
//         point, where the inertia is I + m R^2 = (7/5) m R^2  =>  dw/dt = -(5/7) mu_r g / R
//         (tests/unit/RestingAndRollingTest.cpp: a = (5/7) mu_r g).
// The lever R - delta differs from R by delta/R = 1.4e-4, neglected.
// Per run it measures: the stopping time (first step end with |w| <= 1e-3 w0) against
// w0 / (dw/dt), i.e. the mean deceleration against the law; the deceleration over 10-80 %
// of the analytic stopping time (information: in the roll it carries the oscillation of
// the tangential spring, period about 0.4 ms, which at w0 = 0.01 rad/s is as long as the
// whole roll); whether the spin ever reversed (its component along w0 changed sign:
// chatter); the largest |w| / w0 from 1.1 x the analytic stopping time on (a spin that
// restarts or never stops); loss of the wall contact (the resting contact bouncing); NaN;
// and DEMSystem::checkState at the end.
//
// Output: a text table on stdout (rows per motion, w0 and step, then the boundaries).

#include "StabilitySetup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace stabilityMap;

namespace {

constexpr double radius = baseCase::meanRadius;
constexpr double gravity = 9.81;
// Failure: stopping time off the law by more than 5 % plus two steps (the stop is seen at
// a step end and the limiter stops the spin within a half kick, so it may lag by up to
// two steps without any error of the torque).
constexpr double stopTolerance = 0.05;
constexpr double residualTolerance = 1e-3;  // failure: |w| > 1e-3 w0 after the stop

struct RunResult {
    double rateRatio = 0.0;      ///< deceleration over 10-80 % of the stop / analytic
    double stopTimeRatio = 0.0;  ///< measured stopping time / analytic (0: never stopped)
    double residual = 0.0;       ///< max |w| / w0 from 1.1 x the analytic stopping time on
    bool reversed = false, bounced = false, nonFinite = false;
    std::string state;           ///< checkState at the end ("healthy" or its problems)
    std::string verdict;         ///< "" = pass
};

RunResult runSpin(bool rolling, double initialSpin, double dt)
{
    DEMSystem dem(settingsWithGravity(Vec3(0.0, -gravity, 0.0)));
    setBaseMaterials(dem);
    addFloor(dem);
    const double mass = formulas::sphereMass(radius, baseCase::particleMaterial().density);
    const double staticOverlap = formulas::hertzStaticOverlap(mass * gravity, radius, particleWallModulus());
    ParticleInit p;
    p.radius = radius;
    p.position = Vec3(-0.02, radius - staticOverlap, 0.0);
    // The spin axis and its sign: spin +y, roll along +x about -z.
    const Vec3 axis = rolling ? Vec3(0.0, 0.0, -1.0) : Vec3(0.0, 1.0, 0.0);
    p.angularVelocity = initialSpin * axis;
    if (rolling) p.velocity = Vec3(initialSpin * radius, 0.0, 0.0);
    dem.addParticle(p);
    const double mu = baseCase::particleWall().rollingFriction;
    const double deceleration = (rolling ? 5.0 / 7.0 : 5.0 / 2.0) * mu * gravity / radius;
    const double stopTime = initialSpin / deceleration;
    const std::size_t steps = static_cast<std::size_t>(1.5 * stopTime / dt) + 50;
    RunResult result;
    double measuredStop = -1.0;
    double timeA = -1.0, spinA = 0.0, timeB = -1.0, spinB = 0.0;
    for (std::size_t k = 1; k <= steps; ++k) {
        dem.step(dt);
        const ParticleStore& particles = dem.particles();
        if (particles.ownedCount() == 0) {
            result.bounced = true;  // lost: the sphere went through the floor
            break;
        }
        const Vec3& w = particles.angularVelocity[0];
        if (!w.allFinite() || !particles.position[0].allFinite()) {
            result.nonFinite = true;
            break;
        }
        const double t = k * dt;
        const double along = w.dot(axis);
        if (along < 0.0) result.reversed = true;
        if (dem.wallContactCount()[0] == 0) result.bounced = true;
        if (measuredStop < 0.0) {
            if (w.norm() <= residualTolerance * initialSpin) {
                measuredStop = t;
            } else {
                if (timeA < 0.0 && t >= 0.1 * stopTime) { timeA = t; spinA = along; }
                if (t <= 0.8 * stopTime) { timeB = t; spinB = along; }
            }
        }
        if (t >= 1.1 * stopTime) result.residual = std::max(result.residual, w.norm() / initialSpin);
    }
    if (timeA < 0.0 || timeB <= timeA) {
        // Coarse steps: fewer than two steps in the window; the mean over the run to the stop.
        timeA = 0.0;
        spinA = initialSpin;
        timeB = measuredStop > 0.0 ? measuredStop : steps * dt;
        spinB = 0.0;
    }
    result.rateRatio = (spinA - spinB) / (timeB - timeA) / deceleration;
    result.stopTimeRatio = measuredStop > 0.0 ? measuredStop / stopTime : 0.0;
    const StateDiagnosis diagnosis = dem.checkState();
    result.state = diagnosis.healthy ? "healthy" : "caught";
    auto fail = [&result](const char* reason) {
        result.verdict += (result.verdict.empty() ? "" : ",") + std::string(reason);
    };
    if (result.nonFinite) fail("NaN");
    if (result.bounced) fail("contactLost");
    if (result.reversed) fail("reversed");
    if (measuredStop < 0.0) fail("noStop");
    if (measuredStop > 0.0 && std::abs(measuredStop - stopTime) > stopTolerance * stopTime + 2.0 * dt) fail("stopTime");
    if (result.residual > residualTolerance) fail("residual");
    return result;
}

} // namespace

int main()
{
    const double rayleigh = rayleighTime(radius);
    std::vector<double> steps;
    for (int k = 0; k <= 21; ++k) steps.push_back(1e-7 * std::pow(10.0, k / 6.0));
    const std::vector<double> spins{0.01, 0.1, 1.0};

    DEMSystem guardSystem(settingsWithGravity(Vec3::Zero()));
    setBaseMaterials(guardSystem);
    const TimeStepReport guardBase = checkTimeStep(1e-6, radius, 0, guardSystem.materials(), 15.0);
    const TimeStepReport guardSmallest = checkTimeStep(1e-6, smallestRadius, 0, guardSystem.materials(), 15.0);
    auto errorLimit = [](const TimeStepReport& r) { return std::min(0.3 * r.rayleighTime, r.contactTime / 10.0); };
    auto warningLimit = [](const TimeStepReport& r) { return std::min(0.2 * r.rayleighTime, r.contactTime / 20.0); };

    std::printf("# sphere R %.3g m on the steel floor under g = 9.81 m/s^2, base-case material, mu_r 0.005 (CDT)\n",
                radius);
    std::printf("# T_R %.4g s; analytic deceleration spin (5/2) mu_r g / R = %.4g rad/s^2,"
                " roll (5/7) mu_r g / R = %.4g rad/s^2\n",
                rayleigh, 2.5 * 0.005 * gravity / radius, 5.0 / 7.0 * 0.005 * gravity / radius);
    std::printf("# failure: |t_stop - t_stop,analytic| > %.0f %% + 2 dt | spin reversed | |w|/w0 > %.0e after 1.1 x"
                " t_stop,analytic | wall contact lost | NaN | no stop\n", 100.0 * stopTolerance, residualTolerance);
    std::printf("# rate/analytic: deceleration over 10-80 %% of t_stop (coarse steps: the mean to the stop);"
                " in the roll it carries the tangential spring's oscillation (period ~0.4 ms)\n");
    std::printf("# guard at 15 m/s, R 1.4 mm: warning above %.3g s, error above %.3g s;"
                " R 1.15 mm (deployed): warning above %.3g s, error above %.3g s\n",
                warningLimit(guardBase), errorLimit(guardBase), warningLimit(guardSmallest),
                errorLimit(guardSmallest));
    std::printf("# columns: motion w0[rad/s] dt[s] dt/T_R steps_to_stop rate/analytic stop/analytic"
                " residual_after_stop reversed checkState verdict\n");
    struct Boundary {
        std::string name;
        double firstFailing = 0.0, lastPassing = 0.0;
        std::string reason;
        double rateAtReference = 0.0;
        bool reversedAnywhere = false;
    };
    std::vector<Boundary> boundaries;
    for (bool rolling : {false, true}) {
        for (double w0 : spins) {
            Boundary boundary;
            char name[32];
            std::snprintf(name, sizeof name, "%s_%g", rolling ? "roll" : "spin", w0);
            boundary.name = name;
            const double stopTime = w0 / ((rolling ? 5.0 / 7.0 : 2.5) * 0.005 * gravity / radius);
            for (double dt : steps) {
                const RunResult r = runSpin(rolling, w0, dt);
                std::printf("%-4s %5.2f %9.3e %8.4f %10.1f %8.5f %8.5f %9.2e %-3s %-8s %s\n",
                            rolling ? "roll" : "spin", w0, dt, dt / rayleigh, stopTime / dt, r.rateRatio,
                            r.stopTimeRatio, r.residual, r.reversed ? "yes" : "no", r.state.c_str(),
                            r.verdict.empty() ? "pass" : ("FAIL:" + r.verdict).c_str());
                if (std::abs(dt / 1e-6 - 1.0) < 1e-9) boundary.rateAtReference = r.rateRatio;
                boundary.reversedAnywhere = boundary.reversedAnywhere || r.reversed;
                if (r.verdict.empty() && boundary.firstFailing == 0.0) boundary.lastPassing = dt;
                if (!r.verdict.empty() && boundary.firstFailing == 0.0) {
                    boundary.firstFailing = dt;
                    boundary.reason = r.verdict;
                }
            }
            boundaries.push_back(boundary);
        }
    }
    std::printf("#\n# case lastPassing_dt dt/T_R firstFailing_dt dt/T_R reason rate/analytic_at_1e-6 reversed_anywhere\n");
    for (const Boundary& b : boundaries) {
        std::printf("boundary %-9s %9.3e %8.4f %9.3e %8.4f %-24s %.5f %s\n", b.name.c_str(), b.lastPassing,
                    b.lastPassing / rayleigh, b.firstFailing,
                    b.firstFailing / rayleigh, b.reason.empty() ? "-" : b.reason.c_str(), b.rateAtReference,
                    b.reversedAnywhere ? "yes" : "no");
    }
    std::printf("guard %9.3e %9.3e %9.3e %9.3e %9.3e\n", warningLimit(guardBase), errorLimit(guardBase),
                warningLimit(guardSmallest), errorLimit(guardSmallest), rayleigh);
    return 0;
}
