Info<< "Reading field p_rgh (kinematic pressure less the hydrostatic head)\n"
    << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p_rgh, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p_rgh.name());

singlePhaseTransportModel laminarTransport(U, phi);

// Gas density [kg/m^3]: converts the particles' force density to the
// kinematic source and the kinematic pressure to pascals.
const dimensionedScalar rhoGas("rho", dimDensity, laminarTransport);
if (rhoGas.value() <= 0)
{
    FatalIOErrorInFunction(laminarTransport)
        << "Entry 'rho' in " << laminarTransport.objectPath()
        << " must be > 0 (kg/m^3), found " << rhoGas.value()
        << exit(FatalIOError);
}
caseChecks::viscosity
(
    gMin(laminarTransport.nu()().primitiveField()),
    laminarTransport.objectPath()
);
Info<< "Gas density rho = " << rhoGas.value() << " kg/m^3, dynamic viscosity"
    << " mu = rho*nu = "
    << rhoGas.value()*gMax(laminarTransport.nu()().primitiveField())
    << " Pa s" << nl << endl;

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"

// Kinematic pressure with the hydrostatic head, p = p_rgh + g.(x - hRef)
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    p_rgh + gh
);

// Momentum source of the particles on the gas per unit volume [N/m^3]
// (S in the equations above; zero without a cloud)
volVectorField particleMomentumSource
(
    IOobject
    (
        "particleMomentumSource",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    ),
    mesh,
    dimensionedVector(dimForce/dimVolume, Zero)
);

// The particles' body force per unit mass on the gas, -S/rho [m/s^2], and
// its face flux for the pressure equation (both updated each time step in
// bodyForceFlux.H)
volVectorField particleBodyForce
(
    IOobject
    (
        "particleBodyForce",
        runTime.timeName(),
        mesh
    ),
    -particleMomentumSource/rhoGas
);

surfaceScalarField phiBodyForces
(
    IOobject
    (
        "phiBodyForces",
        runTime.timeName(),
        mesh
    ),
    fvc::flux(particleBodyForce)
);

#include "createMRF.H"
#include "createFvOptions.H"

#include "createDEMCloud.H"

// Coupling options of the cloud (constant/cloudProperties)
const bool voidFraction =
    demCloudPtr.valid()
 && demCloudPtr->coupling() == demCloud::couplingType::voidFraction;
const bool semiImplicitDrag =
    demCloudPtr.valid() && demCloudPtr->semiImplicit();
Info<< "Gas equations: "
    << (voidFraction ? "with the gas volume fraction alphac" : "void-free")
    << ", particle drag source "
    << (semiImplicitDrag ? "semi-implicit" : "explicit") << nl << endl;

// Gas volume fraction alphac = 1 - alpha_p (coupling voidFraction, set by
// the cloud each gas step and written; 1 and unused otherwise)
volScalarField alphac
(
    IOobject
    (
        "alphac",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        voidFraction ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
if (voidFraction)
{
    demCloudPtr->setVoidFraction(alphac);
}
alphac.oldTime();
surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));
// coupling voidFraction: the inlet fixes the mixture's volume flux
mixtureInlet mixtureInletFlux(U, voidFraction ? demCloudPtr->inletPatch() : -1);
// The gas volume flux alphacf*phi; a void-free gas's is phi itself
autoPtr<surfaceScalarField> alphaPhiPtr;
if (voidFraction)
{
    alphaPhiPtr.reset(new surfaceScalarField("alphaPhi", alphacf*phi));
}

// Drag coefficient of the particles per unit volume, K = sum(f/|u - v|)/V
// [kg/m^3/s] of a two-way coupling (zero otherwise): the implicit part of
// dragSource semiImplicit; with dragSource explicit the weight of the
// Rhie-Chow flux's time-derivative correction only (pEqn.H)
volScalarField particleDragCoefficient
(
    IOobject
    (
        "particleDragCoefficient",
        runTime.timeName(),
        mesh
    ),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero)
);
