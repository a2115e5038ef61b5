// Body force per unit mass of the particles on the gas, -S/rho (void-free
// coupling: no volume fraction).  Gravity needs none: with one gas density it
// is balanced exactly by the hydrostatic pressure, p = p_rgh + g.(x - hRef),
// and p_rgh carries the dynamic part.
//
// The pressure equation takes the force as a face flux (the interpolated
// cell force, treated like the pressure gradient at the faces, so that a
// force held by a pressure gradient moves no gas and gives no checkerboard
// pressure); the momentum equation and the velocity correction take the
// cell force itself.  Reconstructing the cell force from the face flux
// instead (fvc::reconstruct) diverged on the O-grid bend within 50 gas
// steps of the base case (and likewise with gravity as a flux).
//
// coupling voidFraction: the same force per unit gas mass (S is per unit
// volume of the mixture, the equations are alphac-weighted per unit
// volume), with alphac of the particles at the end of the cloud step.
//
// dragSource semiImplicit: S = sum f/V = K u - sum(beta_i v_i)/V is linear
// in the gas velocity, K = sum(beta_i)/V, beta_i = f_i/|u - v_i|.  The
// cloud's exact drag impulse S is kept and only its change with the gas
// velocity over the step is implicit:
//     S_gas = S - K u^n + K u^(n+1)
// with -(S - K u^n)/rho explicit here and fvm::Sp(K/rho, U) in UEqn
// (u^n: the gas velocity the drag saw, the step start's; concurrentDEM: the
// start of the previous step, whose DEM step gave S and K).
// dragSource explicit: K only weights the Rhie-Chow flux's time-derivative
// correction (pEqn.H).
if (voidFraction)
{
    demCloudPtr->setVoidFraction(alphac);
    alphacf = fvc::interpolate(alphac);
    alphaPhi = alphacf*phi;
    mixtureInletFlux.apply
    (
        demCloudPtr->injectedVolume(), runTime.deltaTValue(), alphacf
    );
}
particleBodyForce = -particleMomentumSource/rhoGas;
if (demCloudPtr.valid())
{
    demCloudPtr->setDragCoefficient(particleDragCoefficient);
}
if (semiImplicitDrag)
{
    particleBodyForce += particleDragCoefficient*demCloudPtr->dragVelocity()/rhoGas;
}
phiBodyForces = fvc::flux(particleBodyForce);
