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
particleBodyForce = -particleMomentumSource/rhoGas;
phiBodyForces = fvc::flux(particleBodyForce);
