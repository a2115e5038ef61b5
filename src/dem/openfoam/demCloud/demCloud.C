/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "demCoreBridge.H"
#include "coreSetup.H"
#include "regimeReport.H"
#include "solidsFractionAverage.H"
#include "cloudAnalysis.H"
#include "dictionaryChecks.H"
#include "modelSelection.H"
#include "cloudDecomposition.H"

#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demCloud, 0);
}

const Foam::word Foam::demCloud::dictName("cloudProperties");

const Foam::Enum<Foam::demCloud::couplingType>
Foam::demCloud::couplingTypeNames
({
    { couplingType::voidFree, "voidFree" },
    { couplingType::voidFraction, "voidFraction" },
    { couplingType::oneWay, "oneWay" },
    { couplingType::none, "none" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCloud::demCloud
(
    const volVectorField& U,
    const scalar rhoGas,
    const scalar muGas,
    const vector& g
)
:
    mesh_(U.mesh()),
    U_(U),
    rhoGas_(rhoGas),
    muGas_(muGas),
    dict_
    (
        IOobject
        (
            dictName,
            U.mesh().time().constant(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    profile_(),
    cloudName_(readCloudName(dict_)),
    timeStep_(0),
    injectionStartTime_(0),
    maxImpactSpeed_(15),
    checkInterval_(100),
    interpolationInterval_(1),
    frozen_(false),
    refreshGasVelocity_(true),
    timeOffset_(U.mesh().time().value()),
    gasSteps_(0),
    stepSubSteps_(0),
    stepExited_(0),
    stepInlet_(0),
    inletPatch_(-1),
    stepFreeFlight_(0),
    tracking_(U.mesh()),
    io_(U.mesh(), cloudName_, dict_),
    locatedInStep_(false),
    ghostStray_(0),
    transfersSinceReport_(0),
    reportedWallTime_(0),
    reportedExchanges_(0),
    reportedBytes_(0),
    reportedReductions_(0),
    reportedExchangeTime_(0)
{
    construct(g);

    // Run analysis (cloudAnalysis/cloudAnalysis.H)
    if (dict_.found("analysis"))
    {
        analysis_.reset
        (
            new cloudAnalysis(mesh_, dict_.subDict("analysis"), *core_)
        );
    }
}


Foam::demCloud::~demCloud()
{
    // (a concurrent DEM step ends before the models it uses)
    stepping_.clear();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::word Foam::demCloud::readCloudName(const dictionary& dict)
{
    dictionaryChecks::checkKeywords
    (
        dict,
        wordList
        ({
            "cloudName", "coupling", "dragModel", "dragSource",
            "interpolation", "timeStep", "injectionStartTime",
            "maxImpactSpeed", "checkInterval", "interpolationInterval",
            "multiRate", "multiRateCoeffs", "modelSelection",
            "modelSelectionCoeffs", "skin", "contactModel", "particle",
            "wall", "voidFreeSolidsFractionLimit", "explicitCouplingLimit",
            "particleParticle", "particleWall", "injection", "outlets",
            "wallPatches", "wallSurface", "triSurfaceCoeffs", "voidFractionCoeffs",
            "sourceSmoothingLength", "debugCell", "debugSource",
            "analysis", "particleMotion", "manualInjection", "concurrentDEM",
            "restartParticles"
        })
    );
    return dict.getOrDefault<word>("cloudName", "demCloud");
}


void Foam::demCloud::readControls()
{
    using namespace dictionaryChecks;
    const dictionary& dict = dict_;

    timeStep_ = readScalarInRange(dict, "timeStep", 0, 1);
    injectionStartTime_ =
        readScalarInRange(dict, "injectionStartTime", 0, GREAT, true);
    maxImpactSpeed_ = dict.found("maxImpactSpeed")
        ? readPositive(dict, "maxImpactSpeed") : 15.0;
    checkInterval_ =
        dict.found("checkInterval") ? readWholeNumber(dict, "checkInterval") : 100;
    if (checkInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'checkInterval' in " << dict.name() << " = "
            << checkInterval_ << " must be >= 1" << exit(FatalIOError);
    }
    interpolationInterval_ =
        dict.found("interpolationInterval")
      ? readWholeNumber(dict, "interpolationInterval") : 1;
    if (interpolationInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interpolationInterval' in " << dict.name() << " = "
            << interpolationInterval_ << " must be >= 1 (DEM sub-steps"
            << " between cell location and gas velocity interpolation;"
            << " 1: every sub-step)" << exit(FatalIOError);
    }
}


void Foam::demCloud::construct(const vector& g)
{
    using namespace pneuBend::coupling;
    const dictionary& dict = dict_;

    // The sub-models of the case's keywords (the coupling and the drag law
    // may still change with modelSelection auto, below)
    const word caseCoupling(couplingModel::read(dict));
    coupling_ = couplingModel::New(mesh_, dict, caseCoupling);
    source_ = momentumSource::New(mesh_, dict);
    frozen_ =
        dict.found("particleMotion")
     && dictionaryChecks::readChoice
        (
            dict, "particleMotion", wordList({"moving", "frozen"})
        ) == "frozen";
    interpolation_ = gasInterpolation::New(mesh_, dict);
    readControls();
    stepping_ = steppingModel::New(*this, dict);

    // Time offset of a restart (core time = runTime - timeOffset_)
    timeOffset_ = io_.readTimeOffset();

    // Core: materials and models, geometry from the mesh, injection
    CoreSettings settings = coreSetup::readSettings(dict, g);
    const labelList wallPatches(coreSetup::wallPatches(mesh_, dict));
    const wordList outletNames(coreSetup::outletNames(dict));
    label inletPatch = -1;
    scalar inletArea = 0;
    const InjectionData injection
    (
        coreSetup::readInjection
        (
            mesh_, dict, injectionStartTime_, timeOffset_, inletPatch,
            inletArea
        )
    );

    coreSetup::checkInjection
    (
        mesh_, dict, wallPatches, outletNames, inletPatch, inletArea,
        injection, settings.particleDensity, injectionStartTime_
    );

    // The numbers that decide the models, and (modelSelection auto) the
    // least model that keeps the answer
    const modelSelection selection(dict);
    const modelSelection::regime regime =
        regimeReport(mesh_, cloudName_, rhoGas_, muGas_).writeStart
        (
            settings.particleDensity, injection, inletPatch, inletArea,
            selection, *coupling_, *source_, dict_.name()
        );
    if (selection.automatic())
    {
        word coupling(caseCoupling);
        selection.select
        (
            regime, coupling, settings.particleParticleContacts,
            settings.multiRate
        );
        if (coupling != caseCoupling)
        {
            coupling_ = couplingModel::New(mesh_, dict, coupling);
        }
    }
    drag_ = dragModel::New
    (
        dict, coupling_->defaultDragModel(), rhoGas_, muGas_
    );

    try
    {
        core_.reset(new DEMCore(settings));
    }
    catch (const CoreError& e)
    {
        FatalIOErrorInFunction(dict)
            << "In " << dict.name() << ": " << e.what()
            << " (parameter " << e.parameter() << ")" << exit(FatalIOError);
    }
    List<labelList> wallFaceCounts;
    coreSetup::addGeometry
    (
        *core_, mesh_, dict, wallPatches, outletNames, inletPatch, injection,
        wallFaceCounts
    );
    // (decomposed: before any particle is added; demCloudParallel.C)
    decompose(inletPatch);

    if (selection.automatic())
    {
        const pneuBend::dem::TimeStepReport limits =
            core_->checkTimeStep(timeStep_, maxImpactSpeed_);
        timeStep_ = selection.selectTimeStep
        (
            mesh_.time().deltaTValue(), limits.contactTime,
            limits.rayleighTime, maxImpactSpeed_
        );
    }
    checkTimeStep(wallPatches, outletNames, inletPatch, inletArea, injection);

    core_->setForceCallback([this](double) { this->computeDrag(); });
    tracking_.setBoundaries(wallPatches, inletPatch);
    inletPatch_ = inletPatch;

    // Manual injection (a fresh start only: a restart has them in demState)
    coreSetup::addManualInjection
    (
        *core_, mesh_, dict, cloudName_, io_.restart()
    );
    Info<< "demCloud " << cloudName_ << ": dragSource " << source_->type()
        << ", particleMotion " << (frozen_ ? "frozen" : "moving") << endl;

    io_.readState
    (
        *core_, tracking_.cellOfId(), source_->totalParticleImpulse(),
        [this](const dictionary& stateDict)
        {
            // dragSource semiImplicit: the corrections not yet taken
            source_->readCorrections(stateDict);
            // concurrentDEM: the lagged step's source, for an exact restart
            if (stepping_->readLagged(stateDict))
            {
                source_->readLagged(stateDict);
                Info<< "demCloud " << cloudName_ << ": concurrentDEM"
                    << " restart with the lagged DEM step's source" << endl;
            }
        }
    );
    coupling_->updateVoidFraction(tracking_, *core_);
    wear_.reset(new wallWear(mesh_, wallPatches));
    if (Pstream::parRun())
    {
        wear_->setGlobalFaceCounts(wallFaceCounts);
        setDecompositionNeighbours();
    }
}


void Foam::demCloud::computeDrag()
{
    pneuBend::coupling::DEMCore& core = *core_;
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    const double* x = core.positions();
    double* f = core.externalForces();
    drag_->reset(n);

    // The cell of each particle and the gas velocity there: every
    // interpolationInterval sub-steps, and at once for a new particle
    // (multi-rate stepping: particles flying free need no drag until the
    // last sub-step of the gas step)
    const double locateStart = runProfile::wallClock();
    const std::uint8_t* skip = core.externalForceSkips();
    if (locatedInStep_)
    {
        // Decomposed: booked and located before the step's rebuild
        // (findDepartures); the particles new since then
        tracking_.locateNew(n, ids, x, core.radii(), skip);
        locatedInStep_ = false;
    }
    else
    {
        if (refreshGasVelocity_ && !frozen_)
        {
            // The impulse of the drag evaluated in the cells held so far
            // (momentumSource.H: the source where the particle went)
            source_->book(core, tracking_.cellOfId(), skip);
        }
        tracking_.locate(n, ids, x, core.radii(), skip, refreshGasVelocity_);
    }
    const double dragStart = runProfile::wallClock();
    profile_.locateTime += dragStart - locateStart;

    // The drag law at every call, with the particle's current velocity
    if (coupling_->drag())
    {
        interpolation_->interpolate
        (
            n, ids, x, tracking_.refreshed(), tracking_.cellOfId()
        );
        drag_->force
        (
            n, ids, skip, tracking_.cellOfId(),
            interpolation_->gasVelocityOfId(), core.velocities(),
            core.radii(), coupling_->alphac(), f
        );
        if (!frozen_)
        {
            source_->integrateCoefficients(core, *drag_, skip, core.time());
        }
    }
    else
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!(skip && skip[i]))
            {
                f[3*i] = f[3*i + 1] = f[3*i + 2] = 0;
            }
        }
    }
    profile_.dragTime += runProfile::wallClock() - dragStart;
}


Foam::label Foam::demCloud::subSteps() const
{
    const scalar dtf = mesh_.time().deltaTValue();
    const label nSub = label(std::round(dtf/timeStep_));
    if (nSub < 1 || mag(nSub*timeStep_ - dtf) > 1e-6*dtf)
    {
        FatalIOErrorInFunction(dict_)
            << "The gas time step " << dtf << " s is not an integer multiple"
            << " of 'timeStep' " << timeStep_ << " s in " << dict_.name()
            << " (deltaT/timeStep = " << dtf/timeStep_ << ")"
            << exit(FatalIOError);
    }
    return nSub;
}


void Foam::demCloud::prepareGasVelocity()
{
    const double start = runProfile::wallClock();
    profile_.stepStart = start;
    // (the cellPoint interpolator registers its point field: on this
    // thread)
    interpolation_->prepare(stepping_->stepGasVelocity());
    // (semiImplicit: the particles' share of the implicit part of the last
    // gas step, momentumSource.H)
    source_->applyCorrections(*core_, frozen_);
    drag_->resetStep();
    stepLost_.clear();
    source_->beginStep(*core_, tracking_.cellOfId());
    demError_.clear();
    const double setup = runProfile::wallClock() - start;
    profile_.sourceTime += setup;
    profile_.setupTime += setup;
}


void Foam::demCloud::advanceParticles(const label nSub)
{
    // No OpenFOAM output, error, registered field or demand-driven mesh
    // data here: with concurrentDEM this runs beside the gas solve (the
    // mesh's demand-driven data are built at construction).  A failure is
    // kept in demError_ for finishStep().
    const scalar dtf = mesh_.time().deltaTValue();
    const scalar dtSub = dtf/nSub;

    // Frozen particles: no DEM step; the drag of the fixed particles once
    // per gas step (booked as f dt_f)
    if (frozen_)
    {
        refreshGasVelocity_ = true;
        computeDrag();
    }
    try
    {
        if (!frozen_)
        {
            core_->beginOuterStep(dtSub, nSub);
            stepFreeFlight_ = core_->freeFlightCount();
        }
        for (label k = 0; k < nSub && !frozen_; ++k)
        {
            // Fresh gas velocities at the first sub-step of the gas step,
            // every interpolationInterval sub-steps, and at the last (the
            // cells the impulses go to)
            refreshGasVelocity_ =
                k % interpolationInterval_ == 0 || k == nSub - 1;
            core_->step(dtSub);
            if (!tracking_.outside().empty())
            {
                removeOutside();
            }
        }
        if (!frozen_)
        {
            core_->endOuterStep();
        }
    }
    catch (const std::exception& e)
    {
        std::ostringstream message;
        message<< "DEM step failed at t = " << core_->time() + timeOffset_
            << " s: " << e.what();
        demError_ = message.str();
        return;
    }
    const double sourceStart = runProfile::wallClock();

    // The step's drag impulse into the particles' cells (a removed
    // particle's: into its last cell)
    const std::vector<pneuBend::dem::RemovedParticle> removed =
        core_->takeRemoved();
    std::vector<label>& cellOfId = tracking_.cellOfId();
    source_->collect
    (
        *core_, removed, tracking_, frozen_, dtf,
        (nSub + interpolationInterval_ - 1)/interpolationInterval_
    );
    stepExited_ = 0;
    stepInlet_ = 0;
    for (const pneuBend::dem::RemovedParticle& p : removed)
    {
        cellOfId[p.id] = -1;
        if (p.outlet >= 0)
        {
            ++stepExited_;
        }
        else if (p.outlet == pneuBend::dem::RemovedParticle::inlet)
        {
            ++stepInlet_;
        }
        else
        {
            std::ostringstream lost;
            lost<< "Particle " << p.id << " lost at t = "
                << mesh_.time().value() << " s, position ("
                << p.position[0] << ' ' << p.position[1] << ' '
                << p.position[2] << "): " << p.reason;
            stepLost_.push_back(lost.str());
        }
    }
    source_->couplingNumber
    (
        *core_, cellOfId, *drag_, coupling_->alphac(), coupling_->twoWay(),
        frozen_, dtf, rhoGas_
    );
    stepSubSteps_ = nSub;
    const double stepEnd = runProfile::wallClock();
    profile_.sourceTime += stepEnd - sourceStart;
    profile_.stepWallTime = stepEnd - profile_.stepStart;
}


void Foam::demCloud::removeOutside()
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    for (const particleTracking::outsideParticle& p : tracking_.outside())
    {
        std::ostringstream reason;
        reason.precision(6);
        if (p.inlet)
        {
            reason<< "left back through the inlet patch "
                << patches[p.patch].name() << " (centre " << p.distance
                << " m beyond its face)";
        }
        else
        {
            reason<< "left the mesh through wall patch "
                << patches[p.patch].name() << " (centre " << p.distance
                << " m behind its face, more than the particle's radius)";
        }
        core_->removeOutside(p.id, p.inlet, reason.str());
    }
    tracking_.clearOutside();
}


void Foam::demCloud::finishStep()
{
    const Time& runTime = mesh_.time();
    const scalar dtf = runTime.deltaTValue();
    const double finishStart = runProfile::wallClock();
    interpolation_->clear();
    if (!demError_.empty())
    {
        FatalErrorInFunction
            << demError_.c_str() << exit(FatalError);
    }
    source_->finishStep();
    stepping_->stepFinished();
    for (const std::string& lost : stepLost_)
    {
        // (decomposed: every processor reports its own)
        if (Pstream::parRun())
        {
            Pout<< "--> FOAM Warning: " << lost.c_str() << endl;
        }
        else
        {
            WarningInFunction << lost.c_str() << endl;
        }
    }
    if (Pstream::parRun())
    {
        reduce(stepInlet_, sumOp<label>());
        reduce(stepExited_, sumOp<label>());
    }
    if (stepInlet_)
    {
        Info<< "demCloud " << cloudName_ << ": " << stepInlet_
            << " particle(s) left back through the inlet at t = "
            << runTime.value() << " s (removed, counted in the mass account)"
            << endl;
    }
    source_->checkCouplingNumber
    (
        *core_, tracking_.cellOfId(), coupling_->alphac(), rhoGas_,
        dict_.name()
    );
    coupling_->updateVoidFraction(tracking_, *core_);
    profile_.sourceTime += runProfile::wallClock() - finishStart;

    const label nSub = stepSubSteps_;
    profile_.stepWallTime += runProfile::wallClock() - finishStart;
    profile_.totalWallTime += profile_.stepWallTime;
    profile_.totalSimulatedTime += dtf;
    ++gasSteps_;

    const pneuBend::dem::MassAccount a = account();
    Info<< "demCloud " << cloudName_ << ": " << a.inDomainCount
        << " in domain, " << a.injectedCount << " injected, "
        << a.exitedCount << " exited, " << a.lostCount << " lost, "
        << a.inletCount << " back through the inlet; "
        << nSub << " DEM sub-steps, "
        << profile_.stepWallTime/(1e3*dtf)
        << " s wall time per simulated ms; max Re "
        << returnReduce(drag_->stepMaxReynolds(), maxOp<scalar>())
        << ", coupling number "
        << returnReduce(source_->stepCouplingNumber(), maxOp<scalar>())
        << (stepFreeFlight_ ? "; " + std::to_string(stepFreeFlight_) + " in free flight" : std::string()).c_str()
        << nl
        << "demCloud mass: injected " << a.injectedMass << " kg = in domain "
        << a.inDomainMass << " + exited " << a.exitedMass << " + lost "
        << a.lostMass << " + back through the inlet " << a.inletMass
        << " (difference "
        << a.injectedMass - a.inDomainMass - a.exitedMass - a.lostMass
         - a.inletMass
        << " kg)" << endl;

    const double analysisStart = runProfile::wallClock();
    if (analysis_)
    {
        analysis_->update(tracking_.cellOfId());
    }
    wear_->add(*core_);

    if (gasSteps_ % checkInterval_ == 0)
    {
        coreSetup::checkDelivery(*core_, dict_, cloudName_, false);
        reportDecomposition();
        const pneuBend::dem::StateDiagnosis diagnosis = core_->checkState();
        if (!diagnosis.healthy)
        {
            FatalErrorInFunction
                << "Unhealthy DEM state at t = " << runTime.value() << " s:"
                << nl << diagnosis.summary().c_str() << nl
                << "    (reduce 'timeStep' in " << dict_.name()
                << " or check the materials)" << exit(FatalError);
        }

        // The regime from the state: the peak local solids fraction
        // decides whether the coupling is adequate
        // (decomposed: collective, on every processor alike)
        if (returnReduce(core_->size() > 0, orOp<bool>()))
        {
            if (!solidsAverage_)
            {
                // (for the largest particle: injected, or of the state)
                scalar maxRadius = core_->maxInjectableRadius();
                for (std::size_t i = 0; i < core_->size(); ++i)
                {
                    maxRadius = max(maxRadius, core_->radii()[i]);
                }
                reduce(maxRadius, maxOp<scalar>());
                solidsAverage_.reset
                (
                    new solidsFractionAverage(mesh_, maxRadius, cloudName_)
                );
            }
            const scalarField alphap
            (
                tracking_.particleVolumeFraction(*core_)
            );
            const scalar peak =
                regimeReport(mesh_, cloudName_, rhoGas_, muGas_).writeState
                (
                    alphap, solidsAverage_->average(alphap)
                );
            coupling_->checkRegime(peak, dict_.name());
        }
        writeProfile();
    }
    const double finishEnd = runProfile::wallClock();
    profile_.analysisTime += finishEnd - analysisStart;
    profile_.stepMainThreadTime += finishEnd - finishStart;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::demCloud::present(const fvMesh& mesh)
{
    // A decomposed case keeps constant/cloudProperties in the undecomposed
    // case's constant/ (decomposePar copies no dictionaries into
    // processor*/constant), where a parallel run reads its global
    // dictionaries from: a case with a cloud must never run without it
    const Time& runTime = mesh.time();
    return
        isFile(runTime.constantPath()/dictName)
     || (
            Pstream::parRun()
         && isFile(runTime.globalPath()/runTime.constant()/dictName)
        );
}


Foam::demCloud::couplingType Foam::demCloud::coupling() const
{
    return couplingTypeNames[coupling_->type()];
}


void Foam::demCloud::evolve()
{
    const label nSub = subSteps();
    prepareGasVelocity();
    advanceParticles(nSub);
    finishStep();
}


bool Foam::demCloud::concurrent() const
{
    return stepping_->concurrent();
}


void Foam::demCloud::startEvolve()
{
    stepping_->start();
}


void Foam::demCloud::finishEvolve()
{
    stepping_->finish();
}


void Foam::demCloud::setMomentumSource(volVectorField& S)
{
    source_->source(S, coupling_->twoWay());
    if (debug == 2)
    {
        // Test: a fixed force density in one cell
        const label celli = mesh_.findCell(dict_.get<point>("debugCell"));
        S[celli] = dict_.get<vector>("debugSource");
    }
    S.correctBoundaryConditions();
    if (debug)
    {
        const scalarField magS(mag(S.primitiveField()));
        const label cs = findMax(magS);
        const scalarField magU(mag(U_.primitiveField()));
        const label cu = findMax(magU);
        Info<< "demCloud debug: max |S| " << magS[cs] << " in cell " << cs
            << " at " << mesh_.C()[cs] << " V " << mesh_.V()[cs]
            << " U " << U_[cs] << "; max |U| " << magU[cu] << " in cell "
            << cu << " at " << mesh_.C()[cu] << endl;
    }
    if (coupling_->twoWay())
    {
        source_->checkBalance(S);
    }
}


bool Foam::demCloud::semiImplicit() const
{
    return source_->semiImplicit();
}


bool Foam::demCloud::sourceSmoothed() const
{
    return source_->smoothing().active();
}


void Foam::demCloud::setVoidFraction(volScalarField& alphac) const
{
    alphac.primitiveFieldRef() = coupling_->alphac();
    alphac.correctBoundaryConditions();
}


Foam::scalar Foam::demCloud::injectedVolume() const
{
    return coupling_->injectedVolume();
}


void Foam::demCloud::setDragCoefficient(volScalarField& K)
{
    source_->dragCoefficient(K, coupling_->twoWay());
    source_->setLinearisationVelocity(dragVelocity());
}


Foam::vector Foam::demCloud::correctParticles(const volVectorField& U)
{
    // (inside the solver's gas time: its smoothing is booked on its own
    // line, addSolverTimes takes it out)
    const scalar smoothingBefore = source_->smoothing().seconds();
    const vector correction = source_->correctParticles(U, coupling_->twoWay());
    profile_.smoothingInGasTime +=
        source_->smoothing().seconds() - smoothingBefore;
    return correction;
}


const Foam::volVectorField& Foam::demCloud::dragVelocity() const
{
    return stepping_->dragVelocity();
}


// ************************************************************************* //
