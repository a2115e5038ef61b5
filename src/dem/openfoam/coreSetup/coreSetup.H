/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Namespace
    Foam::coreSetup

Description
    Reads the DEM core's settings from constant/cloudProperties and gives
    the core its geometry from the mesh:
      - walls: the faces of the wall patches (default: every wall-type
        patch), fan-triangulated by the core. wallSurface chooses what the
        particles collide with: meshFaces (default) the mesh's own wall
        faces; bendGeometry the exact pipe of system/bendGeometryDict
        (cylinders, torus section, the mitre's cut: pneuBendDEM/
        BendPipeSurface.hpp; the mesh's wall points must lie within 1e-3 D
        of it); triSurface the triangles of an STL file (e.g. written by
        pneuBendMesh -stl), by default smoothed (smoothing phong: the facets'
        smooth interpolation from their vertex normals, sharp where facets
        meet at more than featureAngle: pneuBendDEM/SmoothedFacets.hpp), or
        flat (smoothing none). With either of the last two the wall faces
        still carry the wear: each contact counts on the face nearest its
        point.
      - outlets: plane of each outlet patch; a particle whose centre crosses
        it is removed and counted as exited.
      - injection: random points of the inlet patch faces, by mass
        (solidsMassFlux x patch area, or a mass flow rate).
      - manualInjection: a particle file (x y z vx vy vz wx wy wz radius
        per line, '#' comments; relative paths from the case), added at a
        fresh start (a restart's demState has them).
    Every entry is checked (dictionaryChecks.H).  At start-up the run stops
    if an open patch (not cyclic, empty, symmetry, ...) other than the
    injection patch is in neither 'outlets' nor 'wallPatches' (its particles
    would be lost: e.g. 'outlets' empty), 'wallPatches' names the inlet or
    an outlet, the
    injection velocity does not point into the domain, a particle is not
    smaller than the inlet, or the injected stream's solids fraction
    mdot/(rho_p v_n A) is above 0.3; it warns if the run injects no
    particle (one particle weighs more than the run's mass).  Every
    checkInterval gas steps (and at the end) the delivered mass is logged
    against the requested one; a shortfall past deliveryTolerance (and
    three particles) stops the run with the reason (placements refused:
    no room in the inlet region).

Usage
    In constant/cloudProperties:
    \verbatim
    skin            0.4e-3;
    multiRate       on;
    multiRateCoeffs { maxReach 2e-3; accelerationSafety 2; margin 1e-4; }
    contactModel
    {
        normalTangential    hertzMindlin;
        rolling             constantDirectionalTorque;
        particleParticle    on;
    }
    particle         { density 1123; shearModulus 1e7; poissonsRatio 0.3; }
    wall             { shearModulus 7.93e10; poissonsRatio 0.3; }
    particleParticle { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
    particleWall     { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
    injection
    {
        patch           inlet;
        solidsMassFlux  31.1;
        velocity        (7 0 0);
        seed            12345;
        sizeDistribution
        {
            type        uniform;
            minDiameter 2.3e-3;
            maxDiameter 3.3e-3;
        }
    }
    outlets         (outlet);
    wallPatches     (wall);
    wallSurface     meshFaces;    // or bendGeometry, triSurface
    triSurfaceCoeffs { file pipeWall.stl; normals outOfFluid; smoothing phong; featureAngle 30; }
    manualInjection "constant/bed.particles";
    \endverbatim

    \table
        Property         | Description                                 | Required | Default
        skin             | Verlet skin [m], (0, 0.1]                   | no  | 0.4e-3
        multiRate        | on: particles that cannot reach a particle, a wall or the injector within the gas step fly free over it (pneuBendDEM/FreeFlight.hpp) | no | off
        multiRateCoeffs/maxReach | largest reach of a free particle [m], (0, 0.1] | no | 2e-3
        multiRateCoeffs/accelerationSafety | factor on the drag acceleration in the reach, [1, 1000] | no | 2
        multiRateCoeffs/margin | added to every reach [m], [0, 0.1] | no | 1e-4
        contactModel/normalTangential | hertzMindlin                  | yes |
        contactModel/normalDamping | calibrated (net force clipped at zero, damping solved so the set e is delivered), clippedReference (the reference study's damping, net force clipped at zero: delivers more than the set e, 0.472 for 0.4), unclipped (the reference study's law as written: delivers e, the force may attract near separation) | no | calibrated
        contactModel/rolling | constantDirectionalTorque or none       | yes |
        contactModel/particleParticle | on, or off for collision-free tracking | no | on
        particle/density | [kg/m^3], (0, 3e4] (osmium: 22590)           | yes |
        particle/shearModulus, wall/shearModulus | [Pa], > 0           | yes |
        particle/poissonsRatio, wall/poissonsRatio | (-1, 0.5), open at both ends | yes |
        particleParticle, particleWall/restitution | (0, 1]            | yes |
        particleParticle, particleWall/slidingFriction | >= 0          | yes |
        particleParticle, particleWall/rollingFriction | >= 0          | yes |
        injection/patch  | the inlet patch                             | yes |
        injection/solidsMassFlux | [kg/m^2/s] over the patch, >= 0 (or massFlowRate) | one of the two |
        injection/massFlowRate | [kg/s], >= 0                          | one of the two |
        injection/velocity | [m/s]                                     | yes |
        injection/seed   | random seed, >= 0                           | no  | 12345
        injection/deliveryTolerance | shortfall of the delivered against the requested mass that stops the run, (0, 1] | no | 0.02
        injection/sizeDistribution/type | fixed (diameter), uniform (minDiameter maxDiameter), truncatedNormal (meanDiameter standardDeviation minDiameter maxDiameter) [m] | yes |
        outlets          | outlet patches                              | no  | (outlet)
        wallPatches      | wall patches                                | no  | every wall patch
        wallSurface      | the particles' wall: meshFaces, bendGeometry (exact pipe of system/bendGeometryDict) or triSurface | no | meshFaces
        triSurfaceCoeffs/file | STL file (ASCII or binary), relative to constant/triSurface | with triSurface |
        triSurfaceCoeffs/normals | outOfFluid (the fluid is the STL's solid) or intoFluid | no | outOfFluid
        triSurfaceCoeffs/smoothing | phong (the facets' smooth interpolation) or none (the flat facets) | no | phong
        triSurfaceCoeffs/featureAngle | facets whose normals differ by more are not smoothed across their edge [deg], (0, 90] | no | 30
        manualInjection  | particle file                               | no  |
    \endtable

SourceFiles
    coreSetup.C
    coreSetupWallSurface.C (addWallSurface)

\*---------------------------------------------------------------------------*/

#ifndef coreSetup_H
#define coreSetup_H

#include "fvMesh.H"
#include "demCoreBridge.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace coreSetup
{

//- The largest solids volume fraction of the injected stream,
//  mdot/(rho_p v_n A): 0.3
extern const scalar maxInletSolidsFraction;

//- The largest particle density [kg/m^3]: 3e4 (osmium: 22590)
extern const scalar maxParticleDensity;

//- The core's materials and models (gravity g)
pneuBend::coupling::CoreSettings readSettings
(
    const dictionary& cloudDict,
    const vector& g
);

//- The wall patches: wallPatches, or every wall-type patch
labelList wallPatches(const fvMesh& mesh, const dictionary& cloudDict);

//- The outlet patches' names: outlets, or (outlet)
wordList outletNames(const dictionary& cloudDict);

//- The injection from the subdictionary injection; its patch and area,
//  and the start time in core time (startTime - timeOffset, >= 0)
pneuBend::coupling::InjectionData readInjection
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const scalar startTime,
    const scalar timeOffset,
    label& inletPatch,
    scalar& inletArea
);

//- The contact wall of wallSurface (meshFaces, bendGeometry, triSurface),
//  after the wall faces were added; returns the choice
word addWallSurface
(
    pneuBend::coupling::DEMCore& core,
    const fvMesh& mesh,
    const dictionary& cloudDict
);

//- Gives the core its walls (addWallSurface), outlets and injector; in a
//  decomposed run every processor's faces of them (the same wall, outlets
//  and injector on every processor), with wallFaceCounts[k][p] the faces
//  of wall patch k from processor p
void addGeometry
(
    pneuBend::coupling::DEMCore& core,
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const labelList& wallPatches,
    const wordList& outletNames,
    const label inletPatch,
    const pneuBend::coupling::InjectionData& injection,
    List<labelList>& wallFaceCounts
);

//- Start-up checks of the patches and the injection: every open patch
//  (not cyclic, empty, symmetry, ...) a wall, an outlet or the injection
//  patch; walls, outlets and the inlet distinct; with particles injected,
//  the velocity into the domain,
//  particles smaller than the inlet, the injected stream's solids fraction
//  <= maxInletSolidsFraction (stops); fewer than one particle over the run
//  (a Warning)
void checkInjection
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const labelList& wallPatches,
    const wordList& outletNames,
    const label inletPatch,
    const scalar inletArea,
    const pneuBend::coupling::InjectionData& injection,
    const scalar particleDensity,
    const scalar injectionStartTime
);

//- The delivered against the requested mass (logged); stops if the
//  shortfall is past deliveryTolerance of the requested mass (and three
//  particles); final: a Warning for any shortfall of more than three
//  particles
void checkDelivery
(
    const pneuBend::coupling::DEMCore& core,
    const dictionary& cloudDict,
    const word& cloudName,
    const bool final
);

//- manualInjection's particles, at a fresh start
void addManualInjection
(
    pneuBend::coupling::DEMCore& core,
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const word& cloudName,
    const bool restart
);

} // End namespace coreSetup
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
