/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "gasTimeStep.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasTimeStep::gasTimeStep(Time& runTime, const scalar demStep)
:
    runTime_(runTime),
    demStep_(demStep),
    adjust_(runTime.controlDict().lookupOrDefault("adjustTimeStep", false)),
    maxCo_(runTime.controlDict().lookupOrDefault<scalar>("maxCo", 1)),
    maxDeltaT_
    (
        runTime.controlDict().lookupOrDefault<scalar>("maxDeltaT", GREAT)
    ),
    adjustableWrite_
    (
        Time::writeControlNames.get("writeControl", runTime.controlDict())
     == Time::writeControls::wcAdjustableRunTime
    ),
    writeInterval_
    (
        runTime.controlDict().lookupOrDefault<scalar>("writeInterval", GREAT)
    ),
    writeStart_(runTime.startTime().value()),
    courantDeltaT_(runTime.deltaTValue())
{
    // (maxCo, maxDeltaT > 0: caseChecks::controlDict)
    if (adjust_)
    {
        Info<< "Gas step from the Courant target: maxCo " << maxCo_
            << ", maxDeltaT " << maxDeltaT_ << " s";
        if (demStep_ > 0)
        {
            Info<< ", whole DEM sub-steps of " << demStep_ << " s";
        }
        Info<< nl << endl;
    }
}


// * * * * * * * * * * * * * * Static Member Functions  * * * * * * * * * * //

Foam::label Foam::gasTimeStep::stepsTowards
(
    const label limitSteps,
    const label targetSteps
)
{
    // n = ceil(R/m) gas steps reach the target; ceil(R/n) <= m DEM steps
    // each (n >= R/m), repeated every step: the steps to a target differ
    // by at most one DEM step
    const label m = max(limitSteps, label(1));
    const label R = max(targetSteps, label(1));
    const label n = (R + m - 1)/m;
    return (R + n - 1)/n;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::gasTimeStep::nextTarget() const
{
    const scalar t = runTime_.value();
    scalar target = runTime_.endTime().value();
    if (adjustableWrite_ && writeInterval_ < GREAT)
    {
        // (the write just done counts as passed: 1e-6 of an interval)
        const scalar k =
            std::floor((t - writeStart_)/writeInterval_ + 1e-6) + 1;
        target = min(target, writeStart_ + k*writeInterval_);
    }
    return target;
}


void Foam::gasTimeStep::apply(const scalar dtLimit, const scalar courantStep)
{
    courantDeltaT_ = dtLimit;
    if (demStep_ <= 0)
    {
        // The gas alone: OpenFOAM's step, write times by Time::adjustDeltaT
        runTime_.setDeltaT(dtLimit);
        Info<< "deltaT = " << runTime_.deltaTValue() << endl;
        return;
    }
    label limitSteps =
        max(label(std::floor(dtLimit/demStep_*(1 + 1e-9))), label(1));
    // A growth the whole sub-steps round away (below 5 sub-steps 1.2 times
    // the step is less than one more): one sub-step more where the Courant
    // target allows it, or a step cut to a few sub-steps never grows again
    const label steps0 =
        label(std::round(runTime_.deltaTValue()/demStep_));
    if
    (
        dtLimit > runTime_.deltaTValue()*(1 + 1e-9)
     && limitSteps <= steps0
     && (steps0 + 1)*demStep_ <= courantStep*(1 + 1e-9)
    )
    {
        limitSteps = steps0 + 1;
    }
    label steps = limitSteps;
    const scalar toTarget = (nextTarget() - runTime_.value())/demStep_;
    const scalar targetSteps = std::round(toTarget);
    if (targetSteps >= 1 && mag(toTarget - targetSteps) < 1e-6*targetSteps)
    {
        steps = stepsTowards(limitSteps, label(targetSteps));
    }
    // (the limit itself when it is whole DEM steps: 1e-3 s stays the
    // controlDict's 1e-3, not 250 x 4e-6 with its last bit)
    scalar dt = steps*demStep_;
    if (steps == limitSteps && mag(dt - dtLimit) < 1e-9*dtLimit)
    {
        dt = dtLimit;
    }
    runTime_.setDeltaT(dt, false);
    Info<< "deltaT = " << runTime_.deltaTValue() << " (" << steps
        << " DEM sub-steps; Courant target " << maxCo_ << ": " << dtLimit
        << " s)" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gasTimeStep::setInitial(const scalar CoNum)
{
    if (!adjust_ || runTime_.timeIndex() != 0)
    {
        return;
    }
    scalar dt = min(runTime_.deltaTValue(), maxDeltaT_);
    if (CoNum > SMALL)
    {
        dt = min(dt, maxCo_*runTime_.deltaTValue()/CoNum);
    }
    apply(dt, dt);
}


void Foam::gasTimeStep::set(const scalar CoNum)
{
    if (!adjust_)
    {
        return;
    }
    const scalar maxDeltaTFact = maxCo_/(CoNum + SMALL);
    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1 + 0.1*maxDeltaTFact), 1.2);
    apply
    (
        min(deltaTFact*runTime_.deltaTValue(), maxDeltaT_),
        min(maxDeltaTFact*runTime_.deltaTValue(), maxDeltaT_)
    );
}


// ************************************************************************* //
