/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::exactStartTime

Description
    A restart at the time the run was written, to the last bit.

    OpenFOAM (v1912, Time::readTimeDict) restarts at the value of the time
    folder's name, written at timePrecision digits: a run that reached
    0.20050000000000015 s by adding its steps, written as 0.2005, restarts
    at 0.200500000000000012 s; <time>/uniform/time keeps the exact value but
    is read only to warn of a mismatch.  Every later use of the time (the
    next write time's distance, the gas step's whole DEM sub-steps towards
    it, the coupling's time intervals) then differs from the straight run's
    in its last bits, and the restarted run parts from the straight one as
    round-off grows.  The DEM keeps its own exact time (uniform/demState),
    so the two clocks would even disagree.

    restore() sets the time to the stored value when the stored name is the
    start folder's (the same write, not a renamed folder).  Without
    uniform/time, or with another name in it, the time stays the folder's.

    The other half of an exact restart: pneuBendFoam writes its time folders
    at writePrecision digits (17, enough for any double to read back the
    same) whatever the case's writePrecision (the log and the messages keep
    that): writeFormat binary keeps a field's uniform entries in ascii (the
    inlet's k, epsilon and nut, 'uniform 44.159148' at 8 digits), which a
    restart read a bit off.  With both, a run restarted from any write time
    continues as the uninterrupted run does, bit for bit
    (tests/cases/coupled_fastCourant.sh).

Usage
    No keywords.  In the solver, after createTime.H:
    \verbatim
    exactStartTime::restore(runTime);
    \endverbatim

SourceFiles
    exactStartTime.C

\*---------------------------------------------------------------------------*/

#ifndef exactStartTime_H
#define exactStartTime_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class exactStartTime Declaration
\*---------------------------------------------------------------------------*/

class exactStartTime
{
public:

    //- Digits of the time folders' ascii numbers (a double's round trip)
    static constexpr unsigned int writePrecision = 17;

    //- Sets runTime's value to its start folder's uniform/time value (see
    //  above); true if it changed it
    static bool restore(Time& runTime);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
