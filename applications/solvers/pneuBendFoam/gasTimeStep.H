/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::gasTimeStep

Description
    The gas step of pneuBendFoam: fixed (adjustTimeStep no, the controlDict's
    deltaT) or derived from a Courant target (adjustTimeStep yes: OpenFOAM's
    maxCo and maxDeltaT, as its setInitialDeltaT.H and setDeltaT.H), with two
    constraints of the coupled run that OpenFOAM's own adjustment breaks:

    - every gas step is a whole number of DEM sub-steps (demCloud's
      timeStep: demCloud::subSteps() refuses any other step), so the
      Courant-limited step is rounded down to whole DEM steps (at least one);
    - the write times (writeControl adjustable / adjustableRunTime) and the
      end time are hit exactly: the DEM steps left to the next of them are
      spread over the fewest gas steps that keep each within the Courant
      limit (while the limit stays, the steps to one target differ by at
      most one DEM step).  OpenFOAM's
      Time::adjustDeltaT spreads the time to the next write evenly over
      whole gas steps, which is not a multiple of the DEM step; it is not
      used with a cloud.

    As OpenFOAM's setDeltaT.H, a step is cut at once when the Courant number
    passes maxCo and grows by at most 1 + 0.1 maxCo/Co (and 1.2) per step;
    maxDeltaT caps it.  Without a cloud (the gas alone) the step is
    OpenFOAM's (Time::adjustDeltaT included).  A write interval or end time
    that is not a whole number of DEM steps cannot be hit: the step is then
    the Courant-limited one and the write falls on the nearest step, as with
    a fixed step.

    Speed fast of the tutorials (system/caseSettings, controlDict) uses it
    with the Courant target of the speed-accuracy chart's fast setting: its
    gas step 1e-3 s (maxDeltaT) at 11.9 m/s in base case A, shortened where
    the Courant number would pass maxCo (16 m/s in the sweeps).

Usage
    In system/controlDict:
    \verbatim
    deltaT          1e-3;       // the first step (from rest: Co ~ 0)
    adjustTimeStep  yes;
    maxCo           6.5;
    maxDeltaT       1e-3;
    \endverbatim

    \table
        Property       | Description                               | Required | Default
        adjustTimeStep | gas step from the Courant target          | no  | no
        maxCo          | Courant target (maximum over the cells)   | no  | 1
        maxDeltaT      | largest gas step [s]                      | no  | GREAT
    \endtable

    In the solver (CoNum from CourantNo.H):
    \verbatim
    gasTimeStep gasStep(runTime, demStep);  // demStep 0: no cloud
    gasStep.setInitial(CoNum);               // setInitialDeltaT.H's place
    ...
    gasStep.set(CoNum);                      // setDeltaT.H's place
    \endverbatim

SourceFiles
    gasTimeStep.C

\*---------------------------------------------------------------------------*/

#ifndef gasTimeStep_H
#define gasTimeStep_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class gasTimeStep Declaration
\*---------------------------------------------------------------------------*/

class gasTimeStep
{
    // Private Data

        //- The run's time
        Time& runTime_;

        //- The DEM sub-step [s] (0: no cloud)
        const scalar demStep_;

        //- Gas step from the Courant target
        bool adjust_;

        //- Courant target
        scalar maxCo_;

        //- Largest gas step [s]
        scalar maxDeltaT_;

        //- writeControl adjustable(RunTime): write times to hit
        bool adjustableWrite_;

        //- writeInterval [s] (with adjustableWrite_)
        scalar writeInterval_;

        //- Time of the first write interval's start [s] (the run's start)
        scalar writeStart_;

        //- The Courant-limited step of the last set() [s]
        scalar courantDeltaT_;


    // Private Member Functions

        //- Sets the gas step: at most dtLimit, whole DEM steps, hitting the
        //  next write or end time;
        //  courantStep: the step of the Courant target itself (without
        //  the growth limit), the bound of the one sub-step more that a
        //  growth rounded away gets
        void apply(const scalar dtLimit, const scalar courantStep);

        //- The time of the next write or the end, whichever is first [s]
        scalar nextTarget() const;


public:

    // Constructors

        //- Construct from the run's time and the DEM sub-step (0: none);
        //  reads the controls of system/controlDict
        gasTimeStep(Time& runTime, const scalar demStep);


    // Static Member Functions

        //- DEM steps of the next gas step: at most limitSteps (>= 1), with
        //  targetSteps (>= 1) DEM steps left to the next write or end time
        //  reached in the fewest gas steps of nearly equal length
        static label stepsTowards
        (
            const label limitSteps,
            const label targetSteps
        );


    // Member Functions

        //- Gas step from the Courant target
        bool adjust() const
        {
            return adjust_;
        }

        //- Courant target
        scalar maxCo() const
        {
            return maxCo_;
        }

        //- The step the Courant target allowed at the last set() [s]
        scalar courantDeltaT() const
        {
            return courantDeltaT_;
        }

        //- The run's first step (OpenFOAM's setInitialDeltaT.H): the
        //  controlDict's deltaT cut to the Courant target and maxDeltaT
        void setInitial(const scalar CoNum);

        //- Each step (OpenFOAM's setDeltaT.H) from the Courant number of
        //  the last step's flux and step
        void set(const scalar CoNum);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
