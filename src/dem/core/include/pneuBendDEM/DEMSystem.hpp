#pragma once
// DEMSystem: the DEM driver. Owns particles, walls, outlets, injectors, the material
// pair table and the neighbour list, and advances the particles by step(dt), calling
// its pieces in order: the integrator (VelocityVerlet.hpp), the particle-particle
// contacts (PairContacts.hpp), the particle-wall contacts (WallContacts.hpp) and the
// contact recorder both contact kinds report to (ContactRecorder.hpp).
//
// How an adapter drives it:
//   DEMSystem dem(settings);
//   int m = dem.materials().addParticleMaterial(...); int w = dem.materials().addWallMaterial(...);
//   dem.materials().setParticleParticle(m, m, ...); dem.materials().setParticleWall(m, w, ...);
//   dem.walls().addSurface(points, faces, facePatch, true);   // mesh wall faces
//   (optional) dem.useBendPipeSurface(geometry) or dem.triangulatedSurface().addSurface(...);
//   dem.useTriangulatedSurface(): the contact wall; the mesh faces then carry the wear only
//   dem.setPatchWallMaterial(patch, w);                        // default wall material 0
//   dem.addOutlet(Outlet::fromFaces(...));
//   dem.addInjector(injectorSettings, InjectionRegion::fromFaces(...), SizeDistribution::...);
//   dem.setExternalForceCallback([&](ParticleStore& p, double t) { /* fill p.externalForce */ });
//   dem.setContactRegionClassifier(2, classifier);
//   loop: dem.step(dt);  read dem.contactStatistics(), dem.particles().externalImpulse,
//         dem.takeRemovedParticles(); dem.resetExternalImpulse(); ...
//   dem.writeState(os) / dem.readState(is) (same configuration, then read).
//
// One step (velocity Verlet, translation and rotation):
//   1. v += (F_contact + F_ext)/m dt/2 + g dt/2, w += T/I dt/2, then the rolling law's
//      resistance (CDT: reduces |w| by at most |w|, no reversal within a step);
//      externalImpulse += F_ext dt/2
//   2. x += v dt; track the largest displacement since the last neighbour build
//   3. if a neighbour rebuild is due (a particle moved > skin/2 since the last one):
//      remove particles whose centre crossed an outlet (exited) or left the wall box
//      (lost). Removal is thus deferred to the next rebuild, i.e. a removed centre is at
//      most skin/2 beyond the outlet; this avoids a rebuild per removed particle.
//   4. injection (by mass); new particles are appended to the pair and wall lists
//      without a rebuild
//   5. rebuild neighbour/wall candidate lists if due or the particle set changed
//   6. external-force callback (F_ext at the new positions, half-step velocities)
//   7. contact forces (pairs and walls) of the contact law the settings select
//      (ContactLaw.hpp, chosen once per loop), statistics; particles found behind a wall
//      face are flagged
//   8. second half kick as in 1; remove flagged particles (lost)
// The contact forces use the half-step velocities (standard for velocity-dependent
// damping in DEM Verlet schemes).
// In a multi-rate outer step (beginOuterStep/endOuterStep) every loop of the step runs over
// the index list of the active particles (forEachSubStepped), the pair and wall lists are
// rebuilt in the first sub-step without the free particles, and rebuilt in full after
// endOuterStep; without multi-rate stepping the loops run over [0, ownedCount()) as before.
//
// A decomposed run (setDecomposition; DomainExchange.hpp: one DEMSystem per process, each
// owning the particles whose centre lies in its domain; walls, outlets and injectors given
// to every process in full) follows the serial run to round-off (the order in which a
// particle's contact forces are summed differs). Its step (DEMSystemDecomposition.cpp),
// with the collective calls in capitals:
//   1., 2. as above, over the owned particles
//   3. departures (callback); the rebuild decision is global (ANYOF of needsRebuild_ || a
//      particle moved > skin/2 || a departure here || no valid ghost lists); without a
//      rebuild the ghosts are refreshed in one EXCHANGEBYTES: to each rank it sends ghosts
//      to, the motion of the ghosts that rank holds of this process (position, velocity,
//      angular velocity, kick velocity change); nothing to the others
//   4a. rebuild: the ghosts dropped (the contact histories captured by id first), leavers
//      removed (local), the departures migrated (EXCHANGEBYTES: full state, the wall slots,
//      the histories of their pairs, the adapter's payload; the receiver appends them as
//      owned and keeps one history per pair), r_max made global (MAXOF), the spatial sort
//      when due, the ghosts sent (EXCHANGEBYTES: every owned particle to the ranks that
//      ghostRanks(x, r + r_max + skin) names) and appended
//   4b. otherwise: the ghosts refreshed in place from 3.'s exchange
//   5. injection: every process runs every injector (their state is replicated); each
//      candidate's free-space answer is global (ANYOF: the rank that would own it checks
//      its owned particles and ghosts, the walls and the step's earlier particles); every
//      process gives the new particle its id, the owner adds it and books it; any particle
//      created anywhere forces the rebuild of 4a's ghost part (EXCHANGEBYTES)
//   6. lists rebuilt after 4a or 5 (no ghost-ghost pairs), 7. and 8. as above: owned-ghost
//      pairs give the force on the owned particle (each process keeps its copy of the
//      pair's spring; both evolve alike), their energy counts half and they are recorded
//      where the owned member has the smaller id; wall contacts for owned particles only.
//      Removals (outlets, wall box, penetration, removeByCoupling) stay local and drop the
//      ghosts; the next step's flags make the rebuild global.
// The accounts, statistics and wear stay per process (sum them; the account's arrived and
// departed entries cancel in the sum; ContactStatistics::steps and the injectors' counts
// are the same on every process: do not sum those). Removal at an outlet or the wall box
// waits for a rebuild as in serial, and the decomposed run rebuilds at other steps
// (migrations, injections), so a particle past an outlet may leave a few steps earlier or
// later than in serial. checkState's energy criterion sees, per process, the energy that
// owned-ghost contacts carry across the boundary; over the processes the ledgers sum to
// serial's. Multi-rate stepping decomposed: beginOuterStep makes v_max, the largest
// acceleration bound and r_max global (three MAXOFs) and frees only particles clear of the
// other domains (FreeFlight.hpp), so fewer particles fly free than in serial near the
// boundaries; a free particle is never sent as a ghost and never departs.

#include "pneuBendDEM/BendPipeSurface.hpp"
#include "pneuBendDEM/ContactModel.hpp"
#include "pneuBendDEM/ContactRecorder.hpp"
#include "pneuBendDEM/ContactStatistics.hpp"
#include "pneuBendDEM/DomainExchange.hpp"
#include "pneuBendDEM/FreeFlight.hpp"
#include "pneuBendDEM/Injector.hpp"
#include "pneuBendDEM/MaterialPairTable.hpp"
#include "pneuBendDEM/NeighbourList.hpp"
#include "pneuBendDEM/Outlet.hpp"
#include "pneuBendDEM/PairContacts.hpp"
#include "pneuBendDEM/ParticleStore.hpp"
#include "pneuBendDEM/Results.hpp"
#include "pneuBendDEM/StepProfile.hpp"
#include "pneuBendDEM/SubSteppedParticles.hpp"
#include "pneuBendDEM/TimeStepCheck.hpp"
#include "pneuBendDEM/VelocityVerlet.hpp"
#include "pneuBendDEM/WallContacts.hpp"
#include "pneuBendDEM/WallMesh.hpp"

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace pneuBend {
namespace dem {

/// The surface the particles collide with (wallSurfaceKind()).
enum class WallSurfaceKind {
    wallFaces,     ///< walls(): the CFD mesh's wall faces (default)
    triangulated,  ///< triangulatedSurface(): e.g. an STL of constant/triSurface
    bendPipe       ///< the exact bend pipe (BendPipeSurface.hpp)
};

struct DEMSettings {
    Vec3 gravity = Vec3(0.0, -9.81, 0.0);  ///< [m/s^2]
    double skin = 0.4e-3;                  ///< Verlet skin [m] > 0
    ContactModelSettings contactModel;
    int spatialSortInterval = 25;          ///< neighbour builds between spatial sorts (0: never)
    bool recordContactStatistics = true;
    std::size_t reserveParticles = 4096;
    double overlapRatioLimit = 0.5;        ///< checkState: overlap / radius above this is unstable
    double speedLimit = 200.0;             ///< checkState: speeds above this [m/s] are unstable
    /// checkState: energy created by the contacts since the last check (their work plus the
    /// change of the stored Hertz energy; contacts can only dissipate) above this fraction
    /// of the energy scale (kinetic + stored + external work in the window) is unstable
    double energyCreationLimit = 0.05;
    MultiRateSettings multiRate;           ///< free flight over outer steps (FreeFlight.hpp)

    void validate() const;
};

class DEMSystem {
public:
    explicit DEMSystem(DEMSettings settings = DEMSettings{});
    ~DEMSystem();
    DEMSystem(const DEMSystem&) = delete;
    DEMSystem& operator=(const DEMSystem&) = delete;

    // ---- configuration ----
    MaterialPairTable& materials() { return materials_; }
    const MaterialPairTable& materials() const { return materials_; }
    /// The wall surface; add faces before the first step (later changes: call wallsChanged()).
    WallMesh& walls() { return walls_; }
    const WallMesh& walls() const { return walls_; }
    void wallsChanged() { wallGridReach_ = 0.0; needsRebuild_ = true; }
    /// The contact wall: the exact bend pipe of `geometry` (validated). walls()' faces, if
    /// any, then only carry the wear: each contact is recorded on the face nearest its point.
    void useBendPipeSurface(const BendPipeGeometry& geometry);
    /// A triangulated contact wall (add its facets to triangulatedSurface(), then call
    /// useTriangulatedSurface()); walls()' faces carry the wear as with the bend pipe.
    /// smoothingFeatureAngleDegrees > 0: the contacts are with the facets' smooth
    /// interpolation (SmoothedFacets.hpp: feature angle in (0, 90]), 0: the flat facets.
    WallMesh& triangulatedSurface() { return triangulatedSurface_; }
    void useTriangulatedSurface(double smoothingFeatureAngleDegrees = 0.0);
    /// The smooth interpolation of the triangulated wall (built() false when flat).
    const SmoothedFacets& smoothedFacets() const { return smoothedFacets_; }
    WallSurfaceKind wallSurfaceKind() const { return wallSurfaceKind_; }
    /// The exact bend pipe (nullptr unless wallSurfaceKind() is bendPipe).
    const BendPipeSurface* bendPipeSurface() const { return bendPipe_.get(); }
    /// Wall contacts whose point had no wall face within the search reach (no wear recorded).
    std::uint64_t unmappedWearContacts() const { return wallContacts_.unmappedWearContacts(); }
    /// Wall material of a patch (default 0 for every patch).
    void setPatchWallMaterial(int patch, int wallMaterial);
    std::size_t addOutlet(const Outlet& outlet);
    const std::vector<Outlet>& outlets() const { return outlets_; }
    /// Adds an injector; the particle density comes from its material.
    std::size_t addInjector(const InjectorSettings& settings, const InjectionRegion& region,
                            const SizeDistribution& sizes);
    const Injector& injector(std::size_t index) const { return *injectors_.at(index); }
    std::size_t injectorCount() const { return injectors_.size(); }

    /// Manual injection; throws InvalidParameter for bad values. Returns the new id.
    /// (Overlaps are not checked: tests and files are trusted.)
    ParticleId addParticle(const ParticleInit& init);
    std::vector<ParticleId> addParticles(const std::vector<ParticleInit>& inits);

    /// Called every step before the contact forces; must fill particles.externalForce
    /// for indices [0, ownedCount()) (entries not written keep their previous value).
    using ExternalForceCallback = std::function<void(ParticleStore& particles, double time)>;
    void setExternalForceCallback(ExternalForceCallback callback) { externalForce_ = std::move(callback); }
    /// Convenience: a per-particle functor, evaluated for every owned particle each step.
    using ExternalForceFunctor = std::function<Vec3(const ParticleStore& particles, std::size_t index, double time)>;
    void setExternalForceFunctor(ExternalForceFunctor functor);
    /// Zeroes externalImpulse of all particles (after the coupling has read them).
    void resetExternalImpulse();

    void setContactRegionClassifier(int regionCount, ContactRegionClassifier classifier);
    const ContactStatistics& contactStatistics() const { return recorder_.statistics(); }
    ContactStatistics& contactStatistics() { return recorder_.statistics(); }
    void resetContactStatistics() { recorder_.statistics().reset(); }

    // ---- running ----
    /// Advances by dt (> 0) [s].
    void step(double dt);
    /// n steps of dt.
    void run(double dt, std::size_t steps);

    // ---- multi-rate stepping (settings().multiRate.enabled; FreeFlight.hpp) ----
    /// Begins an outer step of `subSteps` sub-steps of dt: classifies the particles and
    /// starts the free ones' single velocity-Verlet step of length subSteps*dt (half kick
    /// with the current external force and gravity, drift). Then call step(dt) subSteps
    /// times (the free particles take no part; their external force is evaluated only in
    /// the last sub-step, at their end positions) and endOuterStep(). Without multi-rate
    /// stepping, or for subSteps < 2, nothing is free.
    void beginOuterStep(double dt, std::size_t subSteps);
    /// Ends the outer step: the free particles' closing half kick with the external force
    /// of the last sub-step.
    void endOuterStep();
    /// beginOuterStep, subSteps x step(dt), endOuterStep.
    void advance(double dt, std::size_t subSteps);
    /// During an outer step's inner sub-steps: flags (per particle index) of the particles
    /// whose external force is NOT needed now; nullptr when every particle needs it.
    /// (setExternalForceFunctor's loop then runs over the active particles only.)
    const std::uint8_t* externalForceSkips() const
    {
        return multiRateActive_ && outerSubStep_ + 1 < outerSubSteps_ ? particles_.freeFlight.data() : nullptr;
    }
    /// Particles flying free in the current (or last) outer step.
    std::size_t freeFlightCount() const { return freeFlightCount_; }

    // ---- decomposed runs (DomainExchange.hpp; the decomposed step in the header comment) ----
    /// Makes this system one process of a decomposed run: before the first step (and
    /// before readState of a decomposed state); every callback set; multi-rate stepping off
    /// (InvalidParameter otherwise). From then on step(), run() and readState() are collective.
    void setDecomposition(DecompositionCallbacks callbacks);
    bool decomposed() const { return decomposition_ != nullptr; }
    /// Advances the id counter without adding a particle: a manual particle another process
    /// adds (every process calls addParticle or this, in the same order, so ids stay global).
    ParticleId skipParticleId();

    // ---- state and diagnostics ----
    ParticleStore& particles() { return particles_; }
    const ParticleStore& particles() const { return particles_; }
    const NeighbourList& neighbourList() const { return neighbours_; }
    double time() const { return time_; }
    std::uint64_t stepCount() const { return stepCount_; }
    const DEMSettings& settings() const { return settings_; }
    MassAccount massAccount() const;
    /// Removed particles since the last call (exited and lost), for the coupling.
    std::vector<RemovedParticle> takeRemovedParticles();
    /// Removes the owned particle `id` found outside the domain by the coupling (between
    /// steps): lost (`inlet` false, counted as lost) or back through the injection patch
    /// (`inlet` true, counted in the account's inlet entries); recorded with `reason` for
    /// takeRemovedParticles. False if no owned particle has that id.
    bool removeByCoupling(ParticleId id, bool inlet, const std::string& reason);
    /// Number of wall contacts (clusters) of each owned particle at the last force evaluation.
    const std::vector<std::uint8_t>& wallContactCount() const { return wallContacts_.contactCount(); }
    /// Normal force magnitude of each particle's wall contacts summed, last evaluation [N].
    const std::vector<double>& wallNormalForce() const { return wallContacts_.normalForce(); }
    /// Wear per wall face (index of the face over all walls().addSurface calls) since the
    /// last resetWallWear(); recorded with the contact statistics (empty before a step).
    const std::vector<WallFaceWear>& wallWear() const { return recorder_.wallWear(); }
    void resetWallWear() { recorder_.resetWallWear(wearFaceCount()); }

    double kineticEnergy() const;    ///< translational + rotational [J]
    double potentialEnergy() const;  ///< -sum m g . x [J]
    double elasticEnergy() const { return elasticEnergy_; }  ///< Hertz energy, last evaluation [J]
    double maxOverlapRatio() const { return maxOverlapRatio_; }  ///< last evaluation
    /// Wall time of the steps by phase since the last resetProfile().
    const StepProfile& profile() const { return profile_; }
    void resetProfile() { profile_.reset(); }

    /// Time-step check for the smallest particle present or injectable.
    TimeStepReport checkTimeStep(double dt, double maxImpactSpeed) const;
    /// NaN, excessive overlap, excessive speed, energy created by the contacts since the
    /// last call (a step too large for the contact stiffness), lost particles, mass-balance
    /// mismatch. Each call starts a new window for the energy check.
    StateDiagnosis checkState() const;
    /// Work of the contact forces and torques on the particles since the start [J]
    /// (velocity Verlet: exactly the kinetic energy the contacts gave).
    double contactWork() const { return integrator_.contactWork(); }

    /// Full dynamic state at full precision (particles, contact histories, injector RNGs
    /// and accumulators, account, time). readState requires the same configuration.
    /// Decomposed: each process writes its own (its owned particles, the histories of pairs
    /// with an owned member, the replicated injector states, its account and the ghosts it
    /// sends) and reads its own (collective: the ghosts are sent again); DecomposedState.hpp
    /// merges the processes' states into a serial one and splits a serial one.
    void writeState(std::ostream& out) const;
    void readState(std::istream& in);

private:
    /// A decomposed run's callbacks and the reused buffers of its exchanges.
    struct Decomposition {
        DecompositionCallbacks callbacks;
        int rank = 0;
        int processCount = 1;
        std::vector<Departure> departures;
        std::vector<std::pair<ParticleId, int>> departingIds;   // (id, rank), sorted by id
        std::vector<std::vector<char>> send, received;          // per rank
        std::vector<std::vector<PairHistory>> historiesTo;      // migrating histories per rank
        std::vector<PairHistory> receivedHistories;
        std::vector<std::pair<ParticleId, ParticleId>> historyKeys;
        std::vector<std::vector<std::uint32_t>> ghostSends;     // owned indices sent to each rank
        std::vector<std::size_t> ghostStart, ghostCount;        // the ghosts received from each rank
        bool ghostListsValid = false;  // ghostSends/ghostStart describe the ghosts present
        std::vector<int> ranks;
        std::vector<char> payload;
        std::vector<ParticleInit> created;  // the step's injected particles, all processes
    };
    void stepDecomposed(double dt);
    /// Ghosts dropped before the owned particles change (histories captured first).
    void dropGhosts();
    /// The collective part of a decomposed rebuild up to the lists: ghosts dropped,
    /// leavers removed, departures migrated, r_max made global, the sort, ghosts sent.
    void beginDecomposedRebuild();
    /// Multi-rate stepping decomposed: v_max, the acceleration bound and r_max over all
    /// processes (collective) and the test for another domain within reach (FreeFlight.hpp).
    RemoteParticles remoteParticles();
    void migrateDepartures();
    void sendGhosts();
    void receiveGhosts();
    /// The step's one exchange without a rebuild: every process's wish for a rebuild
    /// (`rebuildWanted`, or invalid ghost lists) and the ghosts' motion; true when any
    /// process wants a rebuild (the motion is then not applied).
    bool refreshGhosts(bool rebuildWanted);
    /// Every injector on every process; true if any particle was created (globally).
    bool injectDecomposed(double dt);
    void addCreatedParticles();
    void countRebuildAndSort();
    void writeDecompositionState(std::ostream& out) const;
    void readDecompositionState(std::istream& in);
    /// readState: the ghosts sent again as at the writing run's last rebuild (collective);
    /// false if a process had dropped its ghosts (then every process rebuilds next step).
    bool restoreGhosts();
    void prepare();
    void ensureWallGrid(double maxRadius);
    /// The facets of the contacts (walls_ or triangulatedSurface_).
    const WallMesh& contactFacets() const
    {
        return wallSurfaceKind_ == WallSurfaceKind::triangulated ? triangulatedSurface_ : walls_;
    }
    bool hasContactWall() const { return bendPipe_ || contactFacets().facetCount() > 0; }
    /// Faces the wear is recorded on.
    std::size_t wearFaceCount() const
    {
        return wallSurfaceKind_ != WallSurfaceKind::wallFaces && walls_.faceCount() > 0 ? walls_.faceCount()
                                                                                         : contactFacets().faceCount();
    }
    /// A new particle of `radius` at `centre` clears the contact wall (and is inside its box).
    bool clearOfWalls(const Vec3& centre, double radius) const;
    void captureHistories();
    void rebuildNeighbours(bool fromReferencePositions, std::size_t appendedCount = 0);
    void spatialSort();
    void kick(double halfStep);
    double drift(double dt);
    void removeLeavers();
    void removeIfLeft(std::size_t index, bool checkBox);
    /// During a multi-rate outer step: the sub-stepped owned particles (ascending indices),
    /// collected again from particles_.freeFlight after the indices changed.
    const std::vector<std::uint32_t>& activeParticles();
    /// The particles that take the sub-steps, as the hot loops see them (with activeOnly,
    /// in a multi-rate outer step, after activeParticles()).
    SubSteppedParticles subStepped() const { return {particles_.ownedCount(), &activeParticles_}; }
    /// body(i) for every particle that takes the sub-steps (for the loops off the hot path).
    template <typename Body>
    void forEachSubStepped(Body&& body)
    {
        if (multiRateActive_) {
            for (const std::uint32_t i : activeParticles()) body(static_cast<std::size_t>(i));
        } else {
            const std::size_t n = particles_.ownedCount();
            for (std::size_t i = 0; i < n; ++i) body(i);
        }
    }
    void removeParticle(std::size_t index, int outlet, const std::string& reason);
    void injectParticles(double dt);
    ParticleId addParticleInternal(const ParticleInit& init, bool duringStep);
    void computeForces(double tangentialIncrementTime, bool record);
    template <class Law, bool record>
    void contactForces(double tangentialIncrementTime);
    void evaluateExternalForces();
    void ensureForces();
    /// A step's opening, serial and decomposed alike: the forces valid, the first half
    /// kick and the drift, the clock advanced; returns the largest squared displacement
    /// since the last neighbour build.
    double openStep(double dt);
    /// A step's closing: external and contact forces, the second half kick, the removal of
    /// particles found behind the wall, the profile's step count.
    void closeStep(double dt);
    double maxParticleRadius() const;

    DEMSettings settings_;
    MaterialPairTable materials_;
    WallMesh walls_;
    WallMesh triangulatedSurface_;
    SmoothedFacets smoothedFacets_;
    std::unique_ptr<BendPipeSurface> bendPipe_;
    WallSurfaceKind wallSurfaceKind_ = WallSurfaceKind::wallFaces;
    std::vector<int> patchWallMaterial_;
    std::vector<Outlet> outlets_;
    std::vector<std::unique_ptr<Injector>> injectors_;
    ParticleStore particles_;
    NeighbourList neighbours_;
    ExternalForceCallback externalForce_;
    ContactRecorder recorder_;
    PairContacts pairContacts_;
    WallContacts wallContacts_;
    VelocityVerlet integrator_;
    double wallGridReach_ = 0.0;

    std::vector<PairHistory> pendingHistories_;
    bool historiesCaptured_ = false;
    bool needsRebuild_ = true;
    bool forcesValid_ = false;
    std::uint64_t rebuildCounter_ = 0;
    double time_ = 0.0;
    std::uint64_t stepCount_ = 0;
    ParticleId nextId_ = 0;

    MassAccount account_;
    std::vector<RemovedParticle> removed_;
    std::vector<ParticleInit> createdBuffer_;
    std::vector<std::size_t> nearInjectorBuffer_;
    StepProfile profile_;
    // the energy check's window (checkState is a diagnostic: const, it only moves the window)
    mutable bool energyWindowStarted_ = false;
    mutable double windowContactWork_ = 0.0;
    mutable double windowElasticEnergy_ = 0.0;
    mutable double windowExternalWork_ = 0.0;
    FreeFlightClassifier freeFlightClassifier_;
    WallMesh freeFlightWalls_;  // the walls with a search grid of reach r_max + skin + maxReach
    std::vector<std::uint8_t> inContactBuffer_;
    std::vector<InjectionZone> injectionZones_;
    bool multiRateActive_ = false;
    std::size_t outerSubStep_ = 0;
    std::size_t outerSubSteps_ = 0;
    double outerStep_ = 0.0;
    std::size_t freeFlightCount_ = 0;
    std::vector<std::uint32_t> activeParticles_;  // the sub-stepped particles of the outer step
    bool activeListStale_ = true;                 // indices changed since activeParticles_ was collected
    bool neighboursAmongActive_ = false;          // the pair and wall lists hold the active particles only
    std::vector<std::uint32_t> freeParticles_;    // endOuterStep: the free ones, for the leaver check
    double elasticEnergy_ = 0.0;
    double maxOverlapRatio_ = 0.0;
    double largestRadius_ = 0.0;  // largest radius ever added or injectable (conservative)
    Vec3 wallBoxLower_ = Vec3::Constant(-infinity);
    Vec3 wallBoxUpper_ = Vec3::Constant(infinity);
    std::unique_ptr<Decomposition> decomposition_;  // null: a serial run
};

} // namespace dem
} // namespace pneuBend
