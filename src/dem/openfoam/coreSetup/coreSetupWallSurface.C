/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

// coreSetup::addWallSurface: the DEM's contact wall of cloudProperties'
// wallSurface (meshFaces, bendGeometry, triSurface with its triSurfaceCoeffs)

#include "coreSetup.H"
#include "bendGeometry.H"
#include "dictionaryChecks.H"

#include "OSspecific.H"

using namespace Foam;
using namespace Foam::dictionaryChecks;

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::word Foam::coreSetup::addWallSurface
(
    pneuBend::coupling::DEMCore& core,
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const word kind =
        dict.found("wallSurface")
      ? readChoice
        (
            dict, "wallSurface",
            wordList({"meshFaces", "bendGeometry", "triSurface"})
        )
      : word("meshFaces");
    if (kind == "bendGeometry")
    {
        const bendGeometry geom(mesh);
        const double deviation =
            core.useBendPipeSurface(geom.r, geom.R, geom.Lh, geom.Lv);
        if (deviation > 1e-3*geom.D)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'wallSurface' in " << dict.name()
                << " = bendGeometry: the wall patches' points lie up to "
                << deviation << " m from the pipe of " << geom.source
                << " (allowed: 1e-3 D = " << 1e-3*geom.D << " m); the mesh"
                << " is not that dictionary's pipe (run pneuBendMesh, or use"
                << " wallSurface meshFaces or triSurface)" << exit(FatalIOError);
        }
        Info<< "DEM wall: the exact bend pipe of " << geom.source << " (D "
            << geom.D << " m, R " << geom.R << " m"
            << (geom.mitre ? ", mitre" : "") << "); the mesh wall faces"
            << " (up to " << deviation << " m from it) carry the wear" << endl;
    }
    else if (kind == "triSurface")
    {
        const dictionary& coeffs = dict.subDict("triSurfaceCoeffs");
        checkKeywords
        (
            coeffs, wordList({"file", "normals", "smoothing", "featureAngle"})
        );
        fileName file(coeffs.get<fileName>("file"));
        file.expand();
        if (!file.isAbsolute())
        {
            // (the case's constant/, also when run in parallel)
            file =
                mesh.time().globalPath()/mesh.time().constant()/"triSurface"
               /file;
        }
        if (!isFile(file))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'file' in " << coeffs.name() << ": no file " << file
                << " (an STL file, ASCII or binary; relative paths from"
                << " constant/triSurface)" << exit(FatalIOError);
        }
        const bool outOfFluid =
            !coeffs.found("normals")
         || readChoice
            (
                coeffs, "normals", wordList({"outOfFluid", "intoFluid"})
            ) == "outOfFluid";
        // (phong: the facets' smooth interpolation, SmoothedFacets.hpp; the
        // feature angle keeps sharper edges sharp)
        const bool smooth =
            !coeffs.found("smoothing")
         || readChoice
            (
                coeffs, "smoothing", wordList({"phong", "none"})
            ) == "phong";
        const scalar featureAngle =
            coeffs.found("featureAngle")
          ? readScalarInRange(coeffs, "featureAngle", 0, 90)
          : 30.0;
        const std::size_t triangles =
            core.useTriangulatedSurface
            (
                file, outOfFluid, smooth ? featureAngle : 0.0
            );
        Info<< "DEM wall: " << triangles << " triangles of " << file;
        if (smooth)
        {
            const auto report = core.smoothedSurfaceReport();
            Info<< ", smoothed (phong, feature angle " << featureAngle
                << " deg: " << report.vertices << " vertices, "
                << report.featureEdges << " feature edges, "
                << report.openEdges << " open edges, "
                << report.nonManifoldEdges << " non-manifold edges; the"
                << " surface up to " << report.maxHeight
                << " m from the facets)";
        }
        else
        {
            Info<< ", flat facets";
        }
        Info<< "; the mesh wall faces carry the wear" << endl;
    }
    else
    {
        Info<< "DEM wall: the mesh wall faces" << endl;
    }
    return kind;
}


// ************************************************************************* //
