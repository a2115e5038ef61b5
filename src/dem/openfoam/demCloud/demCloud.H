/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::demCloud

Description
    The DEM particle cloud of pneuBendFoam: an assembler, as OpenFOAM's
    KinematicCloud is.  It owns the pneuBend DEM core (through the plain
    C++ facade pneuBend::coupling::DEMCore, demCoreBridge.H) and a small set
    of sub-models, each selected at run time by a keyword of
    constant/cloudProperties, and calls them in the order of a gas step:

      1. stepping (submodels/Stepping: sequential | concurrent) decides
         when the DEM step runs: before the gas solve, or beside it on a
         thread of its own;
      2. the gas velocity of the step's start is prepared for the
         gasInterpolation (submodels/GasInterpolation: cell | cellPoint);
      3. the DEM sub-steps: at every sub-step the core calls back for the
         particles' forces: particleTracking (submodels/ParticleTracking)
         locates the particles in the mesh every interpolationInterval
         sub-steps, the gasInterpolation gives the gas velocity there, the
         dragModel (submodels/DragModel: schillerNaumann | diFelice) the
         force, with the particle's velocity of the sub-step;
      4. the momentumSource (submodels/MomentumSource: explicit |
         semiImplicit) books the drag impulse into the cells the particles
         held at each location (where the particle went), the rest at the
         step's end, and computes the coupling number; the couplingModel
         (submodels/CouplingModel: voidFree | voidFraction | oneWay | none)
         says whether the gas gets it back and updates the gas volume
         fraction;
      5. on the main thread: the checks (the source's coupling-number
         guard, the core's state), the step's report, the run analysis
         (cloudAnalysis), the wall wear map (wallWear), the run profile
         (runReport/runProfile);
      6. at write times, cloudIO (submodels/CloudIO) writes the lagrangian
         cloud and the restart state.
    The core's settings and its walls, outlets and injection come from
    coreSetup; the regime numbers and modelSelection auto's choices are
    printed at start-up (runReport/regimeReport, modelSelection).

    Drag is evaluated every DEM sub-step against the gas field frozen at
    the start of the gas step: the particles' drag relaxation time is long
    against the gas step, but a particle changes cells within a gas step
    and its velocity changes in every wall contact, so the slip must follow
    the particle sub-step by sub-step.  (The velocity-Verlet half kick at
    the start of a gas step uses the drag of the end of the previous
    sub-step, as the integrator requires; the impulse booked is exactly the
    one the particles received.)

    particleMotion frozen: the particles are not moved (no DEM sub-step, no
    contacts); their drag is evaluated once per gas step at their fixed
    positions and velocities and booked as f dt_f (fixed packed beds).

    Particles leaving the mesh: a particle the cell walk finds more than a
    radius behind a wall face is removed as lost (the core's wall contacts
    see a centre less than a radius behind a facet); one beyond the
    injection patch is removed as back through the inlet, counted in the
    mass account and the per-step log line (particleTracking.H).

    dragSource semiImplicit: after the gas solve the particles are owed
    their share of the implicit part K (u^(n+1) - u^n) (correctParticles),
    given to them before their next DEM step, so that the gas and the
    particles exchange the same momentum (semiImplicitSource.H).

    Checks: the core's time-step check (Rayleigh time of the smallest
    particle, Hertz contact time at maxImpactSpeed) is reported at start-up;
    an "error" status stops with FatalIOError on timeStep, a "warning" is a
    Warning.  Every checkInterval gas steps the core's checkState() (NaN,
    overlaps, speeds, energy created by the contacts, lost particles, mass
    balance) is called, the regime of the state and the run profile are
    logged, and an unhealthy state stops the run with the diagnosis.  Lost
    particles are reported in a Warning with their position and reason.

    Diagnostics: DebugSwitches { demCloud 1; } logs the largest |S| and |U|
    per step and compares every cellPoint interpolation with OpenFOAM's own
    (gasInterpolations::cellPoint); DebugSwitches { demCloud 2; } with the
    entries debugCell (x y z) and debugSource (Sx Sy Sz) adds a fixed force
    density S [N/m^3] in the cell holding that point, to test the gas
    solver's response to a single-cell particle force.

    Decomposed runs (decomposePar; mpirun -np N pneuBendFoam -parallel):
    each processor owns the particles in its cells and steps them with the
    same DEM (the gathered wall, outlets and injector; ghost copies of the
    neighbours' particles within contact reach, refreshed every sub-step; a
    particle whose cell walk leaves through a processor face moves there
    with its whole state), so a decomposed run follows the serial one to
    round-off (tests/cases/parallel_cloudAgreement.sh).  The account, the
    run analysis, the wear and the regime are summed over the processors;
    every checkInterval gas steps the log gives the particles and ghosts
    per processor, the transfers and the DEM's load imbalance
    (demCloudParallel.C, parallel/cloudDecomposition.H).  A restart state
    is written per processor; pneuBendDEMState -reconstruct / -decompose
    merges or splits it for reconstructPar / decomposePar -time.  multiRate
    works decomposed: a particle flies free only if it is also clear of the
    other processors' domains (pneuBendDEM/FreeFlight.hpp), so near the
    processor boundaries fewer particles fly free than in serial.
    concurrentDEM works decomposed: the DEM's exchanges go over MPI on a
    communicator of their own (parallel/mpiExchange.H), not through
    Pstream, and pneuBendFoam asks MPI for MPI_THREAD_MULTIPLE (v1912 asks
    for MPI_THREAD_SINGLE: mpiThreadSupport.C of the solver), so each
    processor's DEM thread exchanges beside its gas solve; an MPI that
    provides less stops the run naming the entry.

Usage
    constant/cloudProperties (the keywords of the sub-models are described
    in their headers; coreSetup.H has the materials, contacts, injection
    and geometry):
    \verbatim
    cloudName           demCloud;
    coupling            voidFree;       // couplingModel.H
    dragModel           schillerNaumann;// dragModel.H (optional)
    dragSource          explicit;       // momentumSource.H
    sourceSmoothingLength 0;            // sourceSmoothing.H (optional)
    interpolation       cellPoint;      // gasInterpolation.H
    interpolationInterval 10;
    concurrentDEM       off;            // steppingModel.H
    timeStep            1e-6;
    injectionStartTime  0.5;
    maxImpactSpeed      15;
    checkInterval       100;
    particleMotion      moving;
    modelSelection      manual;         // modelSelection.H
    contactModel { ... }  particle { ... }  wall { ... }
    particleParticle { ... }  particleWall { ... }  injection { ... }
    outlets             (outlet);       // coreSetup.H
    wallPatches         (wall);
    wallSurface         meshFaces;      // coreSetup.H (or bendGeometry, triSurface)
    analysis            { ... }         // cloudAnalysis.H (optional)
    \endverbatim

    \table
        Property           | Description                               | Required | Default
        cloudName          | name of lagrangian/<cloudName>            | no  | demCloud
        coupling           | voidFree, voidFraction, oneWay, none      | yes |
        dragModel          | schillerNaumann, diFelice                 | no  | diFelice with voidFraction, else schillerNaumann
        dragSource         | explicit, semiImplicit                    | yes |
        sourceSmoothingLength | [m] the source spread over L by diffusion (sourceSmoothing.H), 0 .. a quarter of the mesh's smallest extent | no | 0
        explicitCouplingLimit | explicit: stop above this coupling number, > 0 | no | 2
        voidFreeSolidsFractionLimit | voidFree: warn above this peak solids fraction, (0, 1] | no | 0.03
        interpolation      | cell, cellPoint                           | yes |
        interpolationInterval | DEM sub-steps between cell location and gas velocity interpolation, >= 1 | no | 1
        concurrentDEM      | on: the DEM step beside the gas solve     | no  | off
        timeStep           | DEM sub-step [s], (0, 1]; deltaT/timeStep an integer (to 1e-6) | yes |
        injectionStartTime | [s] the gas develops alone before, >= 0   | yes |
        maxImpactSpeed     | [m/s] for the contact-time check, > 0     | no  | 15
        checkInterval      | gas steps between state checks, >= 1      | no  | 100
        particleMotion     | moving, frozen                            | no  | moving
        modelSelection     | manual, auto                              | no  | manual
        modelSelectionCoeffs | the thresholds of auto                  | no  |
        skin, multiRate, multiRateCoeffs, contactModel, particle, wall, particleParticle, particleWall, injection, outlets, wallPatches, wallSurface, triSurfaceCoeffs, manualInjection | see coreSetup.H | |
        voidFractionCoeffs | coupling voidFraction's kernel (couplingModels::voidFraction) | no |
        analysis           | run analysis                              | no  |
        restartParticles   | state, none: see cloudIO.H                | no  | state
        debugCell, debugSource | debug switch 2 only                   | no  |
    \endtable

    Every entry is checked: a missing or wrong entry (unknown keyword, value
    out of range, unknown name) stops with a FatalIOError naming the
    dictionary, the keyword and the allowed values.

SourceFiles
    demCloud.C
    demCloudIO.C
    demCloudParallel.C

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "Enum.H"
#include "runProfile.H"
#include "particleTracking.H"
#include "cloudIO.H"
#include "couplingModel.H"
#include "dragModel.H"
#include "gasInterpolation.H"
#include "momentumSource.H"
#include "steppingModel.H"
#include "wallWear.H"

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace pneuBend
{
namespace coupling
{
    class DEMCore;
    struct InjectionData;
    struct ParticleDeparture;
}
namespace dem
{
    struct MassAccount;
}
}

namespace Foam
{

class cloudAnalysis;
class cloudDecomposition;
class solidsFractionAverage;

/*---------------------------------------------------------------------------*\
                           Class demCloud Declaration
\*---------------------------------------------------------------------------*/

class demCloud
{
public:

    //- The couplings (the couplingModel types)
    enum class couplingType { voidFree, voidFraction, oneWay, none };

    static const Enum<couplingType> couplingTypeNames;

    //- Name of the dictionary in constant/
    static const word dictName;


private:

    //- The stepping models call the step's parts
    friend class steppingModel;


    // Private Data

        const fvMesh& mesh_;
        const volVectorField& U_;
        const scalar rhoGas_;
        const scalar muGas_;

        IOdictionary dict_;

        //- Wall time by part of the run (the run profile)
        mutable runProfile profile_;

        word cloudName_;
        scalar timeStep_;
        scalar injectionStartTime_;
        scalar maxImpactSpeed_;
        label checkInterval_;

        //- DEM sub-steps between cell location and gas velocity
        //  interpolation at the particles (the drag law itself is evaluated
        //  every sub-step with the held gas velocity)
        label interpolationInterval_;

        //- particleMotion frozen
        bool frozen_;

        //- Locate and interpolate in the next drag evaluation
        bool refreshGasVelocity_;

        //- runTime = core time + timeOffset_
        scalar timeOffset_;

        // Step results and counters

            label gasSteps_;
            label stepSubSteps_;
            label stepExited_;
            label stepInlet_;

        //- The injection patch (-1: none)
        label inletPatch_;
            label stepFreeFlight_;

            //- A failure of the DEM step, raised by finishStep()
            std::string demError_;

            //- Lost particles of the step, reported by finishStep()
            std::vector<std::string> stepLost_;

        //- The particles' cells
        particleTracking tracking_;

        //- Lagrangian output and restart state
        //- The solids fraction over several particle volumes (built at
        //  the first state check)
        std::unique_ptr<solidsFractionAverage> solidsAverage_;

        cloudIO io_;

        std::unique_ptr<pneuBend::coupling::DEMCore> core_;

        //- Decomposed run: the processors' part (nullptr in serial)
        std::unique_ptr<cloudDecomposition> decomposition_;

        //- Decomposed run: the processor face each departing particle
        //  crossed, by id, until it has left
        std::unordered_map<std::uint64_t, label> departureFace_;

        //- The particles were located in this DEM sub-step's departure
        //  check (decomposed run: before the step's rebuild)
        bool locatedInStep_;

        //- Decomposed run: how far a centre may stray past its processor's
        //  cells between two locations (the ghost reach covers it) [m]
        scalar ghostStray_;

        //- Decomposed run: particles sent to other processors and the DEM
        //  wall time at the last decomposition report
        //  (the report's bookkeeping: mutable, the end-of-run summary is
        //  const)
        mutable label transfersSinceReport_;
        mutable scalar reportedWallTime_;
        mutable label reportedExchanges_;
        mutable double reportedBytes_;
        mutable label reportedReductions_;
        mutable double reportedExchangeTime_;

        // The sub-models

            autoPtr<couplingModel> coupling_;
            autoPtr<dragModel> drag_;
            autoPtr<gasInterpolation> interpolation_;
            autoPtr<momentumSource> source_;
            autoPtr<wallWear> wear_;

            //- Run analysis (optional sub-dictionary 'analysis')
            std::unique_ptr<cloudAnalysis> analysis_;

            //- Last: destroyed first (the concurrent DEM thread ends before
            //  what it uses goes)
            autoPtr<steppingModel> stepping_;


    // Private Member Functions

        //- Checks the cloud dictionary's keywords; its cloudName
        static word readCloudName(const dictionary& dict);

        //- Reads the cloud's own entries (time step, checks)
        void readControls();

        //- Builds the sub-models and the core from the mesh and the
        //  dictionary, and reads the start time's state
        void construct(const vector& g);

        //- Decomposed run: the cloud over the processors (after the
        //  geometry, before any particle is added; demCloudParallel.C)
        void decompose(const label inletPatch);

        //- Decomposed run: the DEM's exchanges between neighbour processors
        //  only, for the ghost reach of the particles and of the injector
        //  (after the time step and the particles are known)
        void setDecompositionNeighbours();

        //- Decomposed run: how far a centre may stray past its processor's
        //  cells between two locations at the current DEM step [m]
        scalar ghostStray() const;

        //- Decomposed run: the particles that left this processor in the
        //  DEM sub-step's drift (located at the refresh sub-steps)
        void findDepartures
        (
            std::vector<pneuBend::coupling::ParticleDeparture>& departures
        );

        //- Decomposed run: particles and ghosts per processor, transfers,
        //  the DEM's load imbalance (every checkInterval gas steps, and at
        //  the end of the run)
        void reportDecomposition() const;

        //- The mass account over all processors
        pneuBend::dem::MassAccount account() const;

        //- The start-up report and the sub-step check
        void checkTimeStep
        (
            const labelList& wallPatches,
            const wordList& outletNames,
            const label inletPatch,
            const scalar inletArea,
            const pneuBend::coupling::InjectionData& injection
        );

        //- The drag callback of every sub-step
        void computeDrag();

        //- DEM sub-steps of the current gas step (deltaT/timeStep, which
        //  must be an integer)
        label subSteps() const;

        //- The gas velocity of the step's start for the DEM step, and the
        //  interpolator on it (on the main thread)
        void prepareGasVelocity();

        //- The DEM sub-steps of the gas step, the drag impulse per cell and
        //  the coupling number: no output, no error, no registered field
        //  (concurrentDEM runs it on the DEM thread)
        void advanceParticles(const label nSub);

        //- Between sub-steps: removes the particles the cell walk found
        //  beyond a wall face (lost) or the inlet (back through the inlet)
        void removeOutside();

        //- After advanceParticles (on the main thread): its failure or
        //  lost particles, the coupling and void-fraction checks, the step
        //  report, the analysis, the wear fields and the state checks
        void finishStep();


public:

    //- Runtime type information
    ClassName("demCloud");


    // Constructors

        //- Construct from the gas velocity, density [kg/m^3], dynamic
        //  viscosity [Pa s] and gravity [m/s^2]
        demCloud
        (
            const volVectorField& U,
            const scalar rhoGas,
            const scalar muGas,
            const vector& g
        );

        //- No copy
        demCloud(const demCloud&) = delete;
        void operator=(const demCloud&) = delete;


    //- Destructor
    ~demCloud();


    // Member Functions

        //- True if the case has constant/cloudProperties
        static bool present(const fvMesh& mesh);

        const word& name() const
        {
            return cloudName_;
        }

        //- The coupling
        couplingType coupling() const;

        //- The DEM sub-step [s]: every gas step is a whole number of them
        scalar timeStep() const
        {
            return timeStep_;
        }

        //- Advances the particles over the current gas step (time().deltaT())
        void evolve();

        //- concurrentDEM on: the DEM step beside the gas solve
        bool concurrent() const;

        //- The start of a gas step (stepping): sequential, the particles'
        //  advance over it; concurrentDEM on, its start on the DEM thread
        //  against the gas velocity of the step's start (a copy), after
        //  the last step was finished: setMomentumSource() then gives the
        //  source of the last finished DEM step
        void startEvolve();

        //- concurrentDEM on: waits for the DEM thread and reports its step
        //  (nothing if none runs)
        void finishEvolve();

        //- Sets S = particles' drag impulse/(dt V) of the last finished DEM
        //  step (zero for oneWay/none) and logs the momentum balance
        void setMomentumSource(volVectorField& S);

        //- dragSource semiImplicit
        bool semiImplicit() const;

        //- The source is spread over sourceSmoothingLength (> 0)
        bool sourceSmoothed() const;

        //- Sets the gas volume fraction (1 - alpha_p with coupling
        //  voidFraction, else 1)
        void setVoidFraction(volScalarField& alphac) const;

        //- Volume of the particles injected in the last DEM step [m^3]
        //  (all processors; coupling voidFraction, else 0)
        scalar injectedVolume() const;

        //- The injection patch (-1: none)
        label inletPatch() const
        {
            return inletPatch_;
        }

        //- Sets K = sum(f/|u - v|)/V_cell [kg/m^3/s] of the particles of each
        //  cell at the end of the last finished DEM step (zero for
        //  oneWay/none), and keeps dragVelocity() as the linearisation
        //  point u^n
        void setDragCoefficient(volScalarField& K);

        //- dragSource semiImplicit, after the gas solve with the new gas
        //  velocity U (before finishEvolve): the impulse K (u^(n+1) - u^n)
        //  V dt the gas took beyond S, owed by the particles and given to
        //  them before their next DEM step [N s] (zero for explicit)
        vector correctParticles(const volVectorField& U);

        //- The gas velocity the drag of the last finished DEM step saw (the
        //  semi-implicit source's linearisation point): U, or with
        //  concurrentDEM the copy its step started from
        const volVectorField& dragVelocity() const;

        //- Writes the cloud and the restart state at write times
        void write();

        //- Adds the solver's wall times of a gas step [s]: its PIMPLE loop
        //  and its field output
        void addSolverTimes(const scalar gasSeconds, const scalar outputSeconds);

        //- Logs the wall time by part of the run (gas, DEM phases,
        //  coupling, analysis, output) per simulated second
        void writeProfile() const;

        //- Logs the run summary (with the profile)
        void writeSummary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
