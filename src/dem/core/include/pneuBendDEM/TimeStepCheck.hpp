#pragma once
// Time-step adequacy check: Rayleigh time of the smallest particle and Hertz contact time
// at the largest expected impact speed.
//
// Criteria (documented thresholds):
//   error   if dt > 0.3 T_R    or fewer than 10 steps per contact time
//   warning if dt > 0.2 T_R    or fewer than 20 steps per contact time
// The base case (R_min 1.15 mm, G = 1e7 Pa, dt = 1e-6 s, 10 m/s) gives dt/T_R = 0.024
// and about 74 steps per particle-particle contact: ok.

#include "pneuBendDEM/MaterialPairTable.hpp"

#include <string>

namespace pneuBend {
namespace dem {

struct TimeStepReport {
    enum class Status { ok, warning, error };
    Status status = Status::ok;
    double rayleighTime = 0.0;         ///< of the smallest particle [s]
    double rayleighRatio = 0.0;        ///< dt / T_R
    double contactTime = 0.0;          ///< shortest Hertz contact time at maxImpactSpeed [s]
    double stepsPerContact = 0.0;      ///< contactTime / dt
    std::string message;               ///< human-readable diagnosis with the ratios
};

/// Checks dt for particles of radius >= minRadius (material index `material` of `table`)
/// against each other and against every wall material.
TimeStepReport checkTimeStep(double dt, double minRadius, int material, const MaterialPairTable& table,
                             double maxImpactSpeed);

} // namespace dem
} // namespace pneuBend
