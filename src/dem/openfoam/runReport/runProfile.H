/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::runProfile

Description
    The wall time of a coupled run by part: the gas (the solver's PIMPLE
    loop), the DEM phases (the core's own profile), the coupling (cell
    location, interpolation and drag, source assembly, the source's
    smoothing), analysis and output, per simulated second and as a share of
    the run.  The cloud and its sub-models add their parts; write() logs the
    table every checkInterval gas steps and at the end of the run.  The DEM
    throughput is per second of the DEM and the per-particle coupling: the
    smoothing's work is per cell and left out of it.

    With concurrentDEM the DEM and the coupling run on the DEM thread beside
    the gas: the main thread's waits for it are a line of their own (the
    source's smoothing runs on the main thread).

    The measured profiles of the tutorials are in benchmarks/coupledRun.

Usage
    No keywords: the cloud writes it (cloudProperties checkInterval sets
    how often).

SourceFiles
    runProfile.C

\*---------------------------------------------------------------------------*/

#ifndef runProfile_H
#define runProfile_H

#include "scalar.H"
#include "label.H"
#include "word.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace pneuBend
{
namespace dem
{
    struct StepProfile;
}
}

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class runProfile Declaration
\*---------------------------------------------------------------------------*/

class runProfile
{
public:

    // Public Data: wall times [s]

        //- Cell location of the particles (the drag callback's walk)
        scalar locateTime;

        //- Of it, the decomposed run's departures (booking and location at
        //  the core's departures callback), which the core times inside
        //  its neighbour search: taken out of that line, counted once
        scalar locateInNeighbourSearch;

        //- Gas velocity interpolation and drag law
        scalar dragTime;

        //- Source assembly, coupling number, void fraction, the
        //  interpolator's set-up
        scalar sourceTime;

        //- Of the momentum source's smoothing (sourceSmoothing times it all:
        //  write()'s smoothing), the part inside the solver's gas time (the
        //  semi-implicit correction's), taken out of that at each step
        scalar smoothingInGasTime;

        //- Run analysis, wear fields and state checks
        scalar analysisTime;

        //- Cloud output at write times
        scalar outputTime;

        //- Reported by the solver: the PIMPLE loop and the field output
        scalar solverGasTime;
        scalar solverOutputTime;

        //- concurrentDEM: the main thread's waits for the DEM thread, its
        //  set-up of the gas velocity, and its share of the current step
        //  inside the solver's gas time
        scalar threadWaitTime;
        scalar setupTime;
        scalar stepMainThreadTime;

        //- The DEM steps: the current one's start and wall time, all
        double stepStart;
        scalar stepWallTime;
        scalar totalWallTime;

        //- Simulated time of the DEM steps so far
        scalar totalSimulatedTime;

        //- Wall clock at construction (the run's start)
        const double runStartClock;


    // Constructors

        //- Zero times, the run's clock started
        runProfile();


    // Member Functions

        //- Seconds of a steady clock
        static double wallClock();

        //- Logs the profile; dem: the core's phases, smoothing: the
        //  momentum source's smoothing so far [s]
        void write
        (
            const word& cloudName,
            const pneuBend::dem::StepProfile& dem,
            const label gasSteps,
            const bool concurrent,
            const scalar smoothing
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
