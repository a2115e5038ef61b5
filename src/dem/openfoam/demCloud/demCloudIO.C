/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

// demCloud's output: the start-up report with the sub-step check, the
// write-time fields and restart state, the run profile and the end-of-run
// summary.

#include "demCloud.H"
#include "demCoreBridge.H"
#include "coreSetup.H"
#include "regimeReport.H"
#include "cloudAnalysis.H"
#include "cloudDecomposition.H"

#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::checkTimeStep
(
    const labelList& wallPatches,
    const wordList& outletNames,
    const label inletPatch,
    const scalar inletArea,
    const pneuBend::coupling::InjectionData& injection
)
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const pneuBend::dem::TimeStepReport ts =
        core_->checkTimeStep(timeStep_, maxImpactSpeed_);

    Info<< "demCloud " << cloudName_ << ": coupling "
        << coupling_->type() << ", interpolation "
        << interpolation_->type() << " every "
        << interpolationInterval_ << " DEM sub-step(s) ('interpolationInterval'"
        << "), drag law " << drag_->type() << " every sub-step" << nl
        << "    walls: " << core_->wallFacetCount() << " facets of patches "
        << UIndirectList<word>(patches.names(), wallPatches) << nl
        << "    outlets: " << outletNames << nl
        << "    injection at patch " << patches[inletPatch].name()
        << " (area " << inletArea << " m^2): " << injection.massFlowRate
        << " kg/s from t = " << injectionStartTime_ << " s, radius "
        << injection.minRadius << " .. " << injection.maxRadius << " m" << nl
        << "    gas rho = " << rhoGas_ << " kg/m^3, mu = " << muGas_
        << " Pa s" << nl
        << "    DEM sub-step " << timeStep_ << " s: Rayleigh time "
        << ts.rayleighTime << " s (dt/T_R = " << ts.rayleighRatio
        << "), Hertz contact time at " << maxImpactSpeed_ << " m/s "
        << ts.contactTime << " s (" << ts.stepsPerContact
        << " sub-steps per contact)" << endl;

    if (ts.status == pneuBend::dem::TimeStepReport::Status::error)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'timeStep' in " << dict_.name() << " = " << timeStep_
            << " is too large: " << ts.message.c_str() << nl
            << "    (limits: dt <= 0.3 T_R and >= 10 sub-steps per contact)"
            << exit(FatalIOError);
    }
    else if (ts.status == pneuBend::dem::TimeStepReport::Status::warning)
    {
        WarningInFunction
            << "DEM sub-step " << timeStep_ << " s is marginal: "
            << ts.message.c_str() << nl
            << "    (recommended: dt <= 0.2 T_R and >= 20 sub-steps per"
            << " contact)" << endl;
    }
}



// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::write()
{
    if (!mesh_.time().writeTime())
    {
        return;
    }
    const double start = runProfile::wallClock();
    // (particleDragImpulse was written with the fields: the next window)
    source_->resetWrittenImpulse();
    io_.writeLagrangian(*core_, tracking_.cellOfId());
    io_.writeState
    (
        *core_, tracking_.cellOfId(), timeOffset_,
        source_->totalParticleImpulse(),
        [this](Ostream& os)
        {
            source_->writeCorrections(os);
            if (concurrent())
            {
                source_->writeLagged(os);
                stepping_->writeLagged(os);
            }
        }
    );
    profile_.outputTime += runProfile::wallClock() - start;
}


void Foam::demCloud::addSolverTimes
(
    const scalar gasSeconds,
    const scalar outputSeconds
)
{
    // (concurrentDEM: the solver's gas time holds the wait for the DEM
    // thread and finishStep(), booked on their own; the semi-implicit
    // correction's smoothing, booked on its line, in both modes)
    profile_.solverGasTime +=
        gasSeconds - (concurrent() ? profile_.stepMainThreadTime : 0)
      - profile_.smoothingInGasTime;
    profile_.stepMainThreadTime = 0;
    profile_.smoothingInGasTime = 0;
    profile_.solverOutputTime += outputSeconds;
}


void Foam::demCloud::writeProfile() const
{
    profile_.write
    (
        cloudName_, core_->profile(), gasSteps_, concurrent(),
        source_->smoothing().seconds()
    );
}


void Foam::demCloud::writeSummary() const
{
    coreSetup::checkDelivery(*core_, dict_, cloudName_, true);
    const pneuBend::dem::MassAccount a = account();
    Info<< nl << "demCloud " << cloudName_ << " summary:" << nl
        << "    particles: " << a.injectedCount << " injected, "
        << a.inDomainCount << " in domain, " << a.exitedCount << " exited, "
        << a.lostCount << " lost, " << a.inletCount
        << " back through the inlet" << nl
        << "    mass: injected " << a.injectedMass << " kg, in domain "
        << a.inDomainMass << ", exited " << a.exitedMass << ", lost "
        << a.lostMass << ", back through the inlet " << a.inletMass << nl
        << "    gas steps " << gasSteps_ << ", DEM time " << core_->time()
        << " s (" << core_->stepCount() << " sub-steps)" << nl
        << "    DEM wall time " << profile_.totalWallTime << " s = "
        << profile_.totalWallTime
          /max(1e3*profile_.totalSimulatedTime, VSMALL)
        << " s per simulated ms" << nl;
    tracking_.writeSummary();
    interpolation_->writeSummary();
    // (decomposed: the impulses over all processors; the balance error is
    // the global one already, momentumSource::checkBalance)
    Info<< "    total drag impulse on particles "
        << returnReduce(source_->totalParticleImpulse(), sumOp<vector>())
        << " N s; largest relative momentum-balance error "
        << source_->maxBalanceError() << nl;
    if (source_->semiImplicit())
    {
        Info<< "    semiImplicit: share of K (u^(n+1) - u^n) of particles"
            << " removed before they took it (concurrentDEM) "
            << returnReduce(source_->undeliveredImpulse(), sumOp<vector>())
            << " N s" << nl;
    }
    Info<< endl;
    // (unless the last check interval's report was just given)
    if (gasSteps_ % checkInterval_ != 0)
    {
        reportDecomposition();
    }
    writeProfile();
}


// ************************************************************************* //
