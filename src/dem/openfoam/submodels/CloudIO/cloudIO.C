/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "cloudIO.H"
#include "demCoreBridge.H"
#include "dictionaryChecks.H"
#include "completeTimeWrite.H"

#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"

#include <cerrno>
#include <fstream>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudIO::cloudIO
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& cloudDict
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    restartNone_(false),
    restart_(false)
{
    checkStartFiles(cloudDict);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cloudIO::checkStartFiles(const dictionary& cloudDict)
{
    const Time& runTime = mesh_.time();
    const fileName dir = runTime.timePath()/"uniform";
    const fileName lagrangianDir = runTime.timePath()/cloud::prefix/cloudName_;
    const bool coreState = isFile(dir/"demState");
    const bool adapterState = isFile(dir/"demCloudState");
    const bool lagrangian = isDir(lagrangianDir);
    const bool written = isFile(dir/"time");

    restartNone_ =
        cloudDict.found("restartParticles")
     && dictionaryChecks::readChoice
        (
            cloudDict, "restartParticles", wordList({"state", "none"})
        ) == "none";

    if (restartNone_)
    {
        restart_ = false;
        if (coreState || adapterState || lagrangian)
        {
            WarningInFunction
                << "restartParticles none (" << cloudDict.name() << "): the"
                << " cloud starts empty at t = " << runTime.timeName()
                << " s (a gas-only restart); left unused: "
                << (coreState ? "uniform/demState " : "")
                << (adapterState ? "uniform/demCloudState " : "")
                << (lagrangian ? word(cloud::prefix/cloudName_) : word())
                << endl;
        }
        else if (written)
        {
            Info<< "demCloud " << cloudName_ << ": restartParticles none:"
                << " the cloud starts empty at t = " << runTime.timeName()
                << " s (a gas-only restart)" << endl;
        }
        return;
    }

    restart_ = coreState || adapterState || lagrangian || written;
    if (restart_ && !(coreState && adapterState))
    {
        FatalIOErrorInFunction(cloudDict)
            << "Restart from time " << runTime.timeName() << ": the cloud"
            << " state "
            << (coreState ? "" : word(dir/"demState"))
            << (coreState || adapterState ? "" : " and ")
            << (adapterState ? "" : word(dir/"demCloudState"))
            << " is missing" << nl
            << "    (the folder "
            << (lagrangian ? "has lagrangian/" + cloudName_ : word("is"))
            << (lagrangian ? "" : " a time written by a run")
            << "): a restart without it would drop the particles, reset"
            << " the mass account, the time offset and the drag impulse."
            << nl << "    Restart from a time written by pneuBendFoam with"
            << " the cloud, or, to restart the gas alone with the cloud"
            << " starting empty, set 'restartParticles none;' in "
            << cloudDict.name() << " (allowed values: (state none))"
            << exit(FatalIOError);
    }
}


void Foam::cloudIO::checkMatch
(
    const pneuBend::coupling::DEMCore& core,
    const labelList& stateIds
) const
{
    const Time& runTime = mesh_.time();
    const fileName dir = runTime.timePath()/"uniform";
    const label n = label(core.size());
    const std::uint64_t* ids = core.ids();

    bool same = stateIds.size() == n;
    for (label i = 0; same && i < n; ++i)
    {
        same = stateIds[i] == label(ids[i]);
    }
    if (!same)
    {
        FatalErrorInFunction
            << "Restart from time " << runTime.timeName() << ": "
            << dir/"demCloudState" << " (" << stateIds.size()
            << " particle ids) does not match " << dir/"demState" << " ("
            << n << " particles): the two come from different writes"
            << exit(FatalError);
    }

    // The lagrangian fields: every file, the same particles
    const fileName lagrangianDir =
        runTime.timePath()/cloud::prefix/cloudName_;
    if (n == 0 && !isDir(lagrangianDir))
    {
        return;
    }
    // (the positions: v1912's barycentric coordinates, and the legacy
    // positions the cloud writes beside them; decomposePar and
    // reconstructPar write the coordinates only)
    for (const word& field : wordList({"coordinates", "origId", "d", "U", "omega"}))
    {
        if
        (
            !isFile(lagrangianDir/field)
         && !(field == "coordinates" && isFile(lagrangianDir/"positions"))
        )
        {
            FatalErrorInFunction
                << "Restart from time " << runTime.timeName() << ": the"
                << " lagrangian field " << lagrangianDir/field
                << " is missing, " << dir/"demState" << " holds " << n
                << " particles: the time folder is not complete" << nl
                << "    (restart from a complete time, or set"
                << " 'restartParticles none;' in constant/cloudProperties"
                << " to restart the gas alone)" << exit(FatalError);
        }
    }
    IOField<label> origId
    (
        IOobject
        (
            "origId",
            runTime.timeName(),
            cloud::prefix/cloudName_,
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    labelList stateSorted(stateIds);
    sort(stateSorted);
    labelList fieldSorted(origId);
    sort(fieldSorted);
    if (stateSorted != fieldSorted)
    {
        FatalErrorInFunction
            << "Restart from time " << runTime.timeName() << ": the"
            << " lagrangian fields " << lagrangianDir << " ("
            << origId.size() << " particles) do not match "
            << dir/"demState" << " (" << n << " particles, other ids): the"
            << " two come from different writes" << nl
            << "    (restart from a complete time, or set"
            << " 'restartParticles none;' in constant/cloudProperties to"
            << " restart the gas alone)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cloudIO::readTimeOffset() const
{
    if (!restart_)
    {
        return mesh_.time().value();
    }
    IFstream is(mesh_.time().timePath()/"uniform"/"demCloudState");
    const dictionary stateDict(is);
    return stateDict.get<scalar>("timeOffset");
}


void Foam::cloudIO::readState
(
    pneuBend::coupling::DEMCore& core,
    std::vector<label>& cellOfId,
    vector& totalParticleImpulse,
    const std::function<void(const dictionary&)>& readExtra
) const
{
    if (!restart_)
    {
        return;
    }
    const fileName dir = mesh_.time().timePath()/"uniform";
    const fileName coreState = dir/"demState";

    std::ifstream is(coreState.c_str());
    if (!is)
    {
        completeTimeWrite::writeError(coreState, errno, "read");
    }
    std::ostringstream buffer;
    buffer << is.rdbuf();
    try
    {
        core.readState(buffer.str());
    }
    catch (const pneuBend::coupling::CoreError& e)
    {
        FatalErrorInFunction
            << "Cannot read the DEM state " << coreState << ": " << e.what()
            << nl << "    (the case configuration must be the one that wrote"
            << " it"
            << (
                   Pstream::parRun()
                 ? word
                   (
                       "; a decomposed case's states are split with"
                       " pneuBendDEMState -decompose -time "
                     + mesh_.time().timeName() + " after decomposePar"
                   )
                 : word()
               )
            << ")" << exit(FatalError);
    }

    const fileName adapterState = dir/"demCloudState";
    IFstream ais(adapterState);
    const dictionary stateDict(ais);
    const labelList ids(stateDict.get<labelList>("ids"));
    const labelList cells(stateDict.get<labelList>("cells"));
    if (cells.size() != ids.size())
    {
        FatalIOErrorInFunction(stateDict)
            << "Entries 'ids' (" << ids.size() << ") and 'cells' ("
            << cells.size() << ") of " << adapterState << " differ in"
            << " length" << exit(FatalIOError);
    }
    checkMatch(core, ids);
    forAll(ids, i)
    {
        const std::size_t id = std::size_t(ids[i]);
        if (cellOfId.size() <= id)
        {
            cellOfId.resize(id + 1, -1);
        }
        cellOfId[id] = cells[i];
    }
    totalParticleImpulse = stateDict.get<vector>("totalParticleImpulse");
    readExtra(stateDict);

    const pneuBend::dem::MassAccount a = core.account();
    Info<< "demCloud " << cloudName_ << ": restart from " << coreState
        << " at DEM time " << core.time() << " s: " << a.inDomainCount
        << " particles in the domain, " << a.injectedCount << " injected, "
        << a.exitedCount << " exited, " << a.lostCount << " lost" << endl;
}


void Foam::cloudIO::writeLagrangian
(
    const pneuBend::coupling::DEMCore& core,
    const std::vector<label>& cellOfId
) const
{
    const label n = label(core.size());
    const std::uint64_t* ids = core.ids();
    const double* x = core.positions();
    const double* v = core.velocities();
    const double* w = core.angularVelocities();
    const double* r = core.radii();

    passiveParticleCloud cloud(mesh_, cloudName_, IDLList<passiveParticle>());
    for (label i = 0; i < n; ++i)
    {
        const point position(x[3*i], x[3*i + 1], x[3*i + 2]);
        passiveParticle* p = new passiveParticle
        (
            mesh_, position, cellOfId[ids[i]]
        );
        p->origId() = label(ids[i]);
        cloud.addParticle(p);
    }

    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), n);
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), n);
    IOField<vector> omega(cloud.fieldIOobject("omega", IOobject::NO_READ), n);
    for (label i = 0; i < n; ++i)
    {
        d[i] = 2*r[i];
        U[i] = vector(v[3*i], v[3*i + 1], v[3*i + 2]);
        omega[i] = vector(w[3*i], w[3*i + 1], w[3*i + 2]);
    }

    // Legacy positions ("(x y z) celli") beside v1912's coordinates
    const bool oldWritePositions = particle::writeLagrangianPositions;
    particle::writeLagrangianPositions = true;
    errno = 0;
    const bool cloudWritten = cloud.write(n > 0);
    particle::writeLagrangianPositions = oldWritePositions;
    if (!cloudWritten)
    {
        completeTimeWrite::writeError(cloud.path(), errno, "write the cloud");
    }
    const regIOobject* const fields[3] = {&d, &U, &omega};
    for (const regIOobject* field : fields)
    {
        errno = 0;
        if (!field->write(n > 0))
        {
            completeTimeWrite::writeError(field->objectPath(), errno);
        }
    }
}


void Foam::cloudIO::writeState
(
    const pneuBend::coupling::DEMCore& core,
    const std::vector<label>& cellOfId,
    const scalar timeOffset,
    const vector& totalParticleImpulse,
    const std::function<void(Ostream&)>& writeExtra
) const
{
    const fileName dir = mesh_.time().timePath()/"uniform";
    mkDir(dir);

    {
        const fileName file(dir/"demState");
        errno = 0;
        std::ofstream os(file.c_str());
        os << core.writeState();
        os.close();
        if (os.fail())
        {
            completeTimeWrite::writeError(file, errno);
        }
    }

    const label n = label(core.size());
    labelList ids(n), cells(n);
    for (label i = 0; i < n; ++i)
    {
        ids[i] = label(core.ids()[i]);
        cells[i] = cellOfId[core.ids()[i]];
    }
    const fileName file(dir/"demCloudState");
    errno = 0;
    OFstream os(file);
    os.precision(17);
    os  << "// pneuBend demCloud restart state (with demState)" << nl;
    os.writeEntry("timeOffset", timeOffset);
    os.writeEntry("totalParticleImpulse", totalParticleImpulse);
    os.writeEntry("ids", ids);
    os.writeEntry("cells", cells);
    writeExtra(os);
    os.flush();
    if (!os.good())
    {
        completeTimeWrite::writeError(file, errno);
    }
}


// ************************************************************************* //
