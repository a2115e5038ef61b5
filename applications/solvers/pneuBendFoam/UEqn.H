// Gas momentum.  The particles' body force enters as its cell value; the
// pressure equation takes it as a face flux (see bodyForceFlux.H).  The
// pressure gradient is the Gauss gradient, as in pimpleFoam (reconstructing
// snGrad(p) from the faces instead made k-epsilon on the O-grid pipe
// diverge).

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + turbulence->divDevReff(U)
 ==
    fvOptions(U)
);
if (semiImplicitDrag)
{
    tUEqn.ref() += fvm::Sp(particleDragCoefficient/rhoGas, U);
}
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
