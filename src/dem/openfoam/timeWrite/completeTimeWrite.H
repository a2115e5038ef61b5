/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::completeTimeWrite

Description
    A time folder that is either complete or, for a restart, not there.

    A write time of pneuBendFoam writes the gas fields (runTime.write()),
    then the cloud's lagrangian fields and restart state (demCloud::write()).
    A run killed or out of disk space in between leaves a half-written
    folder, which startFrom latestTime would take.  So the solver

      1. before the write, makes the time folder appear with the marker
         <time>/uniform/writeInProgress already in it (a new folder is built
         under the hidden name .writing.<time> and renamed into place in one
         step; into an existing folder the marker is written first);
      2. writes the gas and the cloud;
      3. removes the marker once every file is written, after checking the
         gas writes' result and that the file system has space left.

    Any write error stops the run with the system's reason (strerror: "No
    space left on device", ...); the folder then keeps its marker.

    At start-up (before Time is constructed) every time folder still holding
    the marker is moved aside to <time>.incomplete (kept, not deleted) with
    a Warning, and leftover .writing.<time> folders are removed: startFrom
    latestTime then takes the newest complete time.  A startTime naming a
    moved folder stops with the reason.

    Serial runs only (a decomposed run, gas and cloud, writes as
    OpenFOAM does, without the marker).  With purgeWrite the oldest folder
    is removed by OpenFOAM during the write: an interrupted write then falls
    back past it.

Usage
    No keywords.  In the solver:
    \verbatim
    const wordList movedTimes(completeTimeWrite::moveIncomplete(args));
    #include "createTime.H"
    completeTimeWrite::checkStartTime(runTime, movedTimes);
    ...
    const bool writeTime = runTime.writeTime();
    if (writeTime) completeTimeWrite::begin(runTime);
    if (writeTime) completeTimeWrite::writeGas(runTime); else runTime.write();
    cloud.write();
    if (writeTime) completeTimeWrite::end(runTime);
    \endverbatim

SourceFiles
    completeTimeWrite.C

\*---------------------------------------------------------------------------*/

#ifndef completeTimeWrite_H
#define completeTimeWrite_H

#include "Time.H"
#include "argList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class completeTimeWrite Declaration
\*---------------------------------------------------------------------------*/

class completeTimeWrite
{
public:

    //- The marker's name in <time>/uniform
    static const word markerName;

    //- The suffix of a time folder moved aside
    static const word incompleteSuffix;

    //- True if the folder holds the marker (its write did not finish)
    static bool incomplete(const fileName& timeDir);

    //- Before Time: moves the case's incomplete time folders aside (a
    //  Warning each); returns their time names
    static wordList moveIncomplete(const argList& args);

    //- After Time: stops if the start time is one moved aside
    static void checkStartTime(const Time& runTime, const wordList& moved);

    //- Marks the current time folder as being written
    static void begin(const Time& runTime);

    //- runTime.write(), OpenFOAM's stream errors (taken as exceptions)
    //  reported with the system's reason; then checkGasWrite
    static bool writeGas(Time& runTime);

    //- Right after runTime.write(): stops with the reason (errno) if the
    //  gas fields were not written
    static void checkGasWrite(const Time& runTime, const bool gasWritten);

    //- Every file of the time written: checks and removes the mark
    static void end(const Time& runTime);

    //- Stops with the system's reason (errno) for a failed write of file
    static void writeError
    (
        const fileName& file,
        const int error,
        const string& what = "write",
        const string& detail = string()
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
