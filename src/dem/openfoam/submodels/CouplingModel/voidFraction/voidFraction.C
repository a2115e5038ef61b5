/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "voidFraction.H"
#include "particleTracking.H"
#include "demCoreBridge.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "volMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingModels
{
    defineTypeNameAndDebug(voidFraction, 0);
    addToRunTimeSelectionTable(couplingModel, voidFraction, dictionary);
}
}

const Foam::scalar
Foam::couplingModels::voidFraction::maxParticleFraction = 0.65;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingModels::voidFraction::voidFraction
(
    const fvMesh& mesh,
    const dictionary& cloudDict
)
:
    couplingModel(mesh, cloudDict),
    cappedSteps_(0),
    kernel_(true),
    requestedKernelRadius_(0),
    kernelRadius_(0),
    maxId_(0),
    idsKnown_(false),
    anySeen_(false),
    injectedVolume_(0),
    visitedBy_(mesh.nCells(), 0)
{
    const dictionary* coeffs = cloudDict.findDict("voidFractionCoeffs");
    if (coeffs)
    {
        const word distribution =
            coeffs->getOrDefault<word>("distribution", "kernel");
        if (distribution != "kernel" && distribution != "centre")
        {
            FatalIOErrorInFunction(*coeffs)
                << "Entry 'distribution' in " << coeffs->name() << " is '"
                << distribution << "' (allowed: kernel, centre)"
                << exit(FatalIOError);
        }
        kernel_ = distribution == "kernel";
        if (coeffs->found("kernelRadius"))
        {
            requestedKernelRadius_ = coeffs->get<scalar>("kernelRadius");
            if (!(requestedKernelRadius_ > 0))
            {
                FatalIOErrorInFunction(*coeffs)
                    << "Entry 'kernelRadius' in " << coeffs->name()
                    << " must be > 0 [m] (the smoothing kernel's radius;"
                    << " default twice the largest injectable diameter),"
                    << " found " << requestedKernelRadius_
                    << exit(FatalIOError);
            }
        }
        for (const entry& e : *coeffs)
        {
            if (e.keyword() != "kernelRadius" && e.keyword() != "distribution")
            {
                FatalIOErrorInFunction(*coeffs)
                    << "Unknown entry '" << e.keyword() << "' in "
                    << coeffs->name() << " (allowed: distribution, kernelRadius)"
                    << exit(FatalIOError);
            }
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::couplingModels::voidFraction::kernelRadius
(
    const pneuBend::coupling::DEMCore& core
) const
{
    // The largest distance from a cell centre to one of its points
    const pointField& points = mesh_.points();
    const vectorField& centres = mesh_.cellCentres();
    const labelListList& cellPoints = mesh_.cellPoints();
    scalar reach = 0;
    forAll(cellPoints, celli)
    {
        for (const label pointi : cellPoints[celli])
        {
            reach = max(reach, mag(points[pointi] - centres[celli]));
        }
    }
    reduce(reach, maxOp<scalar>());
    const scalar requested =
        requestedKernelRadius_ > 0
      ? requestedKernelRadius_
      : 4.0*returnReduce(scalar(core.maxInjectableRadius()), maxOp<scalar>());
    const scalar R = max(requested, 2*reach);
    Info<< "voidFraction: particle volume spread over a kernel of radius "
        << R << " m (" << (requestedKernelRadius_ > 0 ? "kernelRadius " : "twice the largest diameter ")
        << requested << " m, cells reach " << reach << " m from their centres)"
        << endl;
    return R;
}


void Foam::couplingModels::voidFraction::spread
(
    const point& x,
    const label celli,
    const scalar volume,
    const label mark,
    scalarField& particleVolume
)
{
    // The cells whose centres lie within R, found through the cell
    // neighbours; the walk passes through cells within R + the cells' reach
    // (approximated by R itself: 2R) so that a cell within R behind one
    // whose centre lies just outside is found
    const vectorField& centres = mesh_.cellCentres();
    const labelListList& cellCells = mesh_.cellCells();
    const scalar R2 = sqr(kernelRadius_);
    const scalar walk2 = 4*R2;
    front_.clear();
    kernelCells_.clear();
    kernelWeights_.clear();
    front_.push_back(celli);
    visitedBy_[celli] = mark;
    scalar sumWeights = 0;
    for (std::size_t k = 0; k < front_.size(); ++k)
    {
        const label c = front_[k];
        const scalar d2 = magSqr(centres[c] - x);
        if (d2 < R2)
        {
            const scalar w = sqr(1 - d2/R2);
            kernelCells_.push_back(c);
            kernelWeights_.push_back(w);
            sumWeights += w;
        }
        for (const label nb : cellCells[c])
        {
            if (visitedBy_[nb] != mark && magSqr(centres[nb] - x) < walk2)
            {
                visitedBy_[nb] = mark;
                front_.push_back(nb);
            }
        }
    }
    if (sumWeights > 0)
    {
        for (std::size_t k = 0; k < kernelCells_.size(); ++k)
        {
            particleVolume[kernelCells_[k]] +=
                volume*kernelWeights_[k]/sumWeights;
        }
    }
    else
    {
        // (a centre outside every cell, kept in its last one)
        particleVolume[celli] += volume;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingModels::voidFraction::updateVoidFraction
(
    particleTracking& tracking,
    const pneuBend::coupling::DEMCore& core
)
{
    if (kernel_ && kernelRadius_ <= 0)
    {
        kernelRadius_ = kernelRadius(core);
    }
    else if (!kernel_ && !idsKnown_)
    {
        Info<< "voidFraction: each particle's volume in the cell of its"
            << " centre (distribution centre)" << endl;
    }
    tracking.locateAll(core);
    const std::vector<label>& cellOfId = tracking.cellOfId();
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    const double* x = core.positions();
    const double* r = core.radii();
    const double* v = core.velocities();
    const scalar t = mesh_.time().value();
    const scalar dt = mesh_.time().deltaTValue();
    scalarField particleVolume(mesh_.nCells(), Zero);
    scalar injected = 0;
    std::uint64_t maxId = maxId_;
    // (ids start at 0: before any particle, every id is new)
    std::uint64_t minEntering = anySeen_ ? maxId_ + 1 : 0;
    for (entering& e : entering_)
    {
        minEntering = std::min(minEntering, e.id);
        e.present = false;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        scalar volume = 4.0/3.0*constant::mathematical::pi*r[i]*r[i]*r[i];
        if (idsKnown_ && ids[i] >= minEntering)
        {
            // (a new particle, or one still entering)
            entering* e = nullptr;
            for (entering& known : entering_)
            {
                if (known.id == ids[i])
                {
                    e = &known;
                }
            }
            if (!e && (!anySeen_ || ids[i] > maxId_))
            {
                const scalar speed =
                    std::sqrt(sqr(v[3*i]) + sqr(v[3*i + 1]) + sqr(v[3*i + 2]));
                // (a slow particle, or one at rest, enters within 10 gas
                // steps)
                entering_.push_back
                (
                    entering{ids[i], t - 0.5*dt, min(2*r[i]/max(speed, SMALL), 10*dt), 0, false}
                );
                e = &entering_.back();
            }
            if (e)
            {
                const scalar s = min(scalar(1), (t - e->seen)/e->entryTime);
                const scalar fraction = s*s*(3 - 2*s);
                injected += volume*(fraction - e->fraction);
                e->fraction = fraction;
                e->present = true;
                volume *= fraction;
            }
        }
        maxId = std::max(maxId, ids[i]);
        if (kernel_)
        {
            spread
            (
                point(x[3*i], x[3*i + 1], x[3*i + 2]),
                cellOfId[std::size_t(ids[i])],
                volume,
                label(i) + 1,
                particleVolume
            );
        }
        else
        {
            particleVolume[cellOfId[std::size_t(ids[i])]] += volume;
        }
    }
    // (the marks must differ from one update to the next: reset them)
    std::fill(visitedBy_.begin(), visitedBy_.end(), 0);
    // The particles that have entered, or left (outlet, processor), are
    // done entering
    std::size_t kept = 0;
    for (const entering& e : entering_)
    {
        if (e.present && e.fraction < 1)
        {
            entering_[kept++] = e;
        }
    }
    entering_.resize(kept);
    injectedVolume_ = returnReduce(injected, sumOp<scalar>());
    // (a particle id is unique over the processors, and the injector's ids
    // grow: the new ones lie above the largest of every processor)
    // (exact as a double below 2^53)
    maxId_ = std::uint64_t(returnReduce(scalar(maxId), maxOp<scalar>()));
    anySeen_ = anySeen_ || returnReduce(n > 0, orOp<bool>());
    idsKnown_ = true;

    scalarField alphap(particleVolume/mesh_.V().field());
    label nCapped = 0;
    forAll(alphap, celli)
    {
        if (alphap[celli] > maxParticleFraction)
        {
            alphap[celli] = maxParticleFraction;
            ++nCapped;
        }
    }
    if (nCapped > 0)
    {
        ++cappedSteps_;
        WarningInFunction
            << nCapped << " cells with a particle volume fraction above "
            << maxParticleFraction << " (capped) at t = "
            << mesh_.time().value() << " s: cells smaller than a few"
            << " particles?" << endl;
    }
    alphac_ = 1.0 - alphap;
}


// ************************************************************************* //
