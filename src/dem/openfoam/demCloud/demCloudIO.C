/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

// demCloud's output: the write-time fields and restart state, the run
// profile and the end-of-run summary.

#include "demCloud.H"
#include "demCoreBridge.H"
#include "coreSetup.H"
#include "regimeReport.H"
#include "cloudAnalysis.H"
#include "cloudDecomposition.H"

#include <cmath>
#include <sstream>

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
    // thread and finishStep(), booked on their own)
    profile_.solverGasTime +=
        gasSeconds - (concurrent() ? profile_.stepMainThreadTime : 0);
    profile_.stepMainThreadTime = 0;
    profile_.solverOutputTime += outputSeconds;
}


void Foam::demCloud::writeProfile() const
{
    profile_.write(cloudName_, core_->profile(), gasSteps_, concurrent());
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
    Info<< "    total drag impulse on particles "
        << source_->totalParticleImpulse()
        << " N s; largest relative momentum-balance error "
        << source_->maxBalanceError() << nl;
    if (source_->semiImplicit())
    {
        Info<< "    semiImplicit: share of K (u^(n+1) - u^n) of particles"
            << " removed before they took it (concurrentDEM) "
            << source_->undeliveredImpulse() << " N s" << nl;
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
