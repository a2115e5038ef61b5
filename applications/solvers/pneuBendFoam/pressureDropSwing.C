/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "pressureDropSwing.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Area averages of p over the patches with net inflow and with net outflow,
// the inflow's mean normal velocity; false without either
bool inflowOutflow
(
    const Foam::volScalarField& p,
    const Foam::surfaceScalarField& phi,
    Foam::scalar& pIn,
    Foam::scalar& pOut,
    Foam::scalar& Uin
)
{
    using namespace Foam;
    scalar inArea = 0, outArea = 0, inP = 0, outP = 0, inFlux = 0;
    forAll(phi.boundaryField(), patchi)
    {
        // (every processor the same patches: the coupled ones, processor
        // patches among them, differ from processor to processor; a patch
        // empty here is not empty elsewhere, and gSum is collective)
        const fvsPatchScalarField& phip = phi.boundaryField()[patchi];
        if (phip.coupled())
        {
            continue;
        }
        const scalar flux = gSum(phip);
        const scalarField& magSf = phip.patch().magSf();
        const scalar area = gSum(magSf);
        const scalar pA = gSum(p.boundaryField()[patchi]*magSf);
        // (walls carry no flux: 1e-12 of the patch's area x 1 m/s)
        if (flux < -1e-12*area)
        {
            inArea += area;
            inP += pA;
            inFlux -= flux;
        }
        else if (flux > 1e-12*area)
        {
            outArea += area;
            outP += pA;
        }
    }
    // (gSum: already over the processors)
    if (inArea <= 0 || outArea <= 0)
    {
        return false;
    }
    pIn = inP/inArea;
    pOut = outP/outArea;
    Uin = inFlux/inArea;
    return true;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pressureDropSwing::pressureDropSwing
(
    const dictionary& pimpleDict,
    const scalar rho,
    const surfaceScalarField& phi,
    const bool voidFraction
)
:
    dictName_(pimpleDict.name()),
    maxSwing_(pimpleDict.lookupOrDefault<scalar>("maxPressureDropSwing", 0.1)),
    window_(pimpleDict.lookupOrDefault<label>("pressureDropSwingWindow", 20)),
    rho_(rho),
    settledTime_(phi.time().value()),
    voidFraction_(voidFraction),
    beyond_(0)
{
    if (!(maxSwing_ > 0))
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Entry 'maxPressureDropSwing' in " << dictName_
            << " must be > 0 (default 0.1; a huge value switches the guard"
            << " off), found " << maxSwing_ << exit(FatalIOError);
    }
    if (window_ < 3)
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Entry 'pressureDropSwingWindow' in " << dictName_
            << " must be >= 3 gas steps (default 20), found " << window_
            << exit(FatalIOError);
    }
    // The flow-through time from the inflow the boundary condition sets
    // (the internal flux may still be at rest)
    const fvMesh& mesh = phi.mesh();
    scalar inflow = 0;
    forAll(phi.boundaryField(), patchi)
    {
        const fvsPatchScalarField& phip = phi.boundaryField()[patchi];
        if (!phip.coupled())
        {
            inflow -= min(gSum(phip), scalar(0));
        }
    }
    if (inflow > VSMALL)
    {
        settledTime_ += gSum(mesh.V())/inflow;
    }
    Info<< "Pressure-drop swing guard: step-to-step swing of dp over "
        << window_ << " gas steps above " << maxSwing_ << " of dp stops the"
        << " run, from t = " << settledTime_ << " s (one flow-through time"
        << " after the start)" << nl << endl;
}


// * * * * * * * * * * * * * * Static Member Functions  * * * * * * * * * * //

Foam::scalar Foam::pressureDropSwing::swing(const std::deque<scalar>& dp)
{
    scalar sum = 0;
    for (std::size_t i = 1; i + 1 < dp.size(); ++i)
    {
        sum += mag(dp[i] - 0.5*(dp[i - 1] + dp[i + 1]));
    }
    return dp.size() > 2 ? sum/(dp.size() - 2) : 0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pressureDropSwing::check
(
    const volScalarField& p_rgh,
    const surfaceScalarField& phi
)
{
    scalar pIn = 0, pOut = 0, Uin = 0;
    if (!inflowOutflow(p_rgh, phi, pIn, pOut, Uin))
    {
        dp_.clear();
        dynamicPressure_.clear();
        return;
    }
    dp_.push_back(rho_*(pIn - pOut));
    dynamicPressure_.push_back(0.5*rho_*sqr(Uin));
    if (label(dp_.size()) > window_)
    {
        dp_.pop_front();
        dynamicPressure_.pop_front();
    }
    const Time& runTime = phi.time();
    if (label(dp_.size()) < window_ || runTime.value() < settledTime_)
    {
        return;
    }
    scalar meanDp = 0, meanDynamic = 0, minDp = GREAT, maxDp = -GREAT;
    for (std::size_t i = 0; i < dp_.size(); ++i)
    {
        meanDp += mag(dp_[i])/dp_.size();
        meanDynamic += dynamicPressure_[i]/dp_.size();
        minDp = min(minDp, dp_[i]);
        maxDp = max(maxDp, dp_[i]);
    }
    const scalar s = swing(dp_);
    const scalar scale = max(meanDp, meanDynamic);
    // (beyond the limit at each of window_ steps in a row: an oscillation
    // that persists, not a transient that decays within a window)
    beyond_ = s > maxSwing_*scale ? beyond_ + 1 : 0;
    if (beyond_ >= window_)
    {
        const scalar dt = runTime.deltaTValue();
        const scalar CoNum = 0.5*gMax
        (
            fvc::surfaceSum(mag(phi))().primitiveField()
           /phi.mesh().V().field()
        )*dt;
        const scalar courantTarget = steadyCourantNumber;
        // The step of the Courant target where the run is above it; at or
        // below it the cause is not the Courant number alone: half the step
        const scalar safeDeltaT =
            CoNum > courantTarget ? dt*courantTarget/CoNum : 0.5*dt;
        FatalErrorInFunction
            << "The gas oscillates from step to step at t = "
            << runTime.timeName() << " s: over the last " << window_
            << " gas steps the piezometric pressure drop inlet-outlet swings"
            << " between " << minDp << " and " << maxDp << " Pa, a mean"
            << " step-to-step swing of " << s << " Pa = " << s/scale
            << " of the mean pressure drop (limit "
            << maxSwing_ << ", 'maxPressureDropSwing' in " << dictName_
            << ", past it at each of the last " << beyond_ << " steps; a"
            << " developed flow changes over many steps)." << nl;
        if (voidFraction_)
        {
            FatalError
                << "    coupling voidFraction: the gas fraction's rate"
                << " ddt(alphac) in the continuity equation is a volume source"
                << " the incompressible gas answers at once; the particles'"
                << " volume is spread over a kernel (the log's 'particle volume"
                << " spread over a kernel of radius') so that it changes"
                << " smoothly as they move, and a kernel spanning few cells"
                << " leaves it jumping (base case A at half its mesh density:"
                << " a mean swing of 11.6 Pa at 1.1 times the cells' reach,"
                << " 0.10 Pa at twice).  Raise 'kernelRadius' in the cloud's"
                << " voidFractionCoeffs, or use coupling voidFree (dilute"
                << " flow); a smaller gas step makes the source larger (the"
                << " maximum Courant number is " << CoNum << " at deltaT "
                << dt << " s; benchmarks/speedAccuracy/results/"
                << "voidFractionSwing.md)."
                << exit(FatalError);
        }
        FatalError
            << "    The maximum Courant number is " << CoNum << " at deltaT "
            << dt << " s.  Safe gas step: deltaT <= " << safeDeltaT
            << " s (";
        if (CoNum > courantTarget)
        {
            FatalError
                << "Courant number " << courantTarget << ", where base case A"
                << " at 16 m/s was steady; in system/controlDict"
                << " 'adjustTimeStep yes; maxCo " << courantTarget
                << ";' keeps it there";
        }
        else
        {
            FatalError
                << "half the step: the Courant number is already at most "
                << courantTarget << ", where base case A at 16 m/s was"
                << " steady; with 'adjustTimeStep yes' in system/controlDict"
                << " 'maxCo " << 0.5*CoNum << ";' (the bend study's"
                << " R/D 1 run without particle-particle contacts held at"
                << " maxCo 3: tutorials/pneumaticBend/study/studyRuns)";
        }
        FatalError
            << ")."
            << exit(FatalError);
    }
}


// ************************************************************************* //
