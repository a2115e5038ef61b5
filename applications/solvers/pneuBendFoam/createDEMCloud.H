// The DEM particle cloud (if constant/cloudProperties exists): reads the
// dictionary, builds the DEM walls, outlets and injector from the mesh and
// restarts from <startTime>/uniform/demState if present.  Drag uses the
// molecular viscosity mu = rho*nu (uniform for a Newtonian gas).
autoPtr<demCloud> demCloudPtr;
if (demCloud::present(mesh))
{
    const scalar muGas =
        rhoGas.value()*gAverage(laminarTransport.nu()().primitiveField());
    demCloudPtr.reset(new demCloud(U, rhoGas.value(), muGas, g.value()));
    // A smoothed source is written (particleDragImpulse holds the impulse
    // booked in the particles' cells, particleMomentumSource what the gas
    // takes)
    if (demCloudPtr->sourceSmoothed())
    {
        particleMomentumSource.writeOpt() = IOobject::AUTO_WRITE;
    }
}
else
{
    Info<< "No constant/" << demCloud::dictName
        << ": single-phase gas (particleMomentumSource = 0)" << nl << endl;
}
