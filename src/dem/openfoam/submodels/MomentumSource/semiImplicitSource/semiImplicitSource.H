/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::momentumSources::semiImplicitSource

Description
    The semi-implicit momentum source: the solver keeps S and treats its
    change with the gas velocity implicitly, S - K u^n + K u^(n+1), with
    K = sum(f/|u - v|)/V per cell [kg/m^3/s] at the last drag evaluation of
    the step and u^n the gas velocity the step's drag saw
    (demCloud::dragVelocity; pneuBendFoam's bodyForceFlux.H).  Linearised,
    it multiplies a cell's slip by 1 - N/(1 + N/s) per gas step: stable at
    any coupling number N, so no guard.

    Momentum exchange: the gas takes K (u^(n+1) - u^n) V dt_f per cell
    beyond the impulse S V dt_f the particles took in their DEM step.  The
    split linearises the particles' drag impulse about the gas velocity
    their drag saw, so the particles take the same linearised impulse:
    after the gas solve (correctParticles) each particle of the cell is
    owed f_i/|u - v_i| dt_f (u^(n+1) - u^n) of the cell (smoothed as K
    where the source is smoothed, sourceSmoothing), its share of K,
    and takes it as a momentum change before its next DEM step
    (applyCorrections).  The gas and the particles so exchange the same
    momentum to round-off every step (pneuBendFoam logs both).  Frozen
    particles take it unmoved; with concurrentDEM a particle that leaves
    during the DEM step beside the gas step has gone before its correction
    (logged as undelivered).

Usage
    In constant/cloudProperties:
    \verbatim
    dragSource      semiImplicit;
    \endverbatim

    \table
        Property   | Description                             | Required | Default
        dragSource | semiImplicit                            | yes |
    \endtable

SourceFiles
    semiImplicitSource.C

\*---------------------------------------------------------------------------*/

#ifndef momentumSources_semiImplicitSource_H
#define momentumSources_semiImplicitSource_H

#include "momentumSource.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace momentumSources
{

/*---------------------------------------------------------------------------*\
                     Class semiImplicitSource Declaration
\*---------------------------------------------------------------------------*/

class semiImplicitSource
:
    public momentumSource
{
public:

    //- Runtime type information
    TypeName("semiImplicit");


    // Constructors

        semiImplicitSource(const fvMesh& mesh, const dictionary& cloudDict);


    //- Destructor
    virtual ~semiImplicitSource() = default;


    // Member Functions

        virtual bool semiImplicit() const
        {
            return true;
        }

        //- The particles' share of K (u^(n+1) - u^n) (see Description)
        virtual vector correctParticles
        (
            const volVectorField& U,
            const bool twoWay
        );

        virtual void reportCouplingNumber
        (
            const scalar N1,
            const scalar diameter,
            const word& dictName
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace momentumSources
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
