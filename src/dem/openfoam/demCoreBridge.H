/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    pneuBend::coupling::DEMCore

Description
    A narrow, plain C++11 facade over the C++17 DEM core (pneuBendDEM::DEMSystem).

    Why: OpenFOAM v1912's headers are tested at -std=c++11 (wmake's default)
    and give a deprecation warning (std::iterator in labelRange.H) at
    -std=c++17, while the DEM core is C++17 and may use C++17 in its public
    headers.  This header includes neither: it uses only the standard library,
    plain arrays and the core's one C++11 header of result types (below).
    Its implementation, demCoreBridge.cpp, is the only file that includes
    the core's other headers; Make/options compiles that one file at
    -std=c++17 and it includes no OpenFOAM header, so no warning needs to be
    silenced anywhere.  Everything OpenFOAM-side (demCloud and its
    sub-models) talks to the core through this class.

    Particle data are exposed as read-only views (stride 3 for vectors) that
    stay valid until the next step() or particle removal.

    The core's results (removed particles, the mass account, the state
    diagnosis, the time-step report, the step profile, contact statistics,
    wall wear) are its own plain types of pneuBendDEM/Results.hpp, a C++11
    header without Eigen (as DragLaw.hpp): this facade forwards them as
    they are, both sides use the same types.  Only the inputs (settings,
    faces, injection) are the facade's own.

Usage
    No keywords: demCloud builds it from its dictionary (coreSetup.H).
    \verbatim
    pneuBend::coupling::DEMCore core(settings);
    core.addWalls(faces);  core.addOutlet("outlet", faces);
    core.addInjector("injection", injection, faces);
    core.setForceCallback(drag);
    core.step(dt);
    const pneuBend::dem::MassAccount account = core.account();
    \endverbatim

SourceFiles
    demCoreBridge.cpp

\*---------------------------------------------------------------------------*/

#ifndef pneuBendDemCoreBridge_H
#define pneuBendDemCoreBridge_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pneuBendDEM/Results.hpp"

namespace pneuBend
{
namespace coupling
{

//- Bad input detected by the core: parameter name and message
class CoreError
:
    public std::runtime_error
{
    std::string parameter_;

public:

    CoreError(const std::string& parameter, const std::string& message)
    :
        std::runtime_error(message),
        parameter_(parameter)
    {}

    const std::string& parameter() const
    {
        return parameter_;
    }
};


struct ElasticData
{
    double shearModulus;
    double poissonRatio;
};

struct PairData
{
    double restitution;
    double slidingFriction;
    double rollingFriction;
};

//- Everything needed to construct the core (materials, models)
struct CoreSettings
{
    double gravity[3];
    double skin;
    std::string normalTangentialModel;
    std::string rollingModel;
    //- "clippedReference" | "calibrated" | "unclipped" (ContactModel.hpp)
    std::string normalDamping = "calibrated";
    bool particleParticleContacts;
    bool multiRate;                 // free flight over the gas step
    double multiRateMaxReach;       // [m]
    double multiRateAccelerationSafety;
    double multiRateMargin;         // [m]
    double particleDensity;
    ElasticData particleElastic;
    ElasticData wallElastic;
    PairData particleParticle;
    PairData particleWall;
};

//- Polygon faces: points (x y z flattened), faces (point labels), patch of each face
struct FaceSet
{
    std::vector<double> points;
    std::vector<std::vector<int>> faces;
    std::vector<int> facePatch;
};

//- Injection at a set of faces whose normals point out of the domain
struct InjectionData
{
    std::string sizeType;       // fixed | uniform | truncatedNormal
    double radius;              // fixed
    double minRadius;           // uniform, truncatedNormal
    double maxRadius;
    double meanRadius;          // truncatedNormal
    double standardDeviation;   // truncatedNormal
    double massFlowRate;        // [kg/s]
    double velocity[3];
    double startTime;           // core time [s]
    std::uint64_t seed;
};

//- Contact region of a contact: point (x y z), wall contact or not;
//  a result outside [0, regionCount) is not counted
//- What the injector delivered against what was asked (its mass
//  accumulator holds the requested mass not yet placed)
struct InjectionStatus
{
    double requestedMass;       // [kg] mass flow x active time so far
    double injectedMass;        // [kg]
    double backlogMass;         // [kg] requested, not yet placed
    double nextParticleMass;    // [kg] the next particle's
    std::uint64_t injectedCount;
    std::uint64_t failedAttempts; // placements refused (overlap)
};


typedef std::function<int(const double* point, bool isWall)>
    ContactClassifier;


//- The processes of a decomposed run, as the core needs them (the adapter
//  implements it over OpenFOAM's Pstream).  Every call is collective: all
//  processes make it at the same point.
class ProcessExchange
{
public:
    virtual ~ProcessExchange() = default;
    virtual int rank() const = 0;
    virtual int processCount() const = 0;
    //- Logical or over the processes
    virtual bool anyOf(bool flag) = 0;
    //- Maximum over the processes
    virtual double maxOf(double value) = 0;
    //- send[p]: the bytes for process p (send[rank()] empty); on return
    //  received[p] holds what p sent to this process
    virtual void exchangeBytes
    (
        const std::vector<std::vector<char>>& send,
        std::vector<std::vector<char>>& received
    ) = 0;
};

//- An owned particle (index) whose centre left this process's domain, and
//  the process that holds it now
struct ParticleDeparture
{
    std::size_t index;
    int rank;
};

//- The decomposition of the particles over the processes
//  (DEMCore::setDecomposition; pneuBendDEM/DomainExchange.hpp)
struct DecompositionData
{
    ProcessExchange* exchange = nullptr;
    //- Once per DEM step after the drift: the owned particles that left
    std::function<void(std::vector<ParticleDeparture>&)> departures;
    //- Before a departing particle leaves: the adapter's own bytes for it
    std::function<void(std::size_t index, int toRank, std::vector<char>&)>
        departing;
    //- A particle arrived (owned here now, at index) with those bytes
    std::function
    <
        void(std::size_t index, int fromRank, const char*, std::size_t)
    > arrived;
    //- The other processes whose domain comes within reach of a point
    std::function<void(const double* point, double reach, std::vector<int>&)>
        ghostRanks;
    //- The process whose domain holds an injection candidate's centre
    std::function<int(const double* centre)> injectionRank;
};


//- The DEM states (DEMCore::writeState text) of the processors of a
//  decomposed run merged into one serial state
//  (pneuBendDEM/DecomposedState.hpp)
std::string mergeDecomposedStates(const std::vector<std::string>& states);

//- A serial state split into processCount states: each particle to
//  ownerRank(id, position); particleDensity[m] of each particle material
std::vector<std::string> splitSerialState
(
    const std::string& state,
    int processCount,
    const std::function<int(std::uint64_t id, const double* position)>&
        ownerRank,
    const std::vector<double>& particleDensity
);


class DEMCore
{
    struct Impl;
    std::unique_ptr<Impl> impl_;

public:

    //- Construct with materials; throws CoreError for bad values
    explicit DEMCore(const CoreSettings& settings);

    ~DEMCore();

    DEMCore(const DEMCore&) = delete;
    DEMCore& operator=(const DEMCore&) = delete;


    // Configuration (before the first step)

        //- Wall faces (normals out of the fluid, OpenFOAM convention)
        void addWalls(const FaceSet& faces);

        //- The contact wall: the exact bend pipe (pipe radius r, bend
        //  radius R (0: mitre), inlet and outlet lengths [m]; the
        //  convention of system/bendGeometryDict); the wall faces (addWalls,
        //  first) then only carry the wear. Returns the largest distance of
        //  a wall face point from that surface [m] (a check that the mesh
        //  is the dictionary's pipe)
        double useBendPipeSurface
        (
            double pipeRadius,
            double bendRadius,
            double inletLength,
            double outletLength
        );

        //- The contact wall: the triangles of an STL file (ASCII or binary)
        //  whose normals point out of the fluid (or into it), smoothed with
        //  this feature angle [deg] (0: the flat facets); the wall faces
        //  then only carry the wear. Returns the number of triangles
        std::size_t useTriangulatedSurface
        (
            const std::string& stlFile,
            bool normalsPointOutOfFluid,
            double smoothingFeatureAngle
        );

        //- What the smoothing's welding found (useTriangulatedSurface with
        //  a feature angle): vertices, open, feature and non-manifold
        //  edges, and the smooth surface's largest height over the facets [m]
        struct SmoothedSurfaceReport
        {
            std::size_t vertices = 0, openEdges = 0, featureEdges = 0,
                nonManifoldEdges = 0;
            double maxHeight = 0;
        };
        SmoothedSurfaceReport smoothedSurfaceReport() const;

        //- Wall contacts whose point had no wall face within the search
        //  reach (their wear is not recorded)
        std::uint64_t unmappedWearContacts() const;

        //- Outlet plane from planar patch faces
        void addOutlet(const std::string& name, const FaceSet& faces);

        //- Injector at planar patch faces
        void addInjector
        (
            const std::string& name,
            const InjectionData& data,
            const FaceSet& faces
        );

        //- Called every step after the drift and before the contact forces;
        //  must fill externalForces() for all particles
        void setForceCallback(const std::function<void(double)>& callback);

        //- Manual injection from a particle file (pneuBendDEM/ParticleFile.hpp:
        //  x y z vx vy vz wx wy wz radius per line), with the particle
        //  material; throws CoreError naming the file and line.  Returns the
        //  number of particles added.
        std::size_t addParticlesFromFile(const std::string& path);
        //- The same in a decomposed run: every process reads the file and
        //  adds the particles whose centre it holds (held(point)); the
        //  others' ids are skipped, so ids are the same on every process.
        //  Returns the number added here
        std::size_t addParticlesFromFile
        (
            const std::string& path,
            const std::function<bool(const double* point)>& held
        );
        //- Runs decomposed (before the first step): every process has the
        //  whole wall, outlets and injectors, and its own particles
        void setDecomposition(const DecompositionData& data);
        bool decomposed() const;


    // Running

        void step(double dt);

        //- Multi-rate stepping (pneuBendDEM/FreeFlight.hpp): begin an
        //  outer step of subSteps steps of dt, take them with step(), end it
        void beginOuterStep(double dt, std::size_t subSteps);
        void endOuterStep();

        //- During an outer step: 1 for particles (by index) whose external
        //  force is not needed at this sub-step; nullptr if all need it
        const std::uint8_t* externalForceSkips() const;

        //- Particles flying free in the current or last outer step
        std::size_t freeFlightCount() const;

        double time() const;

        std::uint64_t stepCount() const;


    // Particle views (valid until the next step)

        std::size_t size() const;
        //- Decomposed run: the ghost copies of other processors' particles
        std::size_t ghostCount() const;
        const std::uint64_t* ids() const;
        const double* positions() const;
        const double* velocities() const;
        const double* angularVelocities() const;
        const double* radii() const;
        const double* masses() const;
        const double* externalImpulses() const;
        double* externalForces();

        void resetExternalImpulse();

        //- The particles removed since the last call (exited or lost),
        //  with their external impulse since the last reset
        std::vector<dem::RemovedParticle> takeRemoved();

        //- Between steps: removes the particle of DEM id found outside the
        //  domain by the coupling's cell walk, lost or (inlet) back through
        //  the injection patch; false if no particle has that id
        bool removeOutside
        (
            std::uint64_t id,
            bool inlet,
            const std::string& reason
        );

        //- Between gas steps: adds the impulses J (by 3, by particle index)
        //  to the particles' momenta, v += J/m (the semi-implicit drag
        //  source's correction; not counted in externalImpulses())
        void addImpulses(const double* J);


    // Diagnostics

        dem::MassAccount account() const;

        //- Healthy, or the problems
        dem::StateDiagnosis checkState() const;

        dem::TimeStepReport checkTimeStep(double dt, double maxImpactSpeed) const;

        std::size_t wallFacetCount() const;

        //- Wall time by phase since the start
        const dem::StepProfile& profile() const;


    // Contact statistics by region (for the run analysis)

        //- Sets the classifier of the contact point; with logOnsets every
        //  onset is also kept until takeContactOnsets()
        void setContactRegions
        (
            int regionCount,
            const ContactClassifier& classifier,
            bool logOnsets
        );

        //- Totals of each region since the last reset (regions), the DEM
        //  steps accumulated (steps) and the onset log
        const dem::ContactStatistics& contactStatistics() const;

        //- The logged onsets since the last call (cleared)
        std::vector<dem::ContactOnsetEvent> takeContactOnsets();

        //- Zeroes the totals and the onset log
        void resetContactStatistics();

        //- Wear of each wall face (in the order of the addWalls faces)
        //  since the last call, which resets it
        std::vector<dem::WallFaceWear> takeWallWear();

        //- The injector's delivery so far (all zero without an injector)
        InjectionStatus injectionStatus() const;

        //- Smallest and largest radius the injector can create
        double minInjectableRadius() const;
        double maxInjectableRadius() const;

        //- The neighbour lists' skin [m] (the ghosts' reach beyond the radii)
        double skin() const;


    // State (full precision text)

        std::string writeState() const;

        void readState(const std::string& state);
};


} // End namespace coupling
} // End namespace pneuBend

#endif

// ************************************************************************* //
