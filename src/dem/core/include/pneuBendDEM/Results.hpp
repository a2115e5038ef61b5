#pragma once
// Results.hpp: the plain result types the DEM core hands out (DEMSystem returns them),
// in one header that the OpenFOAM adapter can include as it is.
//
// Plain C++11: no Eigen, no C++14/17 feature; vectors are `double[3]` (x, y, z), the
// containers std::vector and std::string. The adapter's side is compiled at wmake's
// -std=c++11; src/dem/core/check/ResultsHeaderCxx11.cpp compiles this header at C++11
// without Eigen in every build, so a C++17 or Eigen slip fails the build.
//
//   RemovedParticle      a particle taken out of the domain (outlet or lost)
//   MassAccount          the running account of particles and mass
//   StateDiagnosis       checkState(): healthy or the list of problems
//   TimeStepReport       checkTimeStep(): Rayleigh and Hertz contact-time ratios
//   StepProfile          wall time of the DEM steps by phase
//   RegionContactTotals, ContactOnsetEvent, ContactStatistics   contact counts by region
//   WallFaceWear         what the particles did to one wall face (wear map)

#include <cstdint>
#include <string>
#include <vector>

namespace pneuBend {
namespace dem {

/// Stable particle identifier (the same alias as in Types.hpp).
using ParticleId = std::uint64_t;

/// A particle removed from the domain (exited through an outlet, back through the inlet,
/// or lost).
struct RemovedParticle {
    /// `outlet` of a particle that left back through the injection patch (the coupling's
    /// cell walk finds it: DEMSystem::removeByCoupling)
    enum : int { inlet = -2 };

    ParticleId id = 0;
    double position[3] = {0.0, 0.0, 0.0};         ///< centre when removed [m]
    double velocity[3] = {0.0, 0.0, 0.0};         ///< [m/s]
    double mass = 0.0;                             ///< [kg]
    double externalImpulse[3] = {0.0, 0.0, 0.0};  ///< accumulated external impulse since the last reset [N s]
    int outlet = -1;                               ///< outlet index, -1 if lost, `inlet` (-2) if back through the inlet
    std::string reason;  ///< "outlet <name>", "penetrated wall", "left wall bounding box", or the coupling's
};

/// The running account of particles and mass. injectedMass + arrivedMass == inDomainMass
/// + exitedMass + inletMass + lostMass + departedMass to round-off; lost must stay zero in
/// a sane run. `inlet`: the particles that left back through the injection patch
/// (removed, not lost). `arrived`/`departed`: a decomposed run's migrations from/to the
/// other processes (zero in a serial run; summed over the processes they cancel, and the
/// sums of the other entries are the serial run's).
struct MassAccount {
    std::uint64_t injectedCount = 0, exitedCount = 0, lostCount = 0, inletCount = 0;
    double injectedMass = 0.0, exitedMass = 0.0, lostMass = 0.0, inletMass = 0.0;  ///< [kg]
    std::uint64_t arrivedCount = 0, departedCount = 0;
    double arrivedMass = 0.0, departedMass = 0.0;  ///< [kg]
    std::uint64_t inDomainCount = 0;
    double inDomainMass = 0.0;  ///< [kg]
};

/// Result of DEMSystem::checkState(): healthy or a list of problems.
struct StateDiagnosis {
    bool healthy = true;
    std::vector<std::string> problems;

    /// "healthy", or "unhealthy:" followed by one indented line per problem.
    std::string summary() const
    {
        if (healthy) return "healthy";
        std::string text = "unhealthy:";
        for (std::size_t k = 0; k < problems.size(); ++k) text += "\n  " + problems[k];
        return text;
    }
};

/// Result of the time-step check (TimeStepCheck.hpp: criteria and thresholds).
struct TimeStepReport {
    enum class Status { ok, warning, error };
    Status status = Status::ok;
    double rayleighTime = 0.0;     ///< of the smallest particle [s]
    double rayleighRatio = 0.0;    ///< dt / T_R
    double contactTime = 0.0;      ///< shortest Hertz contact time at maxImpactSpeed [s]
    double stepsPerContact = 0.0;  ///< contactTime / dt
    std::string message;           ///< human-readable diagnosis with the ratios
};

/// Wall time of DEMSystem::step by phase, summed until reset() (StepProfile.hpp times
/// them). `externalForces` is the coupling's callback (cell location, interpolation and
/// drag in the OpenFOAM adapter), so the adapter can tell it apart from the DEM's work.
struct StepProfile {
    double neighbourSearch = 0.0;  ///< leaver removal, cell list and Verlet lists, wall grid [s]
    double pairContacts = 0.0;     ///< particle-particle forces [s]
    double wallContacts = 0.0;     ///< particle-wall forces [s]
    double integration = 0.0;      ///< velocity Verlet kicks and drift [s]
    double injection = 0.0;        ///< injectors [s]
    double externalForces = 0.0;   ///< the external force callback [s]
    double freeFlight = 0.0;       ///< multi-rate stepping: classification and free flight [s]
    std::uint64_t steps = 0;
    std::uint64_t particleSteps = 0;      ///< sum over steps of the particles present (free ones included)
    std::uint64_t freeParticleSteps = 0;  ///< of which flew free (multi-rate stepping)

    double total() const
    {
        return neighbourSearch + pairContacts + wallContacts + integration + injection + externalForces + freeFlight;
    }
    void reset() { *this = StepProfile(); }
};

/// Contact totals of one region, accumulated over DEM steps; "pp" particle-particle,
/// "pw" particle-wall. Per step the contact loops add the number of contacts, the sums
/// of |Fn| and |Ft|, and the onsets (new contacts) with the sum and maximum of the
/// approach speed -vn at onset.
struct RegionContactTotals {
    std::uint64_t ppContacts = 0, pwContacts = 0;               ///< contact-steps
    double ppNormalForceSum = 0.0, ppTangentialForceSum = 0.0;  ///< sum over contact-steps [N]
    double pwNormalForceSum = 0.0, pwTangentialForceSum = 0.0;  ///< [N]
    std::uint64_t ppOnsets = 0, pwOnsets = 0;                   ///< new contacts
    double ppOnsetSpeedSum = 0.0, pwOnsetSpeedSum = 0.0;        ///< sum of -vn at onset [m/s]
    double ppOnsetSpeedMax = 0.0, pwOnsetSpeedMax = 0.0;        ///< [m/s]
};

/// One logged contact onset.
struct ContactOnsetEvent {
    double time = 0.0;  ///< [s]
    int region = 0;
    bool isWall = false;
    ParticleId particle = 0;
    ParticleId partner = 0;               ///< other particle id, or the wall patch for wall contacts
    double approachSpeed = 0.0;           ///< -vn at onset [m/s]
    double point[3] = {0.0, 0.0, 0.0};    ///< contact point [m]
};

/// Per-region contact statistics (ContactStatistics.hpp: the region classifier).
/// Totals accumulate over steps until reset(); `steps` counts the steps accumulated, so
/// a caller forms per-step means. Optionally every onset is also logged as an event.
struct ContactStatistics {
    std::vector<RegionContactTotals> regions = std::vector<RegionContactTotals>(1);
    std::uint64_t steps = 0;
    bool logOnsets = false;  ///< also keep every onset in `onsets`
    std::vector<ContactOnsetEvent> onsets;

    /// Zeroes the totals and the onset log (keeps the region count).
    void reset()
    {
        for (std::size_t k = 0; k < regions.size(); ++k) regions[k] = RegionContactTotals();
        steps = 0;
        onsets.clear();
    }
};

/// What the particles did to one face of the wall surface, summed over the DEM steps
/// since the last reset, for a wall wear map (where a bend erodes).
///
/// Per particle-wall contact and step of length dt (the contact's relative velocity at
/// the contact point split into its normal part v_n and tangential part v_t):
///   impacts         contact onsets on the face
///   impactEnergy    sum over onsets of 1/2 m v_n^2 [J], the normal kinetic energy the
///                   particle brings (erosion by impact, Finnie-type wear models)
///   normalWork      sum |F_n v_n| dt [J], the work of the normal force (load and unload)
///   tangentialWork  sum |F_t . v_t| dt [J], the work of the tangential (friction) force,
///                   the abrasion term of Archard-type wear models
/// A contact belongs to the face of the facet that holds its deepest point.
struct WallFaceWear {
    std::uint64_t impacts = 0;
    double impactEnergy = 0.0;    ///< [J]
    double normalWork = 0.0;      ///< [J]
    double tangentialWork = 0.0;  ///< [J]
};

} // namespace dem
} // namespace pneuBend
