// Gas momentum: the body forces (gravity, particle source) are reconstructed
// from their face fluxes, so that they balance the pressure gradient
// exactly where the pressure equation makes them do so.

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + turbulence->divDevReff(U)
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        fvc::reconstruct
        (
            phiBodyForces - fvc::snGrad(p)*mesh.magSf()
        )
    );

    fvOptions.correct(U);
}
