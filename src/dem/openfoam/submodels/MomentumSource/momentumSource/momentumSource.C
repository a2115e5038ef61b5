/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "momentumSource.H"
#include "bytePacking.H"
#include "dragModel.H"
#include "demCoreBridge.H"
#include "particleTracking.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(momentumSource, 0);
    defineRunTimeSelectionTable(momentumSource, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::momentumSource::momentumSource
(
    const fvMesh& mesh,
    const dictionary& cloudDict
)
:
    mesh_(mesh),
    smoothing_(mesh, cloudDict),
    cellImpulse_(mesh.nCells(), Zero),
    stepParticleImpulse_(Zero),
    cellDragCoefficient_(mesh.nCells(), 0.0),
    pendingParticleImpulse_(Zero),
    undeliveredImpulse_(Zero),
    correctionImpulse_(Zero),
    totalParticleImpulse_(Zero),
    writtenImpulse_
    (
        IOobject
        (
            "particleDragImpulse",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce*dimTime, Zero)
    ),
    maxBalanceError_(0),
    stepCouplingNumber_(0),
    maxCouplingNumber_(0),
    stepWorstCell_(-1)
{
    smoothing_.report();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::momentumSource::beginStep
(
    const pneuBend::coupling::DEMCore& core,
    const std::vector<label>& cellOfId
)
{
    stepWorstCell_ = -1;
    // Into the pending buffers: with concurrentDEM the gas step beside
    // reads the last ones
    pendingCellImpulse_.setSize(mesh_.nCells());
    pendingCellImpulse_ = Zero;
    pendingParticleImpulse_ = Zero;

    // Where each particle starts the step (the path of one flying free)
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    const double* x = core.positions();
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t id = std::size_t(ids[i]);
        growById(id);
        startOfId_[id] = point(x[3*i], x[3*i + 1], x[3*i + 2]);
        startCellOfId_[id] = cellOfId.size() > id ? cellOfId[id] : -1;
        freeOfId_[id] = 0;
    }
}


void Foam::momentumSource::growById(const std::size_t id)
{
    if (bookedOfId_.size() <= id)
    {
        const std::size_t size = max(id + 1, 2*bookedOfId_.size());
        bookedOfId_.resize(size, Zero);
        startOfId_.resize(size, Zero);
        startCellOfId_.resize(size, -1);
        freeOfId_.resize(size, 0);
    }
}


void Foam::momentumSource::growEvaluationsById(const std::size_t id)
{
    if (lastEvaluationOfId_.size() <= id)
    {
        const std::size_t size = max(id + 1, 2*lastEvaluationOfId_.size());
        lastEvaluationOfId_.resize(size, -1);
        integratedCoefficientOfId_.resize(size, 0);
    }
}


void Foam::momentumSource::pack
(
    const std::size_t id,
    std::vector<char>& payload
)
{
    using namespace bytePacking;
    growById(id);
    growEvaluationsById(id);
    for (direction k = 0; k < 3; ++k)
    {
        appendBytes(payload, double(bookedOfId_[id][k]));
    }
    appendBytes(payload, integratedCoefficientOfId_[id]);
    appendBytes(payload, lastEvaluationOfId_[id]);
    bookedOfId_[id] = Zero;
    integratedCoefficientOfId_[id] = 0;
    lastEvaluationOfId_[id] = -1;
}


void Foam::momentumSource::unpack
(
    const std::size_t id,
    const char*& cursor,
    const char* end
)
{
    using namespace bytePacking;
    growById(id);
    growEvaluationsById(id);
    for (direction k = 0; k < 3; ++k)
    {
        double v = 0;
        readBytes(cursor, end, v);
        bookedOfId_[id][k] = v;
    }
    readBytes(cursor, end, integratedCoefficientOfId_[id]);
    readBytes(cursor, end, lastEvaluationOfId_[id]);
    startCellOfId_[id] = -1;
    freeOfId_[id] = 0;
}


void Foam::momentumSource::book
(
    const pneuBend::coupling::DEMCore& core,
    const std::vector<label>& cellOfId,
    const std::uint8_t* skip
)
{
    // The impulse since the last booking came from the drag evaluated in
    // the cell held since the last location (see Description); a particle
    // flying free (skipped) is booked along its path at the step's end
    vectorField& cellImpulse = pendingCellImpulse_;
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    const double* J = core.externalImpulses();
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t id = std::size_t(ids[i]);
        growById(id);
        if (skip && skip[i])
        {
            freeOfId_[id] = 1;
        }
        // (a particle new since the last location has no cell, and no
        // impulse yet)
        const label celli = id < cellOfId.size() ? cellOfId[id] : -1;
        if (freeOfId_[id])
        {
            continue;
        }
        if (celli >= 0)
        {
            const vector impulse(J[3*i], J[3*i + 1], J[3*i + 2]);
            cellImpulse[celli] += impulse - bookedOfId_[id];
            pendingParticleImpulse_ += impulse - bookedOfId_[id];
            bookedOfId_[id] = impulse;
        }
    }
}


void Foam::momentumSource::integrateCoefficients
(
    const pneuBend::coupling::DEMCore& core,
    const dragModel& drag,
    const std::uint8_t* skip,
    const scalar time
)
{
    // Each evaluation's f/|u - v| holds since the particle's last one (a
    // sub-step; a gas step for a particle flying free; none for a new one)
    const std::vector<double>& coefficient = drag.coefficient();
    const std::size_t n = min(core.size(), coefficient.size());
    const std::uint64_t* ids = core.ids();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (skip && skip[i])
        {
            continue;
        }
        const std::size_t id = std::size_t(ids[i]);
        growEvaluationsById(id);
        if (lastEvaluationOfId_[id] >= 0)
        {
            integratedCoefficientOfId_[id] +=
                coefficient[i]*(time - lastEvaluationOfId_[id]);
        }
        lastEvaluationOfId_[id] = time;
    }
}


void Foam::momentumSource::collect
(
    pneuBend::coupling::DEMCore& core,
    const std::vector<pneuBend::dem::RemovedParticle>& removed,
    particleTracking& tracking,
    const bool frozen,
    const scalar dtf,
    const label nPathPoints
)
{
    vectorField& cellImpulse = pendingCellImpulse_;
    vector& stepParticleImpulse = pendingParticleImpulse_;
    const std::vector<label>& cellOfId = tracking.cellOfId();
    for (const pneuBend::dem::RemovedParticle& p : removed)
    {
        const std::size_t id = std::size_t(p.id);
        growById(id);
        const vector impulse
        (
            p.externalImpulse[0], p.externalImpulse[1], p.externalImpulse[2]
        );
        const label celli = cellOfId[p.id];
        if (celli >= 0)
        {
            cellImpulse[celli] += impulse - bookedOfId_[id];
        }
        stepParticleImpulse += impulse - bookedOfId_[id];
        bookedOfId_[id] = Zero;
    }
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    if (frozen)
    {
        const double* F = core.externalForces();
        for (std::size_t i = 0; i < n; ++i)
        {
            const vector impulse(dtf*F[3*i], dtf*F[3*i + 1], dtf*F[3*i + 2]);
            cellImpulse[cellOfId[ids[i]]] += impulse;
            stepParticleImpulse += impulse;
        }
    }

    // The rest since the last location into the end-of-step cells; a
    // particle that flew free over the step (drag at its start and end
    // only): along the straight path from its start to its end, in
    // nPathPoints equal parts, each into the cell of the part's middle
    const double* J = core.externalImpulses();
    const double* x = core.positions();
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t id = std::size_t(ids[i]);
        growById(id);
        const vector impulse
        (
            vector(J[3*i], J[3*i + 1], J[3*i + 2]) - bookedOfId_[id]
        );
        bookedOfId_[id] = Zero;
        stepParticleImpulse += impulse;
        label celli = startCellOfId_[id];
        if (!freeOfId_[id] || celli < 0 || nPathPoints <= 1)
        {
            cellImpulse[cellOfId[id]] += impulse;
            continue;
        }
        const point& start = startOfId_[id];
        const vector path(point(x[3*i], x[3*i + 1], x[3*i + 2]) - start);
        const vector part(impulse/scalar(nPathPoints));
        for (label k = 0; k < nPathPoints; ++k)
        {
            celli = tracking.locate
            (
                start + ((k + 0.5)/scalar(nPathPoints))*path, celli
            );
            cellImpulse[celli] += part;
        }
    }
    core.resetExternalImpulse();
    totalParticleImpulse_ += stepParticleImpulse;
}


void Foam::momentumSource::couplingNumber
(
    const pneuBend::coupling::DEMCore& core,
    const std::vector<label>& cellOfId,
    const dragModel& drag,
    const scalarField& alphac,
    const bool twoWay,
    const bool frozen,
    const scalar dtf,
    const scalar rhoGas
)
{
    // k_i = s(Re_i) f_i/|u - v_i| [kg/s]: the gas's share and the
    // particles' share (frozen particles: none); see Description
    stepCouplingNumber_ = 0;
    scalarField& cellDragCoefficient = pendingDragCoefficient_;
    cellDragCoefficient.setSize(mesh_.nCells());
    cellDragCoefficient = 0;
    pendingCoefficientIds_.clear();
    pendingCoefficients_.clear();
    pendingCoefficientCells_.clear();
    if (!twoWay)
    {
        return;
    }
    scalarField cellCoefficient(mesh_.nCells(), Zero);
    scalarField cellStiffness(mesh_.nCells(), Zero);
    scalarField cellResponse(mesh_.nCells(), Zero);
    const std::vector<double>& coefficient = drag.coefficient();
    const std::size_t n = min(core.size(), coefficient.size());
    const std::uint64_t* ids = core.ids();
    const double* m = core.masses();
    drag.stiffness(n, ids, cellOfId, alphac, stiffness_);
    for (std::size_t i = 0; i < n; ++i)
    {
        const label celli = cellOfId[ids[i]];
        const scalar stiffness = stiffness_[i];
        // K: the particle's f/|u - v| integrated over the sub-steps it
        // spent in the step (integrateCoefficients), per dt_f (frozen: its
        // one evaluation); and its share of K for the semi-implicit
        // correction
        const std::size_t id = std::size_t(ids[i]);
        scalar particleCoefficient = coefficient[i];
        if (!frozen)
        {
            particleCoefficient =
                id < integratedCoefficientOfId_.size()
              ? integratedCoefficientOfId_[id]/dtf : 0;
            if (id < integratedCoefficientOfId_.size())
            {
                integratedCoefficientOfId_[id] = 0;
            }
        }
        cellCoefficient[celli] += particleCoefficient;
        pendingCoefficientIds_.push_back(ids[i]);
        pendingCoefficients_.push_back(particleCoefficient);
        pendingCoefficientCells_.push_back(celli);
        cellStiffness[celli] += stiffness;
        if (!frozen)
        {
            cellResponse[celli] =
                max(cellResponse[celli], dtf*stiffness/m[i]);
        }
    }
    cellDragCoefficient = cellCoefficient;
    // (plain fields: no registered DimensionedField temporaries)
    const scalarField& V = mesh_.V().field();
    scalarField N(mesh_.nCells());
    forAll(N, celli)
    {
        N[celli] =
            dtf*cellStiffness[celli]/(rhoGas*alphac[celli]*V[celli])
          + cellResponse[celli];
    }
    const label worst = findMax(N);
    if (worst >= 0)
    {
        stepCouplingNumber_ = N[worst];
        maxCouplingNumber_ = max(maxCouplingNumber_, stepCouplingNumber_);
        stepWorstCell_ = worst;
    }
}


void Foam::momentumSource::finishStep()
{
    cellImpulse_.swap(pendingCellImpulse_);
    stepParticleImpulse_ = pendingParticleImpulse_;
    cellDragCoefficient_.swap(pendingDragCoefficient_);
    coefficientIds_.swap(pendingCoefficientIds_);
    coefficients_.swap(pendingCoefficients_);
    coefficientCells_.swap(pendingCoefficientCells_);
    writtenImpulse_.primitiveFieldRef() += cellImpulse_;
    totalParticleImpulse_ += correctionImpulse_;
    correctionImpulse_ = Zero;
}


void Foam::momentumSource::resetWrittenImpulse()
{
    writtenImpulse_.primitiveFieldRef() = Zero;
}


void Foam::momentumSource::setLinearisationVelocity
(
    const volVectorField& Ulin
)
{
    linearisationVelocity_ = Ulin.primitiveField();
}


Foam::vector Foam::momentumSource::correctParticles
(
    const volVectorField&,
    const bool
)
{
    return Zero;
}


void Foam::momentumSource::applyCorrections
(
    pneuBend::coupling::DEMCore& core,
    const bool frozen
)
{
    if (correctedIds_.empty())
    {
        return;
    }
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    correctionBuffer_.assign(3*n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t id = std::size_t(ids[i]);
        if (id < correctionOfId_.size())
        {
            const vector& J = correctionOfId_[id];
            correctionBuffer_[3*i] = J.x();
            correctionBuffer_[3*i + 1] = J.y();
            correctionBuffer_[3*i + 2] = J.z();
            correctionOfId_[id] = Zero;
        }
    }
    // Frozen particles are held: they take the impulse unmoved
    if (!frozen)
    {
        core.addImpulses(correctionBuffer_.data());
    }
    // A particle removed since (concurrentDEM: during the DEM step beside
    // the gas step) did not take its share
    for (const std::uint64_t id : correctedIds_)
    {
        undeliveredImpulse_ += correctionOfId_[id];
        correctionOfId_[id] = Zero;
    }
    correctedIds_.clear();
}


namespace
{
    Foam::labelList toLabels(const std::vector<std::uint64_t>& ids)
    {
        Foam::labelList labels(Foam::label(ids.size()));
        forAll(labels, i)
        {
            labels[i] = Foam::label(ids[i]);
        }
        return labels;
    }
}


void Foam::momentumSource::writeLagged(Ostream& os) const
{
    os.writeEntry("laggedCellImpulse", cellImpulse_);
    os.writeEntry("laggedParticleImpulse", stepParticleImpulse_);
    os.writeEntry("laggedDragCoefficient", cellDragCoefficient_);
    // The particles' drag coefficients of the lagged step (their shares of
    // the semi-implicit correction)
    os.writeEntry("laggedCoefficientIds", toLabels(coefficientIds_));
    os.writeEntry("laggedCoefficients", scalarList(coefficients_.begin(), coefficients_.end()));
    os.writeEntry("laggedCoefficientCells", labelList(coefficientCells_.begin(), coefficientCells_.end()));
}


void Foam::momentumSource::writeCorrections(Ostream& os) const
{
    vectorField owed(label(correctedIds_.size()), Zero);
    forAll(owed, i)
    {
        owed[i] = correctionOfId_[std::size_t(correctedIds_[i])];
    }
    os.writeEntry("pendingCorrectionIds", toLabels(correctedIds_));
    os.writeEntry("pendingCorrections", owed);
    os.writeEntry("pendingCorrectionImpulse", correctionImpulse_);
    // The time of each particle's last drag evaluation: its drag coefficient
    // holds from then (integrateCoefficients), across the gas steps
    DynamicList<label> ids;
    DynamicList<scalar> times;
    for (std::size_t id = 0; id < lastEvaluationOfId_.size(); ++id)
    {
        if (lastEvaluationOfId_[id] >= 0)
        {
            ids.append(label(id));
            times.append(lastEvaluationOfId_[id]);
        }
    }
    os.writeEntry("lastDragEvaluationIds", labelList(ids));
    os.writeEntry("lastDragEvaluationTimes", scalarList(times));
}


void Foam::momentumSource::readCorrections(const dictionary& stateDict)
{
    if (!stateDict.found("pendingCorrectionIds"))
    {
        return;
    }
    const labelList ids(stateDict.get<labelList>("pendingCorrectionIds"));
    const vectorField owed(stateDict.get<vectorField>("pendingCorrections"));
    if (ids.size() != owed.size())
    {
        FatalIOErrorInFunction(stateDict)
            << "Entries 'pendingCorrectionIds' (" << ids.size()
            << ") and 'pendingCorrections' (" << owed.size() << ") of "
            << stateDict.name() << " differ in length" << exit(FatalIOError);
    }
    correctedIds_.clear();
    forAll(ids, i)
    {
        const std::size_t id = std::size_t(ids[i]);
        if (correctionOfId_.size() <= id)
        {
            correctionOfId_.resize(id + 1, Zero);
        }
        correctionOfId_[id] += owed[i];
        correctedIds_.push_back(std::uint64_t(ids[i]));
    }
    correctionImpulse_ = stateDict.get<vector>("pendingCorrectionImpulse");
    if (stateDict.found("lastDragEvaluationIds"))
    {
        const labelList evaluated(stateDict.get<labelList>("lastDragEvaluationIds"));
        const scalarList times(stateDict.get<scalarList>("lastDragEvaluationTimes"));
        if (evaluated.size() != times.size())
        {
            FatalIOErrorInFunction(stateDict)
                << "Entries 'lastDragEvaluationIds' (" << evaluated.size()
                << ") and 'lastDragEvaluationTimes' (" << times.size()
                << ") of " << stateDict.name() << " differ in length"
                << exit(FatalIOError);
        }
        forAll(evaluated, i)
        {
            const std::size_t id = std::size_t(evaluated[i]);
            if (lastEvaluationOfId_.size() <= id)
            {
                lastEvaluationOfId_.resize(id + 1, -1);
                integratedCoefficientOfId_.resize(id + 1, 0);
            }
            lastEvaluationOfId_[id] = times[i];
        }
    }
}


void Foam::momentumSource::readLagged(const dictionary& stateDict)
{
    const vectorField impulse(stateDict.get<vectorField>("laggedCellImpulse"));
    const scalarField K(stateDict.get<scalarField>("laggedDragCoefficient"));
    if
    (
        impulse.size() != cellImpulse_.size()
     || K.size() != cellDragCoefficient_.size()
    )
    {
        FatalIOErrorInFunction(stateDict)
            << "Entries 'laggedCellImpulse' (" << impulse.size()
            << ") and 'laggedDragCoefficient' (" << K.size() << ") of "
            << stateDict.name() << " do not fit the mesh ("
            << cellImpulse_.size() << " cells)" << exit(FatalIOError);
    }
    cellImpulse_ = impulse;
    cellDragCoefficient_ = K;
    stepParticleImpulse_ = stateDict.get<vector>("laggedParticleImpulse");
    if (stateDict.found("laggedCoefficientIds"))
    {
        const labelList ids(stateDict.get<labelList>("laggedCoefficientIds"));
        const scalarList coefficients(stateDict.get<scalarList>("laggedCoefficients"));
        const labelList cells(stateDict.get<labelList>("laggedCoefficientCells"));
        coefficientIds_.assign(ids.begin(), ids.end());
        coefficients_.assign(coefficients.begin(), coefficients.end());
        coefficientCells_.assign(cells.begin(), cells.end());
    }
}


void Foam::momentumSource::source
(
    volVectorField& S,
    const bool twoWay
) const
{
    const scalar dtf = mesh_.time().deltaTValue();
    if (twoWay)
    {
        S.primitiveFieldRef() = cellImpulse_/(dtf*mesh_.V());
        smoothing_.smooth(S);
    }
    else
    {
        S.primitiveFieldRef() = Zero;
    }
}


void Foam::momentumSource::checkBalance(const volVectorField& S)
{
    const scalar dtf = mesh_.time().deltaTValue();
    const vector sourceImpulse = gSum(S.primitiveField()*mesh_.V())*dtf;
    // (decomposed: both over all processors)
    const vector particleImpulse =
        returnReduce(stepParticleImpulse_, sumOp<vector>());
    const scalar scale = max(mag(particleImpulse), VSMALL);
    const scalar error = mag(sourceImpulse - particleImpulse)/scale;
    if (mag(particleImpulse) > VSMALL)
    {
        maxBalanceError_ = max(maxBalanceError_, error);
    }
    Info<< "demCloud momentum balance: drag impulse on particles "
        << particleImpulse << " N s, gas source integral "
        << sourceImpulse << " N s, relative difference " << error
        << endl;
}


void Foam::momentumSource::dragCoefficient
(
    volScalarField& K,
    const bool twoWay
) const
{
    if (twoWay)
    {
        K.primitiveFieldRef() = cellDragCoefficient_/mesh_.V();
        smoothing_.smooth(K);
    }
    else
    {
        K.primitiveFieldRef() = Zero;
    }
    K.correctBoundaryConditions();
}


// ************************************************************************* //
