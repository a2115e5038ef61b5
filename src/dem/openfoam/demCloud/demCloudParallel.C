/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

// demCloud in a decomposed run (mpirun -np N pneuBendFoam -parallel): the
// DEM core's decomposition callbacks (cloudDecomposition.H) and the
// reductions of the cloud's per-processor results.

#include "demCloud.H"
#include "demCoreBridge.H"
#include "cloudDecomposition.H"
#include "cloudAnalysis.H"
#include "bytePacking.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCloud::decompose(const label inletPatch)
{
    if (!Pstream::parRun())
    {
        return;
    }
    // concurrentDEM: the DEM thread's exchanges (mpiExchange, a
    // communicator of its own) beside the gas solve's Pstream calls on
    // the main thread, which MPI allows at MPI_THREAD_MULTIPLE only
    // (pneuBendFoam asks for it: mpiThreadSupport.C)
    if (stepping_->concurrent() && !mpiExchange::threadMultiple())
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'concurrentDEM' in " << dict_.name() << ": a decomposed"
            << " run steps the DEM on a thread beside the gas solve only if"
            << " MPI provides MPI_THREAD_MULTIPLE; this MPI provides "
            << mpiExchange::threadLevelName().c_str() << " (was the solver"
            << " started by another program's MPI_Init?); set"
            << " 'concurrentDEM off;' (allowed: on with MPI_THREAD_MULTIPLE,"
            << " off)" << exit(FatalIOError);
    }
    decomposition_.reset(new cloudDecomposition(mesh_, inletPatch));
    if (stepping_->concurrent())
    {
        // Two threads per process (the gas solve, the DEM) need two cores
        // each: otherwise every DEM sub-step's exchange waits for a thread
        // that shares its core with a gas solve, slower than off
        // (benchmarks/coupledRun/results/largerCase.md)
        const label cores = mpiExchange::availableCores();
        const label onHost = decomposition_->exchange().processesOnThisHost();
        const label fewest = returnReduce(cores, minOp<label>());
        const label most = returnReduce(onHost, maxOp<label>());
        if (fewest < 2 || 2*most > returnReduce(cores, maxOp<label>()))
        {
            WarningInFunction
                << "Entry 'concurrentDEM on' in " << dict_.name() << " with "
                << Pstream::nProcs() << " processes: a DEM thread beside each"
                << " gas solve needs 2 cores per process, but a process may"
                << " run on " << fewest << " core(s) (its CPU affinity) with"
                << " up to " << most << " processes on its host, so each DEM"
                << " sub-step's exchange waits for threads sharing cores with"
                << " the gas solves: expect it slower than 'concurrentDEM"
                << " off;'.  Give each process 2 cores (mpirun --map-by"
                << " slot:PE=2, or --bind-to none with at most half as many"
                << " processes per host as cores) or set 'concurrentDEM off;'"
                << endl;
        }
    }

    pneuBend::coupling::DecompositionData data;
    data.exchange = &decomposition_->exchange();
    data.departures =
        [this](std::vector<pneuBend::coupling::ParticleDeparture>& out)
        {
            findDepartures(out);
        };
    data.departing =
        [this](std::size_t index, int, std::vector<char>& payload)
        {
            const std::uint64_t id = core_->ids()[index];
            const auto face = departureFace_.find(id);
            const label patchFace =
                face == departureFace_.end() ? -1 : face->second;
            if (face != departureFace_.end())
            {
                departureFace_.erase(face);
            }
            bytePacking::appendBytes(payload, patchFace);
            source_->pack(std::size_t(id), payload);
            const char analysed = analysis_ ? 1 : 0;
            bytePacking::appendBytes(payload, analysed);
            if (analysis_)
            {
                analysis_->pack(std::size_t(id), payload);
            }
            std::vector<label>& cellOfId = tracking_.cellOfId();
            if (id < cellOfId.size())
            {
                cellOfId[id] = -1;
            }
        };
    data.arrived =
        [this]
        (
            std::size_t index, int fromRank, const char* payload,
            std::size_t size
        )
        {
            const char* cursor = payload;
            const char* end = payload + size;
            const std::uint64_t id = core_->ids()[index];
            const double* x = core_->positions() + 3*index;
            label patchFace = -1;
            bytePacking::readBytes(cursor, end, patchFace);
            tracking_.arrive(id, point(x[0], x[1], x[2]), fromRank, patchFace);
            source_->unpack(std::size_t(id), cursor, end);
            char analysed = 0;
            bytePacking::readBytes(cursor, end, analysed);
            if (analysed && analysis_)
            {
                analysis_->unpack(std::size_t(id), cursor, end);
            }
            interpolation_->forget(std::size_t(id));
        };
    // The particles are located (and leave) every interpolationInterval
    // sub-steps: in between a centre may stray past its processor's cells
    // by the distance it covers, bounded by twice maxImpactSpeed per
    // sub-step (the guard's bound on the speeds): the ghost reach covers it
    // (ghostStray_ is set again when the time step is final:
    // setDecompositionNeighbours)
    const cloudDecomposition& decomposition = *decomposition_;
    ghostStray_ = ghostStray();
    data.ghostRanks =
        [&decomposition, this]
        (const double* x, double reach, std::vector<int>& ranks)
        {
            decomposition.ghostRanks(x, reach + ghostStray_, ranks);
        };
    data.injectionRank =
        [&decomposition](const double* x)
        {
            return decomposition.injectionRank(x);
        };
    try
    {
        core_->setDecomposition(data);
    }
    catch (const pneuBend::coupling::CoreError& e)
    {
        FatalIOErrorInFunction(dict_)
            << "In " << dict_.name() << ": " << e.what() << " (parameter "
            << e.parameter() << ")" << exit(FatalIOError);
    }
    Info<< "demCloud " << cloudName_ << ": decomposed over "
        << Pstream::nProcs() << " processors ("
        << decomposition_->processorFaceCount() << " processor faces); each"
        << " owns the particles in its cells, with ghost copies of its"
        << " neighbours' within contact reach"
        << (
               stepping_->concurrent()
             ? "; concurrentDEM: the DEM exchanges on its thread beside the"
               " gas solve (MPI_THREAD_MULTIPLE)"
             : ""
           )
        << endl;
}


Foam::scalar Foam::demCloud::ghostStray() const
{
    return (interpolationInterval_ - 1)*timeStep_*2*maxImpactSpeed_;
}


void Foam::demCloud::setDecompositionNeighbours()
{
    // The ghost reach of a particle i is r_i + r_max + skin (+ the stray):
    // the neighbours are found for twice the largest, from the injector's
    // largest radius and the particles' (manual or restarted); a larger one
    // later stops the run (cloudDecomposition::ghostRanks)
    ghostStray_ = ghostStray();
    scalar maxRadius = core_->maxInjectableRadius();
    for (std::size_t i = 0; i < core_->size(); ++i)
    {
        maxRadius = max(maxRadius, core_->radii()[i]);
    }
    reduce(maxRadius, maxOp<scalar>());
    const scalar reach = 2*(2*maxRadius + core_->skin() + ghostStray_);
    decomposition_->setNeighbourReach(reach);
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = decomposition_->neighbourCount();
    Pstream::gatherList(counts);
    Info<< "demCloud " << cloudName_ << ": the DEM exchanges go between"
        << " neighbour processors only (those within " << reach << " m of a"
        << " processor's cells); neighbours per processor:";
    if (counts.size() <= 32)
    {
        for (const label n : counts)
        {
            Info<< ' ' << n;
        }
    }
    else
    {
        Info<< " " << min(counts) << " to " << max(counts);
    }
    Info<< endl;
}


void Foam::demCloud::findDepartures
(
    std::vector<pneuBend::coupling::ParticleDeparture>& departures
)
{
    // Only at the sub-steps that locate the particles (the drag's refresh):
    // the impulses so far into the cells held (as computeDrag does), then
    // the walk, which stops at a processor face
    locatedInStep_ = false;
    if (!refreshGasVelocity_ || frozen_)
    {
        return;
    }
    const double start = runProfile::wallClock();
    pneuBend::coupling::DEMCore& core = *core_;
    const std::size_t n = core.size();
    // (multiRate: the particles flying free are skipped as in computeDrag;
    // they stay clear of the other processors, FreeFlight.hpp)
    const std::uint8_t* skip = core.externalForceSkips();
    source_->book(core, tracking_.cellOfId(), skip);
    tracking_.locate(n, core.ids(), core.positions(), core.radii(), skip, true);
    locatedInStep_ = true;
    for (const particleTracking::departure& d : tracking_.departures())
    {
        departures.push_back
        (
            pneuBend::coupling::ParticleDeparture{d.index, int(d.proc)}
        );
        departureFace_[core.ids()[d.index]] = d.patchFace;
    }
    transfersSinceReport_ += label(tracking_.departures().size());
    tracking_.clearDepartures();
    const double elapsed = runProfile::wallClock() - start;
    profile_.locateTime += elapsed;
    profile_.locateInNeighbourSearch += elapsed;
}


void Foam::demCloud::reportDecomposition() const
{
    if (!decomposition_)
    {
        return;
    }
    // Particles and ghosts per processor, the transfers and the load
    // imbalance of the DEM and coupling since the last report
    const label nProcs = Pstream::nProcs();
    labelList particles(nProcs, Zero), ghosts(nProcs, Zero);
    scalarList dem(nProcs, Zero);
    particles[Pstream::myProcNo()] = label(core_->size());
    ghosts[Pstream::myProcNo()] = label(core_->ghostCount());
    dem[Pstream::myProcNo()] = profile_.totalWallTime - reportedWallTime_;
    reportedWallTime_ = profile_.totalWallTime;
    reduce(particles, sumOp<labelList>());
    reduce(ghosts, sumOp<labelList>());
    reduce(dem, sumOp<scalarList>());
    const label transfers = returnReduce(transfersSinceReport_, sumOp<label>());
    transfersSinceReport_ = 0;
    // The DEM's exchanges (ghost refreshes, migrations, injection votes)
    const mpiExchange& exchange = decomposition_->exchange();
    const label exchanges = exchange.exchanges() - reportedExchanges_;
    const scalar bytes = returnReduce
    (
        scalar(exchange.bytesSent() - reportedBytes_), sumOp<scalar>()
    );
    const label reductions = exchange.reductions() - reportedReductions_;
    scalarList waits(nProcs, Zero);
    waits[Pstream::myProcNo()] = exchange.seconds() - reportedExchangeTime_;
    reduce(waits, sumOp<scalarList>());
    reportedExchanges_ = exchange.exchanges();
    reportedBytes_ = exchange.bytesSent();
    reportedReductions_ = exchange.reductions();
    reportedExchangeTime_ = exchange.seconds();
    // The load imbalance is that of the work: the wall time less the
    // exchanges, in which a processor waits for the slowest (with the
    // waits every processor's wall time is the slowest's)
    scalarList work(nProcs, Zero);
    forAll(work, proci)
    {
        work[proci] = max(dem[proci] - waits[proci], scalar(0));
    }
    const scalar meanWork = sum(work)/nProcs;
    Info<< "demCloud " << cloudName_ << " decomposition: particles per"
        << " processor " << particles << ", ghosts " << ghosts << "; "
        << transfers << " particles moved between processors since the last"
        << " report, " << exchanges << " exchanges of "
        << bytes/max(exchanges, 1)/1024 << " kB (all processors) and "
        << reductions << " reductions taking " << waits << " s per processor"
        << " (waits included); DEM and coupling wall time per processor "
        << dem << " s, of it work (without the exchanges) " << work
        << " s (load imbalance: slowest/mean work "
        << max(work)/max(meanWork, VSMALL) << ")"
        << endl;
}


pneuBend::dem::MassAccount Foam::demCloud::account() const
{
    pneuBend::dem::MassAccount a = core_->account();
    if (Pstream::parRun())
    {
        // (counts as labels: exact to 2^31 particles per run)
        labelList counts
        ({
            label(a.injectedCount), label(a.exitedCount), label(a.lostCount),
            label(a.inletCount), label(a.inDomainCount)
        });
        scalarList masses
        ({
            a.injectedMass, a.exitedMass, a.lostMass, a.inletMass,
            a.inDomainMass
        });
        reduce(counts, sumOp<labelList>());
        reduce(masses, sumOp<scalarList>());
        a.injectedCount = std::uint64_t(counts[0]);
        a.exitedCount = std::uint64_t(counts[1]);
        a.lostCount = std::uint64_t(counts[2]);
        a.inletCount = std::uint64_t(counts[3]);
        a.inDomainCount = std::uint64_t(counts[4]);
        a.injectedMass = masses[0];
        a.exitedMass = masses[1];
        a.lostMass = masses[2];
        a.inletMass = masses[3];
        a.inDomainMass = masses[4];
    }
    return a;
}


// ************************************************************************* //
