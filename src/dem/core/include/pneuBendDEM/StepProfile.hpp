#pragma once
// Wall-time profile of the DEM step: where the time of DEMSystem::step goes.
//
// Each phase of a step is timed with the steady clock (a few tens of ns per
// phase, against tens of microseconds per step); the sums run until reset().
// `externalForces` is the coupling's callback (cell location, interpolation
// and drag in the OpenFOAM adapter), so the adapter can tell it apart from the
// DEM's own work.

#include <chrono>
#include <cstdint>

namespace pneuBend {
namespace dem {

struct StepProfile {
    double neighbourSearch = 0.0;  ///< leaver removal, cell list and Verlet lists, wall grid [s]
    double pairContacts = 0.0;     ///< particle-particle forces [s]
    double wallContacts = 0.0;     ///< particle-wall forces [s]
    double integration = 0.0;      ///< velocity Verlet kicks and drift [s]
    double injection = 0.0;        ///< injectors [s]
    double externalForces = 0.0;   ///< the external force callback [s]
    double freeFlight = 0.0;       ///< multi-rate stepping: classification and free flight [s]
    std::uint64_t steps = 0;
    std::uint64_t particleSteps = 0;  ///< sum over steps of the particles present (free ones included)
    std::uint64_t freeParticleSteps = 0;  ///< of which flew free (multi-rate stepping)

    double total() const
    {
        return neighbourSearch + pairContacts + wallContacts + integration + injection + externalForces + freeFlight;
    }
    void reset() { *this = StepProfile{}; }
};

/// Adds the wall time from construction to destruction to `sum`.
class ScopedPhaseTimer {
public:
    explicit ScopedPhaseTimer(double& sum) : sum_(sum), start_(std::chrono::steady_clock::now()) {}
    ~ScopedPhaseTimer()
    {
        sum_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    ScopedPhaseTimer(const ScopedPhaseTimer&) = delete;
    ScopedPhaseTimer& operator=(const ScopedPhaseTimer&) = delete;

private:
    double& sum_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace dem
}  // namespace pneuBend
