/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::gasInterpolations::cellValue

Description
    The gas velocity at a particle is the value of the particle's cell
    (interpolation cell).

Usage
    In constant/cloudProperties:
    \verbatim
    interpolation   cell;
    \endverbatim

    \table
        Property      | Description                  | Required | Default
        interpolation | cell                         | yes |
    \endtable

SourceFiles
    cellValue.C

\*---------------------------------------------------------------------------*/

#ifndef gasInterpolations_cellValue_H
#define gasInterpolations_cellValue_H

#include "gasInterpolation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace gasInterpolations
{

/*---------------------------------------------------------------------------*\
                         Class cellValue Declaration
\*---------------------------------------------------------------------------*/

class cellValue
:
    public gasInterpolation
{
    // Private Data

        //- The gas velocity of the current DEM step
        const volVectorField* U_;


public:

    //- Runtime type information
    TypeName("cell");


    // Constructors

        explicit cellValue(const fvMesh& mesh);


    //- Destructor
    virtual ~cellValue() = default;


    // Member Functions

        virtual void prepare(const volVectorField& U);

        virtual void interpolate
        (
            const std::size_t n,
            const std::uint64_t* ids,
            const double* x,
            const std::vector<std::uint32_t>& refreshed,
            const std::vector<label>& cellOfId
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace gasInterpolations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
