/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "regimeReport.H"
#include "solidsFractionAverage.H"
#include "couplingModel.H"
#include "momentumSource.H"
#include "demCoreBridge.H"
#include "pneuBendDEM/DragLaw.hpp"

#include "volFields.H"
#include "surfaceFields.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::regimeReport::regimeReport
(
    const fvMesh& mesh,
    const word& cloudName,
    const scalar rhoGas,
    const scalar muGas
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    rhoGas_(rhoGas),
    muGas_(muGas)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::modelSelection::regime Foam::regimeReport::writeStart
(
    const scalar particleDensity,
    const pneuBend::coupling::InjectionData& injection,
    const label inletPatch,
    const scalar inletArea,
    const modelSelection& selection,
    const couplingModel& coupling,
    const momentumSource& source,
    const word& dictName
) const
{
    // The dimensionless numbers that decide the models, from the case
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const scalar gasVolumeFlow =
        -gSum
        (
            U.boundaryField()[inletPatch]
          & mesh_.Sf().boundaryField()[inletPatch]
        );
    const scalar gasVelocity = gasVolumeFlow/inletArea;
    if (injection.massFlowRate > 0 && !(gasVolumeFlow > 0))
    {
        FatalErrorInFunction
            << "The gas does not flow into the domain through the injection"
            << " patch '" << mesh_.boundaryMesh()[inletPatch].name()
            << "' of " << dictName << ": its volume flow is " << gasVolumeFlow
            << " m^3/s (" << U.objectPath() << ", patch "
            << mesh_.boundaryMesh()[inletPatch].name() << ", e.g. its"
            << " 'Uinlet'); with particles injected it must be > 0 (the"
            << " mass loading, solids over gas mass flow, is undefined)"
            << exit(FatalError);
    }
    const scalar pipeDiameter =
        std::sqrt(4*inletArea/constant::mathematical::pi);
    const scalar meanRadius =
        injection.sizeType == "fixed" ? injection.radius
      : injection.sizeType == "uniform"
      ? 0.5*(injection.minRadius + injection.maxRadius)
      : injection.meanRadius;
    const vector injectionVelocity
    (
        injection.velocity[0], injection.velocity[1], injection.velocity[2]
    );
    const scalar particleVelocity = max(mag(injectionVelocity), SMALL);
    const scalar d = 2*meanRadius;

    // Mass loading: solids over gas mass flow
    const scalar massLoading =
        injection.massFlowRate/max(rhoGas_*gasVolumeFlow, VSMALL);
    // Solids volume fraction of the injected stream, mdot/(rho_p v A)
    const scalar inletSolidsFraction =
        injection.massFlowRate/(particleDensity*particleVelocity*inletArea);
    // Particle response time with the Schiller-Naumann correction at the
    // injection slip, and the Stokes number tau_p U/D
    const scalar Re =
        rhoGas_*d*mag(gasVelocity*vector(1, 0, 0) - injectionVelocity)/muGas_;
    const scalar responseTime =
        particleDensity*d*d/(18*muGas_*(1 + 0.15*std::pow(Re, 0.687)));
    const scalar stokesNumber = responseTime*gasVelocity/pipeDiameter;

    Info<< "demCloud " << cloudName_ << " regime (from the case):" << nl
        << "    mass loading (solids/gas mass flow) " << massLoading << nl
        << "    solids volume fraction of the injected stream "
        << inletSolidsFraction << nl
        << "    particle response time " << responseTime
        << " s at the injection slip (Re = " << Re << "), Stokes number"
        << " tau_p U/D = " << stokesNumber << " (U = " << gasVelocity
        << " m/s, D = " << pipeDiameter << " m)" << nl;

    // Coupling number of one particle of the largest size at the injection
    // slip in the smallest cell (near the wall the rope puts single
    // particles into cells of barely their volume)
    if (coupling.twoWay() && injection.massFlowRate > 0)
    {
        const scalar R = injection.maxRadius;
        const scalar particleVolume =
            4.0/3.0*constant::mathematical::pi*R*R*R;
        const scalar smallestCell = gMin(mesh_.V());
        const scalar gasMass =
            rhoGas_*max
            (
                coupling.displacesGas()
              ? smallestCell - particleVolume : smallestCell,
                1e-3*smallestCell
            );
        const double u[3] = {gasVelocity, 0, 0};
        const double v[3] =
            {injection.velocity[0], injection.velocity[1], injection.velocity[2]};
        double force[3], beta = 0, slipRe = 0;
        pneuBend::dem::drag::dragForce
        (
            u, v, R, rhoGas_, muGas_, force, &slipRe, &beta
        );
        const scalar dtf = mesh_.time().deltaTValue();
        const scalar N1 =
            dtf*beta*pneuBend::dem::drag::dragStiffnessFactor(slipRe)
           *(1/gasMass + 1/(particleDensity*particleVolume));
        Info<< "    coupling number of one particle of d = " << 2*R
            << " m at the injection slip in the smallest cell (" << smallestCell
            << " m^3, " << smallestCell/particleVolume << " particle volumes): "
            << N1;
        source.reportCouplingNumber(N1, 2*R, dictName);
    }

    // Collisions per particle over its path (the mesh's extents)
    modelSelection::regime r;
    r.massLoading = massLoading;
    r.solidsFraction = inletSolidsFraction;
    r.meanDiameter = d;
    r.pathLength = cmptSum(mesh_.bounds().span());
    r.collisionNumber =
        selection.collisionNumber(inletSolidsFraction, r.pathLength, d);
    Info<< "    collision number (collisions per particle over its path)"
        << " 6 alpha c L/d = " << r.collisionNumber << " (L = "
        << r.pathLength << " m, c = " << selection.collisionRelativeSpeed()
        << ")" << endl;
    return r;
}


Foam::scalar Foam::regimeReport::writeState
(
    const scalarField& alphap,
    const scalarField& averaged
) const
{
    const label peakCell = findMax(alphap);
    const label averagedCell = findMax(averaged);
    const scalar mean = gSum(alphap*mesh_.V())/gSum(mesh_.V());
    if (Pstream::parRun())
    {
        // (decomposed: the peaks over the processors)
        const scalar peak =
            returnReduce(peakCell >= 0 ? alphap[peakCell] : 0, maxOp<scalar>());
        const scalar averagedPeak = returnReduce
        (
            averagedCell >= 0 ? averaged[averagedCell] : 0, maxOp<scalar>()
        );
        Info<< "demCloud " << cloudName_ << " regime: peak local solids"
            << " fraction " << peak << ", mean " << mean << "; over >= "
            << solidsFractionAverage::nParticleVolumes << " particle"
            << " volumes: peak " << averagedPeak << " (over the "
            << Pstream::nProcs() << " processors)" << endl;
        return averagedPeak;
    }
    Info<< "demCloud " << cloudName_ << " regime: peak local solids"
        << " fraction " << alphap[peakCell] << " (cell " << peakCell
        << ", volume " << mesh_.V()[peakCell] << " m^3), mean "
        << mean << "; over >= "
        << solidsFractionAverage::nParticleVolumes << " particle volumes:"
        << " peak " << averaged[averagedCell] << " (around cell "
        << averagedCell << ")" << endl;
    return averaged[averagedCell];
}


// ************************************************************************* //
