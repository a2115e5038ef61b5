#pragma once
// Per-region contact statistics accumulated over DEM steps, for the analysis.
//
// A user-supplied classifier maps a contact (point, normal, wall or not, patch) to a
// region id in [0, regionCount); ids outside are not counted. Without a classifier every
// contact is region 0. Per region and per step the force loop adds: number of
// particle-particle and particle-wall contacts, the sums of |Fn| and |Ft|, and contact
// onsets (new contacts) with the sum and maximum of the approach speed -vn at onset.
// Totals accumulate over steps until reset(); `steps` counts the steps accumulated, so
// a caller forms per-step means. Optionally every onset is also logged as an event.

#include "pneuBendDEM/Types.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace pneuBend {
namespace dem {

/// What the classifier sees of a contact.
struct ContactPointInfo {
    Vec3 point;        ///< contact point
    Vec3 normal;       ///< unit normal (towards the particle `particle`)
    bool isWall;       ///< particle-wall contact
    int wallPatch;     ///< patch index for wall contacts, -1 otherwise
    ParticleId particle;
};

using ContactRegionClassifier = std::function<int(const ContactPointInfo&)>;

/// Totals of one region; "pp" particle-particle, "pw" particle-wall.
struct RegionContactTotals {
    std::uint64_t ppContacts = 0, pwContacts = 0;          ///< contact-steps
    double ppNormalForceSum = 0.0, ppTangentialForceSum = 0.0;  ///< sum over contact-steps [N]
    double pwNormalForceSum = 0.0, pwTangentialForceSum = 0.0;
    std::uint64_t ppOnsets = 0, pwOnsets = 0;               ///< new contacts
    double ppOnsetSpeedSum = 0.0, pwOnsetSpeedSum = 0.0;    ///< sum of -vn at onset [m/s]
    double ppOnsetSpeedMax = 0.0, pwOnsetSpeedMax = 0.0;
};

/// One logged contact onset.
struct ContactOnsetEvent {
    double time;
    int region;
    bool isWall;
    ParticleId particle;
    ParticleId partner;  ///< other particle id, or the wall patch for wall contacts
    double approachSpeed;  ///< -vn at onset [m/s]
    Vec3 point;
};

struct ContactStatistics {
    std::vector<RegionContactTotals> regions = std::vector<RegionContactTotals>(1);
    std::uint64_t steps = 0;
    bool logOnsets = false;  ///< also keep every onset in `onsets`
    std::vector<ContactOnsetEvent> onsets;

    /// Zeroes the totals and the onset log (keeps the region count).
    void reset()
    {
        for (auto& r : regions) r = RegionContactTotals{};
        steps = 0;
        onsets.clear();
    }
};

} // namespace dem
} // namespace pneuBend
