/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::couplingModels::voidFraction

Description
    Two-way coupling with the gas displaced by the particles: as voidFree,
    and the particle volume fraction alpha_p of each cell (the volume of
    every particle assigned to the cell of its centre, capped at
    maxParticleFraction = 0.65 with a Warning) gives the gas fraction
    alphac = 1 - alpha_p (demCloud::setVoidFraction; the solver solves the
    alphac-weighted equations and writes alphac).  alphac is updated after
    every DEM step and at start-up; the drag of a DEM step sees alphac of
    its start.  The default drag law is diFelice.

    Limitation (open): the fraction changes in steps, not continuously:
    particle volume appears at injection and vanishes at outlet removal
    within one gas step, and the centre's cell jumps by up to the cap when
    a particle of about one cell volume changes cells.  The continuity
    equation's ddt(alphac) turns each step into a volume source, and in
    base case A's bend the pressure drop swings by kPa from step to step
    (benchmarks/speedAccuracy/results/voidFractionSwing.md); the
    pressure-drop swing guard stops such a run with that cause.  Valid
    where the cells hold many particle volumes and the injection is far
    from the region of interest.

Usage
    In constant/cloudProperties:
    \verbatim
    coupling        voidFraction;
    \endverbatim

    \table
        Property | Description                              | Required | Default
        coupling | voidFraction                             | yes |
    \endtable

SourceFiles
    voidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef couplingModels_voidFraction_H
#define couplingModels_voidFraction_H

#include "couplingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingModels
{

/*---------------------------------------------------------------------------*\
                        Class voidFraction Declaration
\*---------------------------------------------------------------------------*/

class voidFraction
:
    public couplingModel
{
    // Private Data

        //- Gas steps with a capped particle volume fraction
        label cappedSteps_;


public:

    //- Runtime type information
    TypeName("voidFraction");

    //- Cap of the particle volume fraction of a cell
    static const scalar maxParticleFraction;


    // Constructors

        voidFraction(const fvMesh& mesh, const dictionary& cloudDict);


    //- Destructor
    virtual ~voidFraction() = default;


    // Member Functions

        virtual bool twoWay() const
        {
            return true;
        }

        virtual bool displacesGas() const
        {
            return true;
        }

        virtual word defaultDragModel() const
        {
            return "diFelice";
        }

        virtual void updateVoidFraction
        (
            particleTracking& tracking,
            const pneuBend::coupling::DEMCore& core
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
