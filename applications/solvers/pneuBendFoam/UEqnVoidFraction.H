// Gas momentum, coupling voidFraction (alphac-weighted, per unit volume of
// the mixture and unit gas density):
//
//   ddt(alphac, U) + div(alphaPhi, U) - U (ddt(alphac) + div(alphaPhi))
//     - div(alphac nuEff (grad(U) + dev2(T(grad(U)))))
//   = -alphac grad(p_rgh) - S/rho
//
// The pressure gradient is weighted by alphac ("set II"/"model A" of Zhou
// et al. 2010, the form of most CFD-DEM codes); DPMFoam instead leaves grad(p)
// unweighted and gives the particles the pressure-gradient force.  With the
// drag alone in S (the particles here do not feel the pressure gradient,
// which is rho_g/rho_p ~ 1e-3 of gravity for the base particle) this form is
// the one the Di Felice correlation belongs to, and gravity is absorbed by
// p_rgh exactly: alphac (-grad(p) + g) = -alphac grad(p_rgh).
// Turbulence: the same incompressible model as the void-free solver; it does
// not see alphac (only the stress term is alphac-weighted).

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(alphac, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhi), U)
  - fvm::laplacian(alphac*turbulence->nuEff(), U)
  - fvc::div((alphac*turbulence->nuEff())*dev2(T(fvc::grad(U))))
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
        particleBodyForce - alphac*fvc::grad(p_rgh)
    );

    fvOptions.correct(U);
}
