// Body forces per unit mass as face fluxes: gravity and the particles'
// momentum source, -S/rho (void-free coupling: no volume fraction).
phiBodyForces =
    (g & mesh.Sf())
  - fvc::flux(particleMomentumSource/rhoGas);
