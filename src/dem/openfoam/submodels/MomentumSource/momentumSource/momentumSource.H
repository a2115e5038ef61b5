/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::momentumSource

Description
    Base class of the particles' momentum source on the gas: the drag
    impulse of a DEM step booked into the cells, the coupling number and
    its guard, and how the solver takes the source (explicit or
    semi-implicit).

    Impulse deposit, where the particle went: the core integrates each
    particle's drag impulse over the DEM sub-steps (its externalImpulse,
    f dt/2 per half kick).  At every location of the particles in the mesh
    (every interpolationInterval sub-steps, book()), before they are moved
    to their new cells, the impulse since the last location is added to
    the cell each particle held since then, and the core's impulses are
    reset: a velocity-Verlet step's second half kick and the next step's
    first one both use the drag evaluated in that cell, so every drag
    evaluation's impulse f dt lands in the cell whose gas velocity it used.
    At the end of the gas step (collect()) the rest goes to the end-of-step
    cells (a particle removed during the step: its impulse since the last
    location to its last cell), and
        S = sum(impulse)/(dt_f V_cell)   [N/m^3],
    without under-relaxation or blending, then spread over the length
    sourceSmoothingLength (sourceSmoothing; 0, the default, leaves it in
    the cells).  Hence
    sum_cells S V dt_f equals the total drag impulse on the particles,
    including the ones that left, to round-off; both are logged each step
    ("momentum balance").  The source is so placed along the path to
    within the distance of interpolationInterval sub-steps (10 x 4e-6 s at
    16 m/s: 0.6 mm, against 16 mm per gas step of 1e-3 s booked at its
    end); a particle flying free over the gas step (multiRate: its drag
    evaluated at the step's start and end only) has its impulse booked
    along the straight path from its start to its end position in as many
    equal parts as the step has locations, each into the cell of the
    part's middle.  The gas sees -S/rho.  Frozen particles
    (particleMotion frozen) book f dt_f.  Only a two-way coupling gives the
    gas S (and K); oneWay and none give zero.

    Output: <time>/particleDragImpulse [N s], the drag impulse on the
    particles booked into each cell since the last write time (any
    coupling: also oneWay, whose gas does not take it), to see where the
    source went.

    Drag coefficient: K = sum_i B_i/(dt_f V) per cell [kg/m^3/s], B_i the
    particle's f/|u - v| integrated over the sub-steps it spent in the gas
    step (integrateCoefficients; a particle injected at the last sub-step
    has B_i = f/|u - v| dt_sub, not dt_f), so that K V dt_f is the
    derivative of the impulse the cell's particles took with the gas
    velocity (demCloud::setDragCoefficient).

    Coupling number (logged each gas step), of the worst cell:
        N = dt_f sum_i k_i/(rho_g alphac V) + max_i dt_f k_i/m_i,
        k_i = s(Re_i) f_i/|u - v_i|,
    with s = d ln f/d ln|u - v| the drag law's slip stiffness (1 Stokes,
    2 Newton; dragModel): the gas's and the (moving) particles' share of
    the slip the coupling removes in one gas step.  Linearised, the
    explicit drag source multiplies a cell's gas-particle slip by 1 - N per
    gas step: monotone for N < 1, stable for N < 2; semiImplicit by
    1 - N/(1 + N/s), stable at any N (benchmarks/stabilityMap/coupling).

    The source is assembled by the DEM step into pending buffers (with
    concurrentDEM on its own thread) and taken over by finishStep() on the
    main thread.

Usage
    In constant/cloudProperties:
    \verbatim
    dragSource      explicit;       // explicit | semiImplicit
    \endverbatim

    \table
        Property   | Description                             | Required | Default
        dragSource | explicit or semiImplicit                | yes |
    \endtable

SourceFiles
    momentumSource.C
    momentumSourceNew.C

\*---------------------------------------------------------------------------*/

#ifndef momentumSource_H
#define momentumSource_H

#include "volFields.H"
#include "autoPtr.H"
#include "sourceSmoothing.H"
#include "runTimeSelectionTables.H"

#include <cstdint>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace pneuBend
{
namespace coupling
{
    class DEMCore;
}
namespace dem
{
    struct RemovedParticle;
}
}

namespace Foam
{

class dragModel;
class particleTracking;

/*---------------------------------------------------------------------------*\
                       Class momentumSource Declaration
\*---------------------------------------------------------------------------*/

class momentumSource
{
protected:

    // Protected Data

        const fvMesh& mesh_;

        //- The source's spread over a physical length (off by default)
        sourceSmoothing smoothing_;

        //- Drag impulse per cell over the last finished DEM step [N s]
        vectorField cellImpulse_;

        //- Drag impulse on the particles over the last finished DEM step
        vector stepParticleImpulse_;

        //- Sum of f/|u - v| of the particles of each cell at the end of
        //  the last finished DEM step [kg/s]
        scalarField cellDragCoefficient_;

        //- The DEM step's, swapped in by finishStep()
        vectorField pendingCellImpulse_;
        vector pendingParticleImpulse_;
        scalarField pendingDragCoefficient_;

        //- Slip stiffness of each particle (the drag model's) [kg/s]
        std::vector<double> stiffness_;

        //- Each particle's f/|u - v| [kg/s] in K of the last finished DEM
        //  step, with its id and cell (the DEM step's: pending)
        std::vector<std::uint64_t> coefficientIds_;
        std::vector<double> coefficients_;
        std::vector<label> coefficientCells_;
        std::vector<std::uint64_t> pendingCoefficientIds_;
        std::vector<double> pendingCoefficients_;
        std::vector<label> pendingCoefficientCells_;

        //- By particle id: the impulse of the step booked so far [N s],
        //  the start position and cell of the step, flying free in it
        std::vector<vector> bookedOfId_;
        std::vector<point> startOfId_;
        std::vector<label> startCellOfId_;
        std::vector<std::uint8_t> freeOfId_;

        //- Each particle's f/|u - v| integrated over the step's sub-steps
        //  [kg], and the core time of its last drag evaluation (-1: none),
        //  by id
        std::vector<double> integratedCoefficientOfId_;
        std::vector<double> lastEvaluationOfId_;

        //- The semi-implicit correction impulse owed to each particle, by
        //  id [N s], and the ids owed one
        std::vector<vector> correctionOfId_;
        std::vector<std::uint64_t> correctedIds_;

        //- Corrections of particles removed before they took them [N s]
        vector undeliveredImpulse_;

        //- Corrections owed since the last finishStep() [N s]
        vector correctionImpulse_;

        //- By particle index, for the core
        std::vector<double> correctionBuffer_;

        //- The gas velocity the last step's drag saw, u^n (the
        //  semi-implicit source's linearisation point) [m/s]
        vectorField linearisationVelocity_;

        //- Drag impulse on the particles over the run [N s]
        vector totalParticleImpulse_;

        //- The particles' drag impulse booked into each cell since the
        //  last write time [N s] (written as particleDragImpulse)
        volVectorField writtenImpulse_;

        //- Largest relative momentum-balance error
        scalar maxBalanceError_;

        //- Coupling number of the step's worst cell, of the run
        scalar stepCouplingNumber_;
        scalar maxCouplingNumber_;

        //- Cell of the largest coupling number of the step (-1: none)
        label stepWorstCell_;


    // Protected Member Functions

        //- Grows the by-id buffers to hold id
        void growById(const std::size_t id);

        //- Grows the by-id drag evaluation times and integrals to hold id
        void growEvaluationsById(const std::size_t id);


public:

    //- Runtime type information
    TypeName("momentumSource");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            momentumSource,
            dictionary,
            (
                const fvMesh& mesh,
                const dictionary& cloudDict
            ),
            (mesh, cloudDict)
        );


    // Constructors

        momentumSource(const fvMesh& mesh, const dictionary& cloudDict);

        //- No copy
        momentumSource(const momentumSource&) = delete;
        void operator=(const momentumSource&) = delete;


    // Selectors

        //- The source of the entry dragSource of the cloud dictionary
        static autoPtr<momentumSource> New
        (
            const fvMesh& mesh,
            const dictionary& cloudDict
        );


    //- Destructor
    virtual ~momentumSource() = default;


    // Member Functions

        // The DEM step (no output, no error, no registered field)

            //- Before the step: zero source; the particles' start
            //  positions and cells
            void beginStep
            (
                const pneuBend::coupling::DEMCore& core,
                const std::vector<label>& cellOfId
            );

            //- Books the drag impulses since the last call into the cells
            //  the particles held since then (at every location of the
            //  particles, before it); particles skipped (flying free) are
            //  marked for collect()
            void book
            (
                const pneuBend::coupling::DEMCore& core,
                const std::vector<label>& cellOfId,
                const std::uint8_t* skip
            );

            //- After every drag evaluation at core time t: integrates each
            //  evaluated particle's f/|u - v| over the time since its last
            //  evaluation (K of the step: the derivative of the impulse
            //  the particle took with the gas velocity)
            void integrateCoefficients
            (
                const pneuBend::coupling::DEMCore& core,
                const dragModel& drag,
                const std::uint8_t* skip,
                const scalar time
            );

            //- Books the rest of the step's drag impulses into the cells of
            //  the particles (removed ones: their last cell; frozen
            //  particles: f dt_f) and resets the core's impulses
            //  (a particle that flew free: along its path, located in
            //  nPathPoints parts)
            void collect
            (
                pneuBend::coupling::DEMCore& core,
                const std::vector<pneuBend::dem::RemovedParticle>& removed,
                particleTracking& tracking,
                const bool frozen,
                const scalar dtf,
                const label nPathPoints
            );

            //- The cells' drag coefficients and coupling numbers (a
            //  two-way coupling; zero otherwise)
            void couplingNumber
            (
                const pneuBend::coupling::DEMCore& core,
                const std::vector<label>& cellOfId,
                const dragModel& drag,
                const scalarField& alphac,
                const bool twoWay,
                const bool frozen,
                const scalar dtf,
                const scalar rhoGas
            );


            //- A particle leaving for another processor (decomposed run):
            //  appends its step's data (booked impulse, drag coefficient
            //  integral, last evaluation time) and forgets them here
            void pack(const std::size_t id, std::vector<char>& payload);

            //- The same arriving: reads what pack() wrote
            void unpack
            (
                const std::size_t id,
                const char*& cursor,
                const char* end
            );

        // After the step, on the main thread

            //- Takes over the step's source
            void finishStep();

            //- The source the next gas step takes (concurrentDEM: of the
            //  lagged DEM step), for an exact restart
            void writeLagged(Ostream& os) const;

            //- Restores what writeLagged wrote
            void readLagged(const dictionary& stateDict);

            //- The semi-implicit corrections owed to particles and not yet
            //  taken (applyCorrections before the next DEM step), for an
            //  exact restart
            void writeCorrections(Ostream& os) const;

            //- Restores what writeCorrections wrote (none if absent)
            void readCorrections(const dictionary& stateDict);

            //- After a write time: restarts particleDragImpulse
            void resetWrittenImpulse();

            //- The coupling number guard of the source
            virtual void checkCouplingNumber
            (
                const pneuBend::coupling::DEMCore&,
                const std::vector<label>&,
                const scalarField&,
                const scalar,
                const word&
            )
            {}

            //- Completes the start-up report's line on the coupling number
            //  N1 of one particle of the diameter (warns where the source cannot take it)
            virtual void reportCouplingNumber
            (
                const scalar N1,
                const scalar diameter,
                const word& dictName
            ) const = 0;


        // The gas's side

            //- The solver treats the source's change with the gas velocity
            //  implicitly (K)
            virtual bool semiImplicit() const = 0;

            //- S = impulse/(dt_f V) of the last finished step, smoothed,
            //  zero without two-way coupling
            void source(volVectorField& S, const bool twoWay) const;

            //- Logs the step's momentum balance of S against the particles'
            //  impulse (two-way coupling)
            void checkBalance(const volVectorField& S);

            //- K = sum(f/|u - v|)/V_cell, smoothed as S, zero without
            //  two-way coupling
            void dragCoefficient(volScalarField& K, const bool twoWay) const;

            //- Before the gas solve: the gas velocity of the source's drag
            //  (the linearisation point u^n)
            void setLinearisationVelocity(const volVectorField& Ulin);

            //- After the gas solve of a step that took this source, with its
            //  new gas velocity U: the impulse the particles owe the gas
            //  beyond S (semiImplicit: K (u^(n+1) - u^n) V dt_f per cell,
            //  shared among the cell's particles by their f/|u - v|), to be
            //  applied by applyCorrections(); explicit: none
            virtual vector correctParticles
            (
                const volVectorField& U,
                const bool twoWay
            );

            //- Before the next DEM step: gives the particles the impulses
            //  of correctParticles()
            void applyCorrections
            (
                pneuBend::coupling::DEMCore& core,
                const bool frozen
            );


        // Access

            const sourceSmoothing& smoothing() const
            {
                return smoothing_;
            }

            scalar stepCouplingNumber() const
            {
                return stepCouplingNumber_;
            }

            label stepWorstCell() const
            {
                return stepWorstCell_;
            }

            const vector& totalParticleImpulse() const
            {
                return totalParticleImpulse_;
            }

            vector& totalParticleImpulse()
            {
                return totalParticleImpulse_;
            }

            scalar maxBalanceError() const
            {
                return maxBalanceError_;
            }

            //- Corrections that found their particle removed [N s]
            const vector& undeliveredImpulse() const
            {
                return undeliveredImpulse_;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
