/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "cellPoint.H"
#include "demCloud.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace gasInterpolations
{
    defineTypeNameAndDebug(cellPoint, 0);
    addToRunTimeSelectionTable(gasInterpolation, cellPoint, mesh);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasInterpolations::cellPoint::cellPoint(const fvMesh& mesh)
:
    gasInterpolation(mesh),
    tetSearch_(mesh),
    tetSearches_(0),
    tetHintHits_(0),
    tetSearchChecks_(0),
    tetSearchMaxDifference_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gasInterpolations::cellPoint::prepare(const volVectorField& U)
{
    interpolator_.reset(new pointValueInterpolator(U));
}


void Foam::gasInterpolations::cellPoint::clear()
{
    interpolator_.reset();
}


void Foam::gasInterpolations::cellPoint::interpolate
(
    const std::size_t,
    const std::uint64_t* ids,
    const double* x,
    const std::vector<std::uint32_t>& refreshed,
    const std::vector<label>& cellOfId
)
{
    if (gasVelocityOfId_.size() < cellOfId.size())
    {
        gasVelocityOfId_.resize(cellOfId.size(), Zero);
    }
    if (tetOfId_.size() < cellOfId.size())
    {
        tetOfId_.resize(cellOfId.size(), -1);
    }
    // (the cloud's debug switch, DebugSwitches { demCloud 1; })
    const bool check = demCloud::debug;
    const volVectorField& cellValues = interpolator_->cellValues();
    const pointVectorField& pointValues = interpolator_->pointValues();
    for (const std::uint32_t i : refreshed)
    {
        // The particle's tetrahedron (its last one tried first) and the
        // weights of the cell and its three points
        const std::size_t id = std::size_t(ids[i]);
        const label celli = cellOfId[id];
        const point position(x[3*i], x[3*i + 1], x[3*i + 2]);
        barycentric weights;
        label& tetI = tetOfId_[id];
        const label hint = tetI;
        tetI = tetSearch_.find(position, celli, hint, weights);
        ++tetSearches_;
        tetHintHits_ += (tetI == hint);
        vector& Ug = gasVelocityOfId_[id];
        // interpolationCellPoint::interpolate(weights, tet), its expression
        // in its order, with the tetrahedron's points from the search
        const triFace& triIs = tetSearch_.facePoints(tetI);
        Ug =
            cellValues[tetSearch_.cell(tetI)]*weights[0]
          + pointValues[triIs[0]]*weights[1]
          + pointValues[triIs[1]]*weights[2]
          + pointValues[triIs[2]]*weights[3];
        if (check)
        {
            const vector UgFoam = interpolator_->interpolate(position, celli);
            tetSearchMaxDifference_ =
                max(tetSearchMaxDifference_, mag(Ug - UgFoam));
            ++tetSearchChecks_;
        }
    }
}


void Foam::gasInterpolations::cellPoint::writeSummary() const
{
    Info<< "    cellPoint interpolation: " << tetSearches_
        << " tetrahedron searches, "
        << 100*scalar(tetHintHits_)/max(scalar(tetSearches_), 1)
        << " % in the particle's last tetrahedron" << nl;
    if (demCloud::debug)
    {
        Info<< "    cellPoint tetrahedron search checked against"
            << " interpolationCellPoint: " << tetSearchChecks_
            << " interpolations, largest difference "
            << tetSearchMaxDifference_ << " m/s" << nl;
    }
}


// ************************************************************************* //
