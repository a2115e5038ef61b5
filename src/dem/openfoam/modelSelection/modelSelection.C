/*---------------------------------------------------------------------------*\
  pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "modelSelection.H"
#include "dictionaryChecks.H"

#include <cmath>

using namespace Foam::dictionaryChecks;

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::modelSelection::modelSelection(const dictionary& cloudDict)
:
    automatic_
    (
        cloudDict.found("modelSelection")
     && readChoice
        (
            cloudDict, "modelSelection", wordList({"manual", "auto"})
        ) == "auto"
    ),
    oneWayMassLoading_(0.01),
    voidFractionSolidsFraction_(0.01),
    particleContactCollisions_(0.1),
    collisionRelativeSpeed_(0.3),
    multiRateSolidsFraction_(0.01),
    stepsPerContact_(30),
    rayleighFraction_(0.1)
{
    if (!cloudDict.found("modelSelectionCoeffs"))
    {
        return;
    }
    const dictionary& d = cloudDict.subDict("modelSelectionCoeffs");
    checkKeywords
    (
        d,
        wordList
        ({
            "oneWayMassLoading", "voidFractionSolidsFraction",
            "particleContactCollisions", "collisionRelativeSpeed",
            "multiRateSolidsFraction", "stepsPerContact", "rayleighFraction"
        })
    );
    auto optional = [&d](const word& key, scalar& value, scalar lo, scalar hi)
    {
        if (d.found(key))
        {
            value = readScalarInRange(d, key, lo, hi, true);
        }
    };
    optional("oneWayMassLoading", oneWayMassLoading_, 0, GREAT);
    optional("voidFractionSolidsFraction", voidFractionSolidsFraction_, 0, 1);
    optional("particleContactCollisions", particleContactCollisions_, 0, GREAT);
    optional("collisionRelativeSpeed", collisionRelativeSpeed_, 0, 10);
    optional("multiRateSolidsFraction", multiRateSolidsFraction_, 0, 1);
    optional("stepsPerContact", stepsPerContact_, 10, 1e4);
    optional("rayleighFraction", rayleighFraction_, 1e-3, 0.3);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::modelSelection::collisionNumber
(
    const scalar solidsFraction,
    const scalar pathLength,
    const scalar meanDiameter
) const
{
    // n pi d^2 (c v) (L/v) with n = alpha/(pi d^3/6)
    return 6*solidsFraction*collisionRelativeSpeed_*pathLength/meanDiameter;
}


void Foam::modelSelection::select
(
    const regime& r,
    word& coupling,
    bool& particleParticle,
    bool& multiRate
) const
{
    Info<< "modelSelection auto (thresholds: modelSelectionCoeffs):" << nl;

    if (coupling != "none")
    {
        word choice("voidFree");
        OStringStream reason;
        if (r.massLoading < oneWayMassLoading_)
        {
            choice = "oneWay";
            reason
                << "mass loading " << r.massLoading << " < oneWayMassLoading "
                << oneWayMassLoading_ << ": the particles cannot change the gas";
        }
        else if (r.solidsFraction > voidFractionSolidsFraction_)
        {
            choice = "voidFraction";
            reason
                << "injected solids fraction " << r.solidsFraction
                << " > voidFractionSolidsFraction "
                << voidFractionSolidsFraction_
                << ": the gas the particles displace matters";
        }
        else
        {
            reason
                << "mass loading " << r.massLoading << " >= oneWayMassLoading "
                << oneWayMassLoading_ << " (two-way) and injected solids"
                << " fraction " << r.solidsFraction
                << " <= voidFractionSolidsFraction "
                << voidFractionSolidsFraction_ << " (void-free)";
        }
        Info<< "    coupling " << choice << " (case: " << coupling << "): "
            << reason.str().c_str() << nl;
        coupling = choice;
    }

    const bool contacts = r.collisionNumber >= particleContactCollisions_;
    Info<< "    particleParticle " << (contacts ? "on" : "off") << " (case: "
        << (particleParticle ? "on" : "off") << "): "
        << r.collisionNumber << " collisions per particle over its "
        << r.pathLength << " m path (6 alpha c L/d, c = "
        << collisionRelativeSpeed_ << ", d = " << r.meanDiameter << " m) "
        << (contacts ? ">=" : "<") << " particleContactCollisions "
        << particleContactCollisions_ << nl;
    particleParticle = contacts;

    const bool freeFlight = r.solidsFraction < multiRateSolidsFraction_;
    Info<< "    multiRate " << (freeFlight ? "on" : "off") << " (case: "
        << (multiRate ? "on" : "off") << "): injected solids fraction "
        << r.solidsFraction << (freeFlight ? " <" : " >=")
        << " multiRateSolidsFraction " << multiRateSolidsFraction_
        << (freeFlight ? ": most particles fly free over a gas step" : "")
        << endl;
    multiRate = freeFlight;
}


Foam::scalar Foam::modelSelection::selectTimeStep
(
    const scalar deltaT,
    const scalar contactTime,
    const scalar rayleighTime,
    const scalar maxImpactSpeed
) const
{
    const scalar limit =
        min(contactTime/stepsPerContact_, rayleighFraction_*rayleighTime);
    const label subSteps = max(label(std::ceil(deltaT/limit - 1e-9)), 1);
    const scalar timeStep = deltaT/subSteps;
    Info<< "    timeStep " << timeStep << " s = deltaT/" << subSteps
        << ": the largest step dividing deltaT " << deltaT << " s with >= "
        << stepsPerContact_ << " sub-steps per Hertz contact at "
        << maxImpactSpeed << " m/s (" << contactTime << " s) and <= "
        << rayleighFraction_ << " of the Rayleigh time (" << rayleighTime
        << " s)" << endl;
    return timeStep;
}


// ************************************************************************* //
