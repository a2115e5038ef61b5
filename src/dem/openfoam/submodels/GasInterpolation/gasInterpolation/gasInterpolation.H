/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::gasInterpolation

Description
    Base class of the gas velocity at the DEM particles: u, held by particle
    id, for the drag law of every sub-step.

    The gas field is the one of the start of the gas step (frozen over the
    DEM sub-steps of the step: the particles' drag relaxation time is long
    against the gas step); a particle's value is refreshed when the particle
    tracking has just located it (every interpolationInterval sub-steps, at
    the first and last sub-step of each gas step, and at once for a new
    particle) and held in between.  A model interpolates all particles in
    one call (one virtual call per sub-step, none per particle).

Usage
    In constant/cloudProperties:
    \verbatim
    interpolation         cellPoint;    // cell | cellPoint
    interpolationInterval 10;           // optional
    \endverbatim

    \table
        Property      | Description                            | Required | Default
        interpolation | cell (the cell value) or cellPoint     | yes |
        interpolationInterval | DEM sub-steps between cell location and gas velocity interpolation, >= 1 | no | 1
    \endtable

SourceFiles
    gasInterpolation.C
    gasInterpolationNew.C

\*---------------------------------------------------------------------------*/

#ifndef gasInterpolation_H
#define gasInterpolation_H

#include "volFields.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

#include <cstdint>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class gasInterpolation Declaration
\*---------------------------------------------------------------------------*/

class gasInterpolation
{
protected:

    // Protected Data

        const fvMesh& mesh_;

        //- Gas velocity at each particle at its last interpolation, by id
        std::vector<vector> gasVelocityOfId_;


public:

    //- Runtime type information
    TypeName("gasInterpolation");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            gasInterpolation,
            mesh,
            (
                const fvMesh& mesh
            ),
            (mesh)
        );


    // Constructors

        explicit gasInterpolation(const fvMesh& mesh);

        //- No copy
        gasInterpolation(const gasInterpolation&) = delete;
        void operator=(const gasInterpolation&) = delete;


    // Selectors

        //- The model of the entry interpolation of the cloud dictionary
        static autoPtr<gasInterpolation> New
        (
            const fvMesh& mesh,
            const dictionary& cloudDict
        );


    //- Destructor
    virtual ~gasInterpolation() = default;


    // Member Functions

        //- Before a DEM step, on the main thread: the gas velocity field
        //  it reads
        virtual void prepare(const volVectorField& U) = 0;

        //- After a DEM step, on the main thread
        virtual void clear()
        {}

        //- The gas velocity at the particles of the indices refreshed
        //  (ascending, below n; ids, positions x by 3) that the particle
        //  tracking has just located, in their cells (one pass over the
        //  list: nothing between refreshes)
        virtual void interpolate
        (
            const std::size_t n,
            const std::uint64_t* ids,
            const double* x,
            const std::vector<std::uint32_t>& refreshed,
            const std::vector<label>& cellOfId
        ) = 0;

        //- A particle arrived from another processor (decomposed run):
        //  whatever is kept of it here is stale
        virtual void forget(const std::size_t)
        {}

        //- Gas velocity at each particle at its last interpolation, by id
        const std::vector<vector>& gasVelocityOfId() const
        {
            return gasVelocityOfId_;
        }

        //- Lines of the run summary
        virtual void writeSummary() const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
