// Body force per unit mass of the particles on the gas as a face flux,
// -S/rho (void-free coupling: no volume fraction).  Gravity needs no flux:
// with one gas density it is balanced exactly by the hydrostatic pressure,
// p = p_rgh + g.(x - hRef), and p_rgh carries the dynamic part.
phiBodyForces = -fvc::flux(particleMomentumSource/rhoGas);
particleBodyForce = fvc::reconstruct(phiBodyForces);
