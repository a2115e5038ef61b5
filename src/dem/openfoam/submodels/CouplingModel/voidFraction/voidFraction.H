/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::couplingModels::voidFraction

Description
    Two-way coupling with the gas displaced by the particles: as voidFree,
    and the particle volume fraction alpha_p of each cell gives the gas
    fraction alphac = 1 - alpha_p (demCloud::setVoidFraction; the solver
    solves the alphac-weighted equations and writes alphac).  alphac is
    updated after every DEM step and at start-up; the drag of a DEM step
    sees alphac of its start.  The default drag law is diFelice.

    The fraction is continuous in the particles' positions: each particle's
    volume V_p is spread over the cells whose centres lie within the kernel
    radius R of its centre, cell c taking V_p w_c / sum(w), with
    w = (1 - |x_c - x_p|^2/R^2)^2 (a weight that falls to zero at R, so that
    no cell's share jumps when a centre changes cells; the cells are found
    through the mesh's cell neighbours from the particle's cell, so the
    volume stays in the gas domain, by the walls as in the pipe, and on the
    particle's processor in a decomposed run).  R is the larger of the
    kernelRadius entry (default twice the largest injectable diameter) and
    twice the largest distance from a cell centre to its points (every
    particle then has cells' centres well within R, and sum(w) does not
    come near zero; base case A at half its mesh density, particles from
    t = 0, mean step-to-step swing of the pressure drop over 0.11-0.13 s
    against 0.017 Pa void-free: 11.6 Pa at 1.1 times that distance, 0.92
    at 1.35, 0.25 at 1.6, 0.10 at 2).  The fraction is capped at
    maxParticleFraction = 0.65 with a Warning.

    A particle enters as a sphere crossing the inlet plane at its speed: a
    new particle (an id above the largest of the previous update, or any
    before the first particle) counts
    with the fraction s^2 (3 - 2 s) of its volume (the cap past a plane at
    the depth 2 r s), s = age/(2 r/|v|) up to 1 (2 r/|v| at most 10 gas
    steps: a particle at rest enters within those), its age counted from half
    the gas step in which it first appeared; the volume that entered since
    the previous update is injectedVolume(), and the solver takes it out of
    the gas inflow (a mixture volume flux fixed at the inlet, pneuBendFoam's
    mixtureInlet.H), so that the particles entering neither push the
    incompressible gas column nor appear at once beside the inlet.  (A
    restart counts the particles still entering as entered: their volume
    then appears within one gas step, once.)

    Why (benchmarks/speedAccuracy/results/voidFractionSwing.md): the
    continuity equation's ddt(alphac) turns every change of alphac within a
    gas step into a volume source.  With each particle's volume in the cell
    of its centre the fraction jumped by up to the cap when a particle of
    about one cell volume changed cells, and the injected volume pushed the
    2 m gas column every injection step: in base case A's bend the pressure
    drop swung by kPa from step to step.

Usage
    In constant/cloudProperties:
    \verbatim
    coupling        voidFraction;
    voidFractionCoeffs              // optional
    {
        distribution    kernel;     // kernel | centre
        kernelRadius    6.6e-3;     // [m]
    }
    \endverbatim

    \table
        Property     | Description                             | Required | Default
        coupling     | voidFraction                            | yes |
        distribution | kernel, or centre: each particle's volume in the cell of its centre | no | kernel
        kernelRadius | the smoothing kernel's radius R [m], > 0 | no | 2 x largest diameter
    \endtable
    distribution centre is exact for fixed beds of many particles per cell
    (tests/cases/coupled_ergun.sh) and jumps as moving particles change
    cells.
    R is at least twice the cells' largest centre-to-point distance (the
    log gives both).

SourceFiles
    voidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef couplingModels_voidFraction_H
#define couplingModels_voidFraction_H

#include "couplingModel.H"

#include <cstdint>
#include <vector>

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

        //- distribution kernel (else centre)
        bool kernel_;

        //- kernelRadius of voidFractionCoeffs (0: twice the largest
        //  injectable diameter)
        scalar requestedKernelRadius_;

        //- The kernel radius R [m] (set at the first update)
        scalar kernelRadius_;

        //- The largest id of the previous update, whether there was one,
        //  and whether any particle was seen (ids start at 0)
        std::uint64_t maxId_;
        bool idsKnown_;
        bool anySeen_;

        //- Volume entering since the previous update [m^3]
        scalar injectedVolume_;

        //- A particle entering: its id, the time it was first seen (less
        //  half that step), its entry time 2 r/|v| and the fraction of
        //  its volume counted at the last update
        struct entering
        {
            std::uint64_t id;
            scalar seen;
            scalar entryTime;
            scalar fraction;
            //- Found among the particles in this update
            bool present;
        };

        //- The particles still entering (a few: those of the last few
        //  gas steps' injections)
        std::vector<entering> entering_;

        //- Per cell: the last particle (index + 1) whose kernel visited it
        std::vector<label> visitedBy_;

        //- The kernel's cells of one particle and their weights (reused)
        std::vector<label> front_;
        std::vector<label> kernelCells_;
        std::vector<scalar> kernelWeights_;


    // Private Member Functions

        //- R from the entry, the particles and the cells
        scalar kernelRadius(const pneuBend::coupling::DEMCore& core) const;

        //- Adds the particle's volume to alphap (volumes, not yet
        //  divided by the cells')
        void spread
        (
            const point& x,
            const label celli,
            const scalar volume,
            const label mark,
            scalarField& particleVolume
        );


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

        virtual scalar injectedVolume() const
        {
            return injectedVolume_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
