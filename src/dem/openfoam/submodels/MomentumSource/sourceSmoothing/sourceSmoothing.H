/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::sourceSmoothing

Description
    Spreads the particles' momentum source over a physical length L,
    independent of the CFD mesh, by diffusion: the source booked into the
    cells (momentumSource) is smoothed as
        dphi/dtau = lap(phi),   tau from 0 to L^2,
    in n explicit conservative steps of L^2/n over the mesh's faces,
        phi_P += (L^2/n)/V_P sum_f |S_f|/|d_f| (phi_N - phi_P),
    with no flux through walls, inlets and outlets (the source stays in
    the pipe) and the coupled patches' neighbours (processor, cyclic)
    exchanged each step.  n is the smallest number of steps that keeps
    every cell's own weight >= 1/2,
        n = ceil(2 L^2 max_P sum_f (|S_f|/|d_f|)/V_P),
    so the weights are non-negative (a source keeps its sign) and no
    checkerboard survives; it is computed once (the mesh does not move)
    and is the same on every processor.
    A point source becomes a kernel of variance 2 L^2 per axis (standard
    deviation sqrt(2) L, full width at half maximum 3.3 L) on any mesh
    whose cells are not much larger than L: on a uniform grid the discrete
    kernel's variance is 2 L^2 exactly, whatever the spacing; the diffusion
    form of CFD-DEM's source smoothing (as CFDEMcoupling's constant
    diffusion smoothing; Capecelatro and Desjardins, J Comput Phys 238,
    2013, on filters of a few particle diameters).  Why: the drag source
    concentrated in the particle's own cell slows the gas that cell gives
    the particle by an amount that grows as the cell shrinks towards the
    particle's size (the particle feels its own wake), so the coupling
    depends on the mesh; spread over L it depends on L
    (tests/cases/coupled_sourceSmoothing.sh; its effect on base case A's
    mesh study: benchmarks/wallSurface).
    The smoothing conserves the source to round-off (every face's flux
    leaves one cell and enters the other) and is symmetric: the same
    operator on the drag coefficient K and, in the semi-implicit source's
    correction, on the change of the gas velocity, so the gas and the
    particles still exchange the same momentum to round-off
    (semiImplicitSource).  L = 0 leaves the source in its cells.

Usage
    In constant/cloudProperties:
    \verbatim
    sourceSmoothingLength   3e-3;   // L [m]; 0: off
    \endverbatim

    \table
        Property              | Description                  | Required | Default
        sourceSmoothingLength | L [m], 0 .. a quarter of the mesh's smallest extent | no | 0
    \endtable

SourceFiles
    sourceSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef sourceSmoothing_H
#define sourceSmoothing_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sourceSmoothing Declaration
\*---------------------------------------------------------------------------*/

class sourceSmoothing
{
    // Private Data

        const fvMesh& mesh_;

        //- Smoothing length L [m] (0: off)
        scalar length_;

        //- Number of diffusion steps n
        label nSteps_;

        //- Each internal face's weight (L^2/n) |S_f|/|d_f| [m^3]
        scalarField faceWeight_;

        //- The same on the coupled patches' faces (empty elsewhere)
        PtrList<scalarField> patchWeight_;

        //- Wall time spent smoothing so far [s] (the run profile's line)
        mutable scalar seconds_;


    // Private Member Functions

        template<class Type>
        void smoothField
        (
            GeometricField<Type, fvPatchField, volMesh>& field
        ) const;


public:

    // Constructors

        //- From the cloud dictionary (entry sourceSmoothingLength)
        sourceSmoothing(const fvMesh& mesh, const dictionary& cloudDict);


    // Member Functions

        bool active() const
        {
            return nSteps_ > 0;
        }

        scalar length() const
        {
            return length_;
        }

        label nSteps() const
        {
            return nSteps_;
        }

        //- Wall time of all smoothing so far [s]
        scalar seconds() const
        {
            return seconds_;
        }

        //- Smooths the internal field in place (and updates its boundary)
        void smooth(volScalarField& field) const;
        void smooth(volVectorField& field) const;

        //- The start-up report's line
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
