/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "exactStartTime.H"
#include "IOdictionary.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::exactStartTime::restore(Time& runTime)
{
    IOobject io
    (
        "time",
        runTime.timeName(),
        "uniform",
        runTime,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return false;
    }
    const IOdictionary timeDict(io);
    word storedName;
    scalar storedValue = 0;
    if
    (
        !timeDict.readIfPresent("name", storedName)
     || storedName != runTime.timeName()
     || !timeDict.readIfPresent("value", storedValue)
     || storedValue == runTime.value()
     || runTime.timeName(storedValue) != runTime.timeName()
    )
    {
        return false;
    }
    const scalar folderValue = runTime.value();
    runTime.setTime(storedValue, runTime.timeIndex());
    Info<< "Start time " << runTime.timeName() << ": the written run's exact"
        << " time " << setprecision(17) << storedValue << " s (uniform/time;"
        << " the folder's name gives " << folderValue << " s)"
        << setprecision(IOstream::defaultPrecision()) << nl << endl;
    return true;
}


// ************************************************************************* //
