/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Application
    pneuBendDEMState

Description
    The DEM cloud's restart state (<time>/uniform/demState, the core's, and
    demCloudState, the adapter's: the particles' cells, the drag impulse,
    the semi-implicit corrections owed) of a decomposed case, merged or
    split, as reconstructPar and decomposePar do for the fields:

      -reconstruct  processorN/<time>/uniform/{demState,demCloudState} into
                    <time>/uniform/ (the particles of every processor, one
                    history per pair, the accounts summed, the cells in the
                    undecomposed mesh): a serial run restarts from it.
                    reconstructPar copies processor0's uniform/ (only its
                    particles): run this after it.
      -decompose    <time>/uniform/ into processorN/<time>/uniform/, each
                    particle to the processor of its cell (the cells of
                    processorN/constant/polyMesh/cellProcAddressing): a
                    decomposed run restarts from it.  decomposePar -time
                    copies the serial uniform/ into every processor (the
                    particles N times over; its uniform/ is a link to the
                    case's, replaced by a folder): run this after it.

    The times: -time T (one), -latestTime, or (default) every time with a
    state (of processor0 for -reconstruct, of the case for -decompose).
    A state written with concurrentDEM (its lagged source) is not split:
    a decomposed run steps the DEM on the main thread.

Usage
    \verbatim
    decomposePar -time 0.5 && pneuBendDEMState -decompose -time 0.5
    reconstructPar -latestTime && pneuBendDEMState -reconstruct -latestTime
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "labelIOList.H"
#include "Map.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "coreSetup.H"
#include "demCoreBridge.H"

#include <fstream>
#include <sstream>

using namespace Foam;

namespace
{

std::string readText(const fileName& file)
{
    std::ifstream is(file.c_str());
    if (!is)
    {
        FatalErrorInFunction
            << "Cannot read " << file << exit(FatalError);
    }
    std::ostringstream buffer;
    buffer << is.rdbuf();
    return buffer.str();
}


void writeText(const fileName& file, const std::string& text)
{
    mkDir(file.path());
    std::ofstream os(file.c_str());
    os << text;
    os.close();
    if (os.fail())
    {
        FatalErrorInFunction
            << "Cannot write " << file << exit(FatalError);
    }
}


// The particle ids of a DEM state, in its order (the first column of the
// rows after "particles N")
labelList particleIds(const std::string& state)
{
    std::istringstream is(state);
    std::string line;
    while (std::getline(is, line))
    {
        if (line.compare(0, 10, "particles ") == 0)
        {
            const label n = label(std::stol(line.substr(10)));
            labelList ids(n);
            for (label i = 0; i < n && std::getline(is, line); ++i)
            {
                ids[i] = label(std::stol(line));
            }
            return ids;
        }
    }
    FatalErrorInFunction
        << "A DEM state without its particles section" << exit(FatalError);
    return labelList();
}


// The cells of each processor in the undecomposed mesh
labelList cellProcAddressing(const argList& args, const label proci)
{
    Time procTime
    (
        Time::controlDictName,
        args.rootPath(),
        args.caseName()/("processor" + Foam::name(proci))
    );
    return labelIOList
    (
        IOobject
        (
            "cellProcAddressing",
            procTime.findInstance(polyMesh::meshSubDir, "faces"),
            polyMesh::meshSubDir,
            procTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
}


// The per-particle and summed entries of demCloudState
struct adapterState
{
    scalar timeOffset = 0;
    vector totalParticleImpulse = Zero;
    labelList ids, cells;
    bool corrections = false;
    labelList correctionIds;
    vectorField correctionImpulses;
    vector correctionImpulse = Zero;
    labelList evaluationIds;
    scalarList evaluationTimes;
};


adapterState readAdapterState(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction << "Cannot read " << file << exit(FatalError);
    }
    const dictionary dict(is);
    if (dict.found("laggedCellImpulse"))
    {
        FatalIOErrorInFunction(dict)
            << file << " was written with concurrentDEM (its lagged DEM"
            << " step's source): a decomposed run steps the DEM on the main"
            << " thread; restart that run in serial, or write a time with"
            << " concurrentDEM off" << exit(FatalIOError);
    }
    adapterState s;
    s.timeOffset = dict.get<scalar>("timeOffset");
    s.totalParticleImpulse = dict.get<vector>("totalParticleImpulse");
    s.ids = dict.get<labelList>("ids");
    s.cells = dict.get<labelList>("cells");
    s.corrections = dict.found("pendingCorrectionIds");
    if (s.corrections)
    {
        s.correctionIds = dict.get<labelList>("pendingCorrectionIds");
        s.correctionImpulses = dict.get<vectorField>("pendingCorrections");
        s.correctionImpulse = dict.get<vector>("pendingCorrectionImpulse");
        s.evaluationIds = dict.getOrDefault<labelList>("lastDragEvaluationIds", labelList());
        s.evaluationTimes = dict.getOrDefault<scalarList>("lastDragEvaluationTimes", scalarList());
    }
    return s;
}


void writeAdapterState(const fileName& file, const adapterState& s)
{
    mkDir(file.path());
    OFstream os(file);
    os.precision(17);
    os  << "// pneuBend demCloud restart state (with demState)" << nl;
    os.writeEntry("timeOffset", s.timeOffset);
    os.writeEntry("totalParticleImpulse", s.totalParticleImpulse);
    os.writeEntry("ids", s.ids);
    os.writeEntry("cells", s.cells);
    if (s.corrections)
    {
        os.writeEntry("pendingCorrectionIds", s.correctionIds);
        os.writeEntry("pendingCorrections", s.correctionImpulses);
        os.writeEntry("pendingCorrectionImpulse", s.correctionImpulse);
        os.writeEntry("lastDragEvaluationIds", s.evaluationIds);
        os.writeEntry("lastDragEvaluationTimes", s.evaluationTimes);
    }
    if (!os.good())
    {
        FatalErrorInFunction << "Cannot write " << file << exit(FatalError);
    }
}


// The times to process: -time T, -latestTime, or every one with a state
wordList selectTimes(const argList& args, const fileName& dir)
{
    const instantList all = Time::findTimes(dir);
    if (args.found("time"))
    {
        // By value, as OpenFOAM's -time: "1.0" is the folder 1
        const scalar value = args.get<scalar>("time");
        for (const instant& t : all)
        {
            if (mag(t.value() - value) <= 1e-12*max(mag(value), scalar(1)))
            {
                return wordList(1, t.name());
            }
        }
        FatalErrorInFunction
            << "-time " << args.get<word>("time") << ": no time folder of"
            << " that value in " << dir << exit(FatalError);
    }
    DynamicList<word> times;
    for (const instant& t : all)
    {
        if (isFile(dir/t.name()/"uniform"/"demState"))
        {
            times.append(t.name());
        }
    }
    if (args.found("latestTime") && times.size())
    {
        return wordList(1, times.last());
    }
    return wordList(times);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Merges (-reconstruct) or splits (-decompose) the DEM cloud's"
        " restart state of a decomposed case"
    );
    argList::noParallel();
    argList::addBoolOption("reconstruct", "processor*/<time>/uniform into <time>/uniform");
    argList::addBoolOption("decompose", "<time>/uniform into processor*/<time>/uniform");
    argList::addOption("time", "T", "this time only");
    argList::addBoolOption("latestTime", "the latest time with a state only");
    #include "setRootCase.H"
    #include "createTime.H"

    const bool reconstruct = args.found("reconstruct");
    if (reconstruct == args.found("decompose"))
    {
        FatalErrorInFunction
            << "Give one of -reconstruct and -decompose" << exit(FatalError);
    }
    label nProcs = 0;
    while (isDir(args.path()/("processor" + Foam::name(nProcs))))
    {
        ++nProcs;
    }
    if (nProcs == 0)
    {
        FatalErrorInFunction
            << "No processor* folders in " << args.path()
            << " (decomposePar first)" << exit(FatalError);
    }
    List<labelList> addressing(nProcs);
    label nCells = 0;
    forAll(addressing, proci)
    {
        addressing[proci] = cellProcAddressing(args, proci);
        nCells += addressing[proci].size();
    }
    // The processor and local cell of every cell of the undecomposed mesh
    labelList procOfCell(nCells, -1), localOfCell(nCells, -1);
    forAll(addressing, proci)
    {
        forAll(addressing[proci], i)
        {
            procOfCell[addressing[proci][i]] = proci;
            localOfCell[addressing[proci][i]] = i;
        }
    }

    const fileName selectDir =
        reconstruct ? args.path()/"processor0" : args.path();
    const wordList times(selectTimes(args, selectDir));
    if (times.empty())
    {
        FatalErrorInFunction
            << "No time with a DEM state (uniform/demState) in " << selectDir
            << exit(FatalError);
    }
    for (const word& t : times)
    {
        const fileName serialDir(args.path()/t/"uniform");
        if (reconstruct)
        {
            std::vector<std::string> states;
            adapterState merged;
            DynamicList<label> ids, cells, correctionIds, evaluationIds;
            DynamicList<vector> corrections;
            DynamicList<scalar> evaluationTimes;
            for (label proci = 0; proci < nProcs; ++proci)
            {
                const fileName dir
                (
                    args.path()/("processor" + Foam::name(proci))/t/"uniform"
                );
                states.push_back(readText(dir/"demState"));
                const adapterState s = readAdapterState(dir/"demCloudState");
                merged.timeOffset = s.timeOffset;
                merged.totalParticleImpulse += s.totalParticleImpulse;
                forAll(s.ids, i)
                {
                    ids.append(s.ids[i]);
                    cells.append(addressing[proci][s.cells[i]]);
                }
                merged.corrections = merged.corrections || s.corrections;
                correctionIds.append(s.correctionIds);
                corrections.append(s.correctionImpulses);
                merged.correctionImpulse += s.correctionImpulse;
                evaluationIds.append(s.evaluationIds);
                evaluationTimes.append(s.evaluationTimes);
            }
            std::string serial;
            try
            {
                serial = pneuBend::coupling::mergeDecomposedStates(states);
            }
            catch (const std::exception& e)
            {
                FatalErrorInFunction
                    << "Cannot merge the DEM states of time " << t << ": "
                    << e.what() << exit(FatalError);
            }
            // The ids in the merged state's particle order (cloudIO checks
            // that demCloudState lists them so)
            Map<label> cellOfId;
            forAll(ids, i)
            {
                cellOfId.set(ids[i], cells[i]);
            }
            const labelList order(particleIds(serial));
            if (order.size() != ids.size())
            {
                FatalErrorInFunction
                    << "Time " << t << ": the merged DEM state holds "
                    << order.size() << " particles, the processors' "
                    << "demCloudState " << ids.size() << exit(FatalError);
            }
            merged.ids = order;
            merged.cells.setSize(order.size());
            forAll(order, i)
            {
                const auto found = cellOfId.find(order[i]);
                if (!found.found())
                {
                    FatalErrorInFunction
                        << "Time " << t << ": particle " << order[i] << " of"
                        << " the DEM states is in no processor's demCloudState"
                        << exit(FatalError);
                }
                merged.cells[i] = *found;
            }
            merged.correctionIds.transfer(correctionIds);
            merged.correctionImpulses.transfer(corrections);
            merged.evaluationIds.transfer(evaluationIds);
            merged.evaluationTimes.transfer(evaluationTimes);
            writeText(serialDir/"demState", serial);
            writeAdapterState(serialDir/"demCloudState", merged);
            Info<< "Time " << t << ": the DEM states of " << nProcs
                << " processors (" << merged.ids.size() << " particles) into "
                << serialDir << endl;
        }
        else
        {
            const adapterState s = readAdapterState(serialDir/"demCloudState");
            // Each particle to the processor of its cell
            Map<label> procOfId;
            forAll(s.ids, i)
            {
                const label celli = s.cells[i];
                if (celli < 0 || celli >= nCells)
                {
                    FatalErrorInFunction
                        << "Particle " << s.ids[i] << " of " << serialDir
                        << "/demCloudState has cell " << celli << ", the mesh "
                        << nCells << " cells" << exit(FatalError);
                }
                procOfId.set(s.ids[i], procOfCell[celli]);
            }
            const IOdictionary cloudDict
            (
                IOobject
                (
                    "cloudProperties", runTime.constant(), runTime,
                    IOobject::MUST_READ, IOobject::NO_WRITE, false
                )
            );
            const pneuBend::coupling::CoreSettings settings =
                coreSetup::readSettings(cloudDict, vector(0, -9.81, 0));
            std::vector<std::string> split;
            try
            {
                split = pneuBend::coupling::splitSerialState
                (
                    readText(serialDir/"demState"), int(nProcs),
                    [&procOfId](std::uint64_t id, const double*)
                    {
                        const auto found = procOfId.find(label(id));
                        if (!found.found())
                        {
                            throw std::runtime_error
                            (
                                "particle " + std::to_string(id)
                              + " is not in demCloudState"
                            );
                        }
                        return int(*found);
                    },
                    std::vector<double>(1, settings.particleDensity)
                );
            }
            catch (const std::exception& e)
            {
                FatalErrorInFunction
                    << "Cannot split the DEM state of time " << t << ": "
                    << e.what() << exit(FatalError);
            }
            for (label proci = 0; proci < nProcs; ++proci)
            {
                adapterState p;
                p.timeOffset = s.timeOffset;
                p.corrections = s.corrections;
                // (the run's totals on processor0: a merge sums them)
                if (proci == 0)
                {
                    p.totalParticleImpulse = s.totalParticleImpulse;
                    p.correctionImpulse = s.correctionImpulse;
                }
                DynamicList<label> ids, cells, correctionIds, evaluationIds;
                DynamicList<vector> corrections;
                DynamicList<scalar> evaluationTimes;
                forAll(s.ids, i)
                {
                    if (procOfId[s.ids[i]] == proci)
                    {
                        ids.append(s.ids[i]);
                        cells.append(localOfCell[s.cells[i]]);
                    }
                }
                forAll(s.correctionIds, i)
                {
                    const auto found = procOfId.find(s.correctionIds[i]);
                    if (found.found() && *found == proci)
                    {
                        correctionIds.append(s.correctionIds[i]);
                        corrections.append(s.correctionImpulses[i]);
                    }
                }
                forAll(s.evaluationIds, i)
                {
                    const auto found = procOfId.find(s.evaluationIds[i]);
                    if (found.found() && *found == proci)
                    {
                        evaluationIds.append(s.evaluationIds[i]);
                        evaluationTimes.append(s.evaluationTimes[i]);
                    }
                }
                p.ids.transfer(ids);
                p.cells.transfer(cells);
                p.correctionIds.transfer(correctionIds);
                p.correctionImpulses.transfer(corrections);
                p.evaluationIds.transfer(evaluationIds);
                p.evaluationTimes.transfer(evaluationTimes);
                const fileName dir
                (
                    args.path()/("processor" + Foam::name(proci))/t/"uniform"
                );
                // (decomposePar makes processorN/<time>/uniform a link to the
                // case's: a folder of its own, with the case's other files)
                if (Foam::type(dir, false) == fileName::LINK)
                {
                    Foam::rm(dir);
                    Foam::cp(serialDir, dir);
                }
                writeText(dir/"demState", split[proci]);
                writeAdapterState(dir/"demCloudState", p);
            }
            Info<< "Time " << t << ": the DEM state (" << s.ids.size()
                << " particles) split over " << nProcs << " processors"
                << endl;
        }
    }
    Info<< "End" << endl;
    return 0;
}


// ************************************************************************* //
