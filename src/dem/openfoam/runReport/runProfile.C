/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "runProfile.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "demCoreBridge.H"
#include "IOmanip.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::runProfile::runProfile()
:
    locateTime(0),
    locateInNeighbourSearch(0),
    dragTime(0),
    sourceTime(0),
    smoothingInGasTime(0),
    analysisTime(0),
    outputTime(0),
    solverGasTime(0),
    solverOutputTime(0),
    threadWaitTime(0),
    setupTime(0),
    stepMainThreadTime(0),
    stepStart(0),
    stepWallTime(0),
    totalWallTime(0),
    totalSimulatedTime(0),
    runStartClock(wallClock())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::runProfile::wallClock()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}


void Foam::runProfile::write
(
    const word& cloudName,
    const pneuBend::dem::StepProfile& core,
    const label gasSteps,
    const bool concurrent,
    const scalar smoothing
) const
{
    // (decomposed: the departures' location ran inside the core's
    // neighbour search; it is the cell location line's)
    pneuBend::dem::StepProfile p = core;
    p.neighbourSearch = std::max(p.neighbourSearch - locateInNeighbourSearch, 0.0);
    const scalar simulated = max(totalSimulatedTime, VSMALL);
    const scalar coupling = locateTime + dragTime + sourceTime;
    // The core counts the drag callback (locate + drag) in externalForces
    const scalar dem = p.neighbourSearch + p.pairContacts + p.wallContacts
      + p.integration + p.injection + p.freeFlight;
    const scalar output = outputTime + solverOutputTime;
    const scalar run = wallClock() - runStartClock;
    // (concurrentDEM: the DEM and the coupling ran on the DEM thread beside
    // the gas; the main thread's own time is the rest)
    // (the smoothing ran on the main thread in both)
    const scalar other = concurrent
      ? run - solverGasTime - threadWaitTime - setupTime - analysisTime
      - output - smoothing
      : run - solverGasTime - dem - coupling - smoothing - analysisTime
      - output;

    // (decomposed: the slowest processor's time, and the mean; collective)
    const bool decomposed = Pstream::parRun();
    auto line = [&](const char* name, const scalar local)
    {
        const scalar seconds =
            decomposed ? returnReduce(local, maxOp<scalar>()) : local;
        const scalar mean =
            decomposed
          ? returnReduce(local, sumOp<scalar>())/Pstream::nProcs() : local;
        std::string padded(name);
        padded.resize(std::max<std::size_t>(padded.size(), 34), ' ');
        Info<< "    " << padded.c_str()
            << setw(10) << seconds << " s " << setw(10)
            << seconds/simulated << " s/s " << setw(6)
            << label(std::round(100*seconds/max(run, VSMALL))) << " %";
        if (decomposed)
        {
            Info<< "   mean " << mean << " s";
        }
        Info<< nl;
    };
    Info<< "demCloud " << cloudName << " run profile over "
        << totalSimulatedTime << " simulated s (" << gasSteps
        << " gas steps, " << scalar(p.steps) << " DEM steps): wall time,"
        << " per simulated second, share"
        << (concurrent ? "; concurrentDEM: the DEM and coupling lines ran on"
            " the DEM thread, beside the gas" : "")
        << (
               decomposed
             ? "; decomposed: the slowest processor's, and the mean"
             : ""
           ) << nl;
    line("gas (PIMPLE loop)", solverGasTime);
    line("DEM: neighbour search", p.neighbourSearch);
    line("DEM: particle-particle contacts", p.pairContacts);
    line("DEM: particle-wall contacts", p.wallContacts);
    line("DEM: integration", p.integration);
    line("DEM: injection", p.injection);
    line("DEM: free flight (multiRate)", p.freeFlight);
    line("coupling: cell location", locateTime);
    line("coupling: interpolation and drag", dragTime);
    line("coupling: source assembly", sourceTime);
    line("coupling: source smoothing", smoothing);
    line("analysis, wear and checks", analysisTime);
    line("output (fields and cloud)", output);
    if (concurrent)
    {
        line("waiting for the DEM thread", threadWaitTime);
    }
    line("other", other);
    line("total", run);
    // (decomposed: all processors' particle-steps over the slowest one's
    // DEM and coupling time; the smoothing, per cell, not in it)
    const scalar particleSteps =
        decomposed
      ? returnReduce(scalar(p.particleSteps), sumOp<scalar>())
      : scalar(p.particleSteps);
    const scalar demCoupling =
        decomposed
      ? returnReduce(dem + coupling, maxOp<scalar>()) : dem + coupling;
    Info<< "    DEM throughput " << particleSteps/max(demCoupling, VSMALL)
        << " particle-steps per second of DEM and coupling time ("
        << particleSteps << " particle-steps at the DEM sub-step, "
        << scalar(p.freeParticleSteps) << " of them in free flight"
        << (decomposed ? "; all processors over the slowest one's time" : "")
        << ")" << endl;
}


// ************************************************************************* //
