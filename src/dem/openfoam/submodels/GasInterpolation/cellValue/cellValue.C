/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "cellValue.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace gasInterpolations
{
    defineTypeNameAndDebug(cellValue, 0);
    addToRunTimeSelectionTable(gasInterpolation, cellValue, mesh);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gasInterpolations::cellValue::cellValue(const fvMesh& mesh)
:
    gasInterpolation(mesh),
    U_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::gasInterpolations::cellValue::prepare(const volVectorField& U)
{
    U_ = &U;
}


void Foam::gasInterpolations::cellValue::interpolate
(
    const std::size_t,
    const std::uint64_t* ids,
    const double*,
    const std::vector<std::uint32_t>& refreshed,
    const std::vector<label>& cellOfId
)
{
    if (gasVelocityOfId_.size() < cellOfId.size())
    {
        gasVelocityOfId_.resize(cellOfId.size(), Zero);
    }
    const volVectorField& U = *U_;
    for (const std::uint32_t i : refreshed)
    {
        const std::size_t id = std::size_t(ids[i]);
        gasVelocityOfId_[id] = U[cellOfId[id]];
    }
}


// ************************************************************************* //
