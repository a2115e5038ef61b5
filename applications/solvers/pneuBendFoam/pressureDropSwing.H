/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::pressureDropSwing

Description
    The guard of a gas that oscillates without diverging: each gas step the
    piezometric pressure drop dp = rho (<p_rgh>_in - <p_rgh>_out) (area
    averages over the patches with net inflow and with net outflow: the
    pressureDrop function object's dp_piezometric for one inlet and one
    outlet), and over the last `pressureDropSwingWindow` gas steps its
    step-to-step swing

        s = mean over the window of |dp_n - (dp_(n-1) + dp_(n+1))/2|

    (the second difference: zero for a dp that changes linearly, the full
    amplitude for one that alternates from step to step), relative to
    max(mean |dp|, rho U_in^2/2) of the window (the inflow's dynamic
    pressure keeps a dp near zero from inflating it).  A developed flow
    changes over many gas steps, so s/dp is small; a gas step past the
    coupled flow's stability alternates dp from step to step.  Above
    `maxPressureDropSwing` at each of `pressureDropSwingWindow` steps in a
    row (an oscillation that persists over two windows; a transient that
    decays within one passes: voidFraction at speed fast alternated 105,
    77, 97, 88 ... 95 Pa over the 20 steps after the injection's start in a
    developed gas, s/dp 0.10, and stayed at 0.004 after it) the run stops
    with the measured swing, the Courant number and the safe gas step.

    Data (base case A, speed fast's DEM step and drag source, particles from
    t = 0.2 s; measured 2026-12-17; s/dp over
    20-step windows): at 16 m/s and the fixed 1e-3 s step (Co 8.2) dp
    alternated between about 40 and 470 Pa from step to step, s/dp past 0.1
    from 0.022 s after the injection's start, 1.8 at 0.7 s.  Steady: 16 m/s
    at the Courant target 6.5 (0.78 ms), at most 0.0015 with particles;
    11.9 m/s at 1e-3 s (Co 6.08), at most 0.0022.  The gas alone at 16 m/s
    and the fixed 1e-3 s (Co 8): 0.18 at one flow-through (the start from
    rest not settled: it stops there), 0.05-0.085 from 0.15 s on (a noisy
    gas, 10 Pa from step to step; its mean within 0.1 % of the steady gas
    at Co 6.5).  The default limit 0.1 lies 45 times above the steady runs
    and trips the oscillating run within 0.03 s of the particles' arrival;
    a gas past the steady Courant number that is still unsettled after a
    flow-through stops too, with the same safe step.

    Why a FatalError, not a warning: the oscillation does not heal (it grew
    from 0.17 to 1.5 over 0.4 s); its mean over every step stays near the
    steady one (253 against 256 Pa), but every output that samples it is
    wrong (pressureDrop.dat every 10 steps took one phase: mean 66 Pa, where
    the 3 s run read 51) and the particles see a gas that alternates
    each step; and a warning is lost in a log of thousands of steps (the
    Courant warning of the first step was that run's only sign).

    With coupling voidFraction the message names the gas fraction's rate
    instead (the cause measured in
    benchmarks/speedAccuracy/results/voidFractionSwing.md): ddt(alphac) in
    the continuity equation is a volume source that the incompressible gas
    answers at once, more at a smaller step; the fraction's kernel
    (couplingModels::voidFraction) keeps it smooth unless it spans few
    cells, so the message advises a wider kernel, not a safe step.

    Not checked: the run's first flow-through time (the pipe's volume over
    the inflow rate) from its start, also after a restart, where the flow
    from rest or the change of step settles (the gas from rest: dp 31 kPa
    at the first step).

Usage
    In system/fvSolution (optional):
    \verbatim
    PIMPLE
    {
        maxPressureDropSwing     0.1;   // s/dp above which the run stops
        pressureDropSwingWindow  20;    // gas steps
    }
    \endverbatim

    \table
        Property                | Description                         | Required | Default
        maxPressureDropSwing    | limit of s/dp, > 0 (a huge value: off) | no | 0.1
        pressureDropSwingWindow | gas steps of the window, >= 3       | no  | 20
    \endtable

SourceFiles
    pressureDropSwing.C

\*---------------------------------------------------------------------------*/

#ifndef pressureDropSwing_H
#define pressureDropSwing_H

#include "volFields.H"
#include "surfaceFields.H"

#include <deque>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class pressureDropSwing Declaration
\*---------------------------------------------------------------------------*/

class pressureDropSwing
{
    // Private Data

        //- The name of the entries' dictionary (PIMPLE of fvSolution;
        //  pimpleControl::dict() is a copy, so not kept)
        const fileName dictName_;

        //- Limit of the relative step-to-step swing
        scalar maxSwing_;

        //- Gas steps of the window
        label window_;

        //- Gas density [kg/m^3]
        scalar rho_;

        //- No check before this time [s]: one flow-through after the start
        scalar settledTime_;

        //- dp of the window's steps [Pa]
        std::deque<scalar> dp_;

        //- The inflow's dynamic pressure of the window's steps [Pa]
        std::deque<scalar> dynamicPressure_;

        //- The gas carries the gas volume fraction (coupling voidFraction)
        bool voidFraction_;

        //- Consecutive steps with the window's swing past the limit
        label beyond_;


public:

    //- The Courant number the message advises: base case A's coupled flow
    //  at 16 m/s was steady there (speed fast's maxCo)
    static constexpr scalar steadyCourantNumber = 6.5;


    // Constructors

        //- Construct from the PIMPLE dictionary, the gas density, the
        //  flux at the start (the flow-through time) and whether the gas
        //  carries its volume fraction (the message's advice)
        pressureDropSwing
        (
            const dictionary& pimpleDict,
            const scalar rho,
            const surfaceScalarField& phi,
            const bool voidFraction = false
        );


    // Static Member Functions

        //- The step-to-step swing s [Pa] of a series (>= 3 values)
        static scalar swing(const std::deque<scalar>& dp);


    // Member Functions

        //- After the gas solve of a step: adds its dp; stops the run when
        //  the window's swing is past the limit
        void check
        (
            const volScalarField& p_rgh,
            const surfaceScalarField& phi
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
