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
