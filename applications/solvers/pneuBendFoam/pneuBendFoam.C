/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Application
    pneuBendFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for the incompressible, turbulent gas of dilute
    pneumatic conveying, with the particle phase coupled through a momentum
    source.

    The gas equations carry the gas volume fraction alphac of the cloud,

        ddt(alphac) + div(alphac U) = 0
        ddt(alphac, U) + div(alphaPhi, U) - U (ddt(alphac) + div(alphaPhi))
            - div(alphac nuEff dev2(grad(U))) = -alphac grad(p_rgh) - S/rho

    (UEqn.H, pEqn.H: one set of equations).  By default the gas is
    void-free, alphac = 1: div(U) = 0 and
        ddt(U) + div(phi, U) - div(nuEff dev2(grad(U))) = -grad(p) + g - S/rho;
    coupling voidFraction (constant/cloudProperties) sets alphac = 1 - alpha_p
    from the particles each gas step (the pressure gradient weighted by
    alphac, see UEqn.H), and the inlet then fixes the mixture's volume flux
    (the gas inflow less the particles' volume entering, mixtureInlet.H).  Here p is the kinematic pressure (static pressure
    / rho, hydrostatic head included), g gravity from constant/g and S the
    particles' momentum source per unit volume [N/m^3] (the drag impulse of
    the particles in a cell over the gas step, divided by the step and the
    cell volume).  With one gas density gravity is balanced exactly by the
    hydrostatic head: the solver solves for p_rgh = p - g.(x - hRef) (hRef
    from constant/hRef, optional, default 0: the cases set it to the outlet
    height so that p = p_rgh = 0 there) and writes p = p_rgh + g.(x - hRef).
    The particle source enters the pressure equation as a face flux (as
    body forces are treated in OpenFOAM's buoyant and DPM solvers), so that
    a force balanced by a pressure gradient gives no spurious velocity and
    no checkerboard pressure.  dragSource semiImplicit: the drag part of S
    is linearised in the gas velocity (K u^(n+1) implicit), see
    bodyForceFlux.H; the momentum exchanged with the new velocity is logged
    each step.

    The gas step is the controlDict's deltaT or, with adjustTimeStep yes,
    derived from the Courant target maxCo (maxDeltaT the largest), always
    a whole number of DEM sub-steps and hitting the write times
    (gasTimeStep.H; speed fast of the tutorials).  Guards: a Courant number
    past maxCourantDivergence (a diverging gas) and a pressure drop that
    swings from step to step (a gas that oscillates without diverging,
    pressureDropSwing.H) stop the run with the safe gas step.

    PIMPLE pressure-velocity coupling; turbulence from
    constant/turbulenceProperties (the base cases use standard k-epsilon
    with wall functions); fvOptions are applied to U.

    The particle cloud (Foam::demCloud, src/dem/openfoam; configured in
    constant/cloudProperties, see demCloud.H) advances once per gas time
    step, before the PIMPLE loop, in DEM sub-steps against the gas field of
    the previous step, and supplies S (coupling voidFree; zero for oneWay
    and none).  It writes lagrangian/<cloudName> and uniform/demState at
    write times and restarts from them.  A time folder is complete or, for
    a restart, not there: it is marked (uniform/writeInProgress) until every
    file of the gas and the cloud is written, a write error stops with the
    system's reason, and a folder left marked by an interrupted run is moved
    aside at start-up (<time>.incomplete, with a Warning), so that startFrom
    latestTime takes the newest complete time (completeTimeWrite.H).
    Without constant/cloudProperties S
    is zero and the solver is a single-phase gas solver.

Usage
    In a case folder:  blockMesh && pneuBendFoam

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "demCloud.H"
#include "completeTimeWrite.H"
#include "exactStartTime.H"
#include "caseChecks.H"
#include "gasTimeStep.H"
#include "pressureDropSwing.H"
#include "mixtureInlet.H"

#include <chrono>
#include <malloc.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for the incompressible, void-free gas of dilute"
        " pneumatic conveying, two-way coupled to a DEM particle cloud."
    );

    // Keep freed memory in the heap: by default glibc returns every large
    // block (the gas fields' temporaries) to the kernel at once, and every
    // gas step then pays the page faults of re-mapping them
    mallopt(M_MMAP_THRESHOLD, 256*1024*1024);
    mallopt(M_TRIM_THRESHOLD, 1024*1024*1024);
    mallopt(M_TOP_PAD, 64*1024*1024);

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // Time folders of an interrupted write are moved aside before Time
    // chooses the start time (completeTimeWrite.H)
    const wordList incompleteTimes(completeTimeWrite::moveIncomplete(args));
    // The dictionaries the user edits: named errors (caseChecks.H)
    caseChecks::controlDict(args);
    #include "createTime.H"
    completeTimeWrite::checkStartTime(runTime, incompleteTimes);
    // A restart at the written run's exact time, not its folder's rounded
    // name (exactStartTime.H)
    exactStartTime::restore(runTime);
    caseChecks::gravity(runTime);
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "gasVolumeFraction.H"
    #include "initContinuityErrs.H"

    // The gas step: fixed, or from the Courant target in whole DEM
    // sub-steps, hitting the write times (gasTimeStep.H)
    gasTimeStep gasStep
    (
        runTime,
        demCloudPtr.valid() ? demCloudPtr->timeStep() : 0
    );
    #include "CourantNo.H"
    gasStep.setInitial(CoNum);
    // A gas that oscillates from step to step without diverging stops the
    // run (pressureDropSwing.H)
    pressureDropSwing pressureDropGuard
    (
        pimple.dict(), rhoGas.value(), phi, voidFraction
    );

    turbulence->validate();

    // Gas stability guards (gasStabilityCheck.H)
    const scalar maxCourantDivergence =
        pimple.dict().lookupOrDefault<scalar>("maxCourantDivergence", 15);
    if (maxCourantDivergence <= 1)
    {
        FatalIOErrorInFunction(pimple.dict())
            << "Entry 'maxCourantDivergence' in " << pimple.dict().name()
            << " must be > 1 (default 15), found " << maxCourantDivergence
            << exit(FatalIOError);
    }
    // At least one outer and one pressure corrector: 0 would skip the gas
    // equations silently
    if (pimple.nCorrPIMPLE() < 1 || pimple.nCorrPISO() < 1)
    {
        FatalIOErrorInFunction(pimple.dict())
            << "Entries 'nOuterCorrectors' (" << pimple.nCorrPIMPLE()
            << ") and 'nCorrectors' (" << pimple.nCorrPISO() << ") in "
            << pimple.dict().name() << " must be >= 1 (0 solves no gas"
            << " momentum or no pressure equation)" << exit(FatalIOError);
    }
    bool courantWarned = false;
    scalar courantSafeDeltaT = runTime.deltaTValue();
    bool courantSafeFromStep = false;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "CourantNo.H"
        #include "gasStabilityCheck.H"
        gasStep.set(CoNum);

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The particle cloud advances here, once per gas step and outside
        // the PIMPLE loop (DEM sub-steps against the gas field of the last
        // step), and fills particleMomentumSource.  concurrentDEM: the DEM
        // advances over this step on its own thread while the gas is solved
        // (finishEvolve below), and the gas step takes the source of the
        // DEM step that ran beside the last gas step.
        if (demCloudPtr.valid())
        {
            demCloudPtr->startEvolve();
            demCloudPtr->setMomentumSource(particleMomentumSource);
        }
        #include "bodyForceFlux.H"

        const auto gasStart = std::chrono::steady_clock::now();
        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }
        if (semiImplicitDrag)
        {
            // Interphase momentum with the implicit part: the gas received
            // sum((S - K u^n + K u^(n+1)) V) dt with the new gas velocity;
            // the particles the impulse S V dt of their DEM step and their
            // share of K (u^(n+1) - u^n) V dt (demCloud::correctParticles,
            // given to them before their next DEM step)
            const scalar dt = runTime.deltaTValue();
            const vector correction = demCloudPtr->correctParticles(U);
            const vector particleImpulse =
                dt*gSum(particleMomentumSource.primitiveField()*mesh.V())
              + correction;
            const vector gasImpulse = dt*gSum
            (
                (
                    particleDragCoefficient.primitiveField()
                   *U.primitiveField()
                  - rhoGas.value()*particleBodyForce.primitiveField()
                )*mesh.V()
            );
            Info<< "semiImplicit drag balance: particle drag impulse "
                << particleImpulse << " N s (of which the implicit part's "
                << correction << "), gas source impulse "
                << gasImpulse << " N s, relative difference "
                << mag(gasImpulse - particleImpulse)
                  /max(mag(particleImpulse), VSMALL)
                << endl;
        }
        if (demCloudPtr.valid())
        {
            demCloudPtr->finishEvolve();
        }
        pressureDropGuard.check(p_rgh, phi);

        // A time folder complete or, for a restart, not there: marked as
        // being written until the gas and the cloud have written every
        // file (completeTimeWrite.H)
        const auto outputStart = std::chrono::steady_clock::now();
        // (the written inlet holds the set velocity)
        mixtureInletFlux.restore();
        // The time folders at 17 digits whatever writePrecision says (the
        // log and the messages keep it): binary fields keep their uniform
        // entries in ascii (the inlet's k, epsilon and nut), and at 8 digits
        // a restart read them a bit off (exactStartTime.H)
        const unsigned int logPrecision =
            IOstream::defaultPrecision(exactStartTime::writePrecision);
        const bool writeTime = runTime.writeTime();
        if (writeTime)
        {
            completeTimeWrite::begin(runTime);
            completeTimeWrite::writeGas(runTime);
        }
        else
        {
            runTime.write();
        }

        if (demCloudPtr.valid())
        {
            // The run profile's gas and output times (the cloud times its
            // own output and its parts of evolve())
            const auto outputEnd = std::chrono::steady_clock::now();
            demCloudPtr->addSolverTimes
            (
                std::chrono::duration<double>(outputStart - gasStart).count(),
                std::chrono::duration<double>(outputEnd - outputStart).count()
            );
            demCloudPtr->write();
        }
        IOstream::defaultPrecision(logPrecision);
        if (writeTime)
        {
            completeTimeWrite::end(runTime);
        }

        runTime.printExecutionTime(Info);
    }

    if (demCloudPtr.valid())
    {
        demCloudPtr->writeSummary();
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
