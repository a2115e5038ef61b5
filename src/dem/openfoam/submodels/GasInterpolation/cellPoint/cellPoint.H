/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::gasInterpolations::cellPoint

Description
    The gas velocity at a particle interpolated linearly in the tetrahedra
    of the particle's cell from the cell and point values
    (interpolationCellPoint's weights), with the particle's tetrahedron
    found by cellPointTetSearch (its tetrahedron of the last interpolation
    tried first).

    Debug switch demCloud 1 (DebugSwitches { demCloud 1; }): every
    interpolation is compared with interpolationCellPoint's own
    tetrahedron search; the run summary gives the largest difference.

Usage
    In constant/cloudProperties:
    \verbatim
    interpolation   cellPoint;
    \endverbatim

    \table
        Property      | Description                  | Required | Default
        interpolation | cellPoint                    | yes |
    \endtable

SourceFiles
    cellPoint.C

\*---------------------------------------------------------------------------*/

#ifndef gasInterpolations_cellPoint_H
#define gasInterpolations_cellPoint_H

#include "gasInterpolation.H"
#include "interpolationCellPoint.H"
#include "cellPointTetSearch.H"
#include "pointFields.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace gasInterpolations
{

/*---------------------------------------------------------------------------*\
                         Class cellPoint Declaration
\*---------------------------------------------------------------------------*/

class cellPoint
:
    public gasInterpolation
{
    // Private Classes

        //- interpolationCellPoint with its point values readable, so that
        //  an interpolation takes the tetrahedron's points from the search's
        //  stored record instead of recomputing them from the face
        class pointValueInterpolator
        :
            public interpolationCellPoint<vector>
        {
        public:

            using interpolationCellPoint<vector>::interpolationCellPoint;

            //- The cell values
            const volVectorField& cellValues() const
            {
                return this->psi_;
            }

            //- The point values (volPointInterpolation of the cell values)
            const pointVectorField& pointValues() const
            {
                return psip_;
            }
        };


    // Private Data

        //- The cells' tetrahedra
        cellPointTetSearch tetSearch_;

        //- The interpolator of the current DEM step's gas velocity
        std::unique_ptr<pointValueInterpolator> interpolator_;

        //- Tetrahedron of each particle at its last interpolation, by id
        //  (-1: none)
        std::vector<label> tetOfId_;

        std::uint64_t tetSearches_;
        std::uint64_t tetHintHits_;

        //- Debug: interpolations compared with interpolationCellPoint's
        //  own search, and the largest difference [m/s]
        label tetSearchChecks_;
        scalar tetSearchMaxDifference_;


public:

    //- Runtime type information
    TypeName("cellPoint");


    // Constructors

        explicit cellPoint(const fvMesh& mesh);


    //- Destructor
    virtual ~cellPoint() = default;


    // Member Functions

        //- Builds the interpolator (it registers its point field: on the
        //  main thread)
        virtual void prepare(const volVectorField& U);

        virtual void clear();

        virtual void interpolate
        (
            const std::size_t n,
            const std::uint64_t* ids,
            const double* x,
            const std::vector<std::uint32_t>& refreshed,
            const std::vector<label>& cellOfId
        );

        virtual void writeSummary() const;

        //- Its last tetrahedron is of another processor's mesh
        virtual void forget(const std::size_t id)
        {
            if (id < tetOfId_.size())
            {
                tetOfId_[id] = -1;
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace gasInterpolations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
