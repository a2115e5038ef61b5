#pragma once
// HertzMindlinNormal: the normal law of the Hertz-Mindlin (no slip) contact.
//
// Formulas (EDEM Theory Reference Guide, "Hertz-Mindlin (no slip)"; Tsuji et al. 1992):
//   Sn = 2 E* sqrt(R* dn)                                  normal stiffness
//   Fn = (4/3) E* sqrt(R*) dn^(3/2) - 2 sqrt(5/6) beta sqrt(Sn m*) vn
// with beta = ln e / sqrt(ln^2 e + pi^2) <= 0, so -2 sqrt(5/6) beta >= 0 (the pair's
// normalDampingFactor; with normalDamping calibrated the factor that makes the clipped law
// deliver e, RestitutionCalibration.hpp) and the damping opposes the approach. vn = v_rel . n with n pointing
// from the partner to the particle (vn < 0 approaching).
// clipNormalForce (ContactModel.hpp): the net Fn is clipped at zero, no attraction at the
// end of a damped contact.
//
// The damping in a DEM step. The damping force is the rate of a function of the overlap
// alone, D sqrt(Sn m*) dn' = d/dt Phi(dn) with Phi = (4/5) D sqrt(2 E* m* sqrt(R*)) dn^(5/4)
// (Sn m* = 2 E* m* sqrt(R*) dn^(1/2)). A step of dt evaluates it as its mean over the step
// centred on the force's time, [Phi(dn + dn' dt/2) - Phi(dn - dn' dt/2)] / dt with
// Phi = 0 at dn <= 0, dn the overlap at the force's time and dn' = -vn the normal velocity
// predicted at that time (the half-step velocity plus the opening half kick's change
// again, VelocityVerlet.hpp). It tends to the law above as dt -> 0 (step = 0 evaluates the
// law itself). Why: the damping grows as dn^(1/4) from the first touch, so a contact that
// begins inside a step takes, from the law at the half-step velocity, a damping impulse
// that depends on where in the step it began, and the delivered e falls short of the set
// one at low e by an amount that grows with the step (one impact at e = 0.1 and a 4e-6 s
// step delivered 0.096; ImpactTest's Restitution test measures this form). The centred mean takes the step's part before the touch as zero
// (Phi(0) = 0), and the delivered e, averaged over where the touch falls in the step,
// converges to the set one.
// The clip in a DEM step. Separating, the damped law's force turns negative before the overlap closes (the damping's
// dn^(1/4) vn outgrows the elastic dn^(3/2)); the clipped law's impulse in the step where it does is the step's
// mean of max(0, F), which is larger than the clip of the step's mean F (max is convex). Where the force is
// negative at the step's centre or end (or the overlap closes within the step), the step's force is therefore the
// mean of max(0, F) over the step, F at 16 points with the overlap moving at the predicted normal velocity
// (clippedStepMean). With the clip of the mean, the calibrated law delivered e = 0.2 at 0.1989 (-0.56 %) at the
// fast DEM step (4e-6 s, particle-wall, 5 m/s), the unclipped law 0.1997 (ImpactTest's Restitution test).
// The material pair's E*, beta, ... are prepared once (MaterialPairTable), not per contact.

#include "pneuBendDEM/MaterialPairTable.hpp"

#include <algorithm>
#include <cmath>

namespace pneuBend {
namespace dem {

/// The normal part of one contact, with what the tangential law takes from it.
struct NormalContact {
    double normalForce = 0.0;              ///< Fn (signed along n; >= 0 if clipped) [N]
    double elasticNormalForce = 0.0;       ///< (4/3) E* sqrt(R*) dn^1.5 [N]
    double sqrtRadiusOverlap = 0.0;        ///< sqrt(R* dn) [m]
    double sqrtNormalStiffnessMass = 0.0;  ///< sqrt(Sn m*) [kg/s]
};

struct HertzMindlinNormal {
    /// (4/5) dn^(5/4) for dn > 0, else 0: Phi / (D sqrt(2 E* m* sqrt(R*))) [m^(5/4)].
    static double dampingPotential(double overlap)
    {
        return overlap > 0.0 ? 0.8 * overlap * std::sqrt(std::sqrt(overlap)) : 0.0;
    }

    /// The normal force of a contact of effective radius R* [m] and mass m* [kg] at the
    /// overlap dn > 0 [m], with the normal velocity vn at the half step and predicted at
    /// the force's time [m/s] and the DEM step [s] (0: the law at vn, outside a step).
    static NormalContact evaluate(const PairParameters& pair, double effectiveRadius, double effectiveMass,
                                  double normalOverlap, double normalVelocity, double predictedNormalVelocity,
                                  double step, bool clipNormalForce)
    {
        NormalContact result;
        result.sqrtRadiusOverlap = std::sqrt(effectiveRadius * normalOverlap);
        const double normalStiffness = 2.0 * pair.effectiveYoungsModulus * result.sqrtRadiusOverlap;
        result.sqrtNormalStiffnessMass = std::sqrt(normalStiffness * effectiveMass);
        result.elasticNormalForce = 2.0 / 3.0 * normalStiffness * normalOverlap;  // = 4/3 E* sqrt(R*) d^1.5
        double dampingForce = 0.0;  // along n, > 0 while approaching
        double normalForce = 0.0;
        if (step > 0.0) {
            const double halfStepApproach = 0.5 * step * predictedNormalVelocity;  // -dn' dt/2
            const double sqrtRadius = std::sqrt(effectiveRadius);
            const double scale =
                std::sqrt(2.0 * pair.effectiveYoungsModulus * effectiveMass * sqrtRadius);  // sqrt(2 E* m* sqrt(R*))
            dampingForce = pair.normalDampingFactor * scale *
                           (dampingPotential(normalOverlap - halfStepApproach) -
                            dampingPotential(normalOverlap + halfStepApproach)) / step;
            normalForce = result.elasticNormalForce + dampingForce;
            if (clipNormalForce && predictedNormalVelocity > 0.0 && pair.normalDampingFactor > 0.0) {
                // Separating: where the force turns negative within the step, the step's mean of the clipped
                // force, not the clip of the step's mean (which is smaller: max is convex)
                const double elasticFactor = 4.0 / 3.0 * pair.effectiveYoungsModulus * sqrtRadius;
                const double dampingFactor = pair.normalDampingFactor * scale * predictedNormalVelocity;
                const double endOverlap = normalOverlap - halfStepApproach;
                if (normalForce < 0.0 || endOverlap <= 0.0 ||
                    pointForce(elasticFactor, dampingFactor, endOverlap) < 0.0) {
                    normalForce = clippedStepMean(elasticFactor, dampingFactor, normalOverlap,
                                                  predictedNormalVelocity, step);
                }
            }
        } else {
            dampingForce = -pair.normalDampingFactor * result.sqrtNormalStiffnessMass * normalVelocity;
            normalForce = result.elasticNormalForce + dampingForce;
        }
        if (clipNormalForce && normalForce < 0.0) {
            normalForce = 0.0;
        }
        result.normalForce = normalForce;
        return result;
    }

    /// The law's force at the overlap dn [m], not clipped, 0 for dn <= 0: a dn^(3/2) - b dn^(1/4) with
    /// a = (4/3) E* sqrt(R*) and b = D sqrt(2 E* m* sqrt(R*)) vn (the damping at the normal velocity vn).
    static double pointForce(double elasticFactor, double dampingFactor, double overlap)
    {
        if (overlap <= 0.0) {
            return 0.0;
        }
        const double sqrtOverlap = std::sqrt(overlap);
        return elasticFactor * overlap * sqrtOverlap - dampingFactor * std::sqrt(sqrtOverlap);
    }

    /// The mean over the step centred on the force's time of max(0, F), the overlap moving at the predicted
    /// normal velocity (midpoint rule, clippedStepPoints points).
    static double clippedStepMean(double elasticFactor, double dampingFactor, double overlap, double normalVelocity,
                                  double step)
    {
        constexpr int clippedStepPoints = 16;
        double sum = 0.0;
        for (int j = 0; j < clippedStepPoints; ++j) {
            const double time = ((j + 0.5) / clippedStepPoints - 0.5) * step;
            sum += std::max(0.0, pointForce(elasticFactor, dampingFactor, overlap - normalVelocity * time));
        }
        return sum / clippedStepPoints;
    }
};

} // namespace dem
} // namespace pneuBend
