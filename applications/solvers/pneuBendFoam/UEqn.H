// Gas momentum.  The particles' body force enters as the cell
// reconstruction of its face flux, the same flux that the pressure equation
// balances, so that a force held by a pressure gradient moves no gas and
// gives no checkerboard pressure.  The pressure gradient itself is the
// Gauss gradient, as in pimpleFoam (reconstructing snGrad(p) instead made
// k-epsilon on the O-grid pipe diverge).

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
        particleBodyForce - fvc::grad(p_rgh)
    );

    fvOptions.correct(U);
}
