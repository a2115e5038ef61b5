/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "particleTracking.H"
#include "demCoreBridge.H"
#include "volFields.H"
#include "mathematicalConstants.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleTracking::particleTracking(const fvMesh& mesh)
:
    mesh_(mesh),
    patchKind_(mesh.boundaryMesh().size(), 0),
    patchToProc_(Pstream::nProcs(), -1),
    cellPlaneStart_(mesh.nCells() + 1, 0),
    cellBoundaryStart_(mesh.nCells(), 0),
    planes_(),
    walkMoves_(0),
    injectionWalks_(0),
    lastNewParticleCell_(-1),
    globalSearches_(0),
    injectionSearches_(0),
    outsideKept_(0)
{
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const processorPolyPatch* ppp = isA<processorPolyPatch>(pp);
        if (ppp)
        {
            patchKind_[pp.index()] = 3;
            patchToProc_[ppp->neighbProcNo()] = pp.index();
        }
    }

    // The cells' face records (interior faces first, each group in the
    // cell's face order)
    const cellList& cells = mesh.cells();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const scalarField magSf(mag(Sf));
    const labelList& own = mesh.faceOwner();
    const labelList& nei = mesh.faceNeighbour();
    const label nInternal = mesh.nInternalFaces();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    forAll(cells, celli)
    {
        cellPlaneStart_[celli + 1] = cellPlaneStart_[celli] + cells[celli].size();
    }
    planes_.setSize(cellPlaneStart_.last());
    forAll(cells, celli)
    {
        label k = cellPlaneStart_[celli];
        for (const label facei : cells[celli])
        {
            if (facei < nInternal)
            {
                const bool owned = (own[facei] == celli);
                planes_[k++] = facePlane
                {
                    Cf[facei], Sf[facei], magSf[facei],
                    owned ? nei[facei] : own[facei], label(owned)
                };
            }
        }
        cellBoundaryStart_[celli] = k;
        for (const label facei : cells[celli])
        {
            if (facei >= nInternal)
            {
                planes_[k++] = facePlane
                {
                    Cf[facei], Sf[facei], magSf[facei],
                    patches.whichPatch(facei), facei
                };
            }
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::particleTracking::walk(const point& x, label celli)
{
    for (label move = 0; move < 50; ++move)
    {
        // Interior face whose plane x lies furthest outside of
        scalar worst = 0;
        label exitPlane = -1;
        const label end = cellBoundaryStart_[celli];
        for (label k = cellPlaneStart_[celli]; k < end; ++k)
        {
            const facePlane& f = planes_[k];
            const scalar d = f.distance(x);
            const scalar outside = (f.faceOrOwned ? d : -d);
            if (outside > worst)
            {
                worst = outside;
                exitPlane = k;
            }
        }
        if (exitPlane < 0)
        {
            return celli;
        }
        celli = planes_[exitPlane].across;
        ++walkMoves_;
    }

    // The walk did not settle: one global search
    ++globalSearches_;
    const label found = mesh_.findCell(x);
    if (found >= 0)
    {
        return found;
    }
    ++outsideKept_;
    return celli;
}


void Foam::particleTracking::checkBoundary
(
    const std::uint64_t id,
    const std::size_t index,
    const point& x,
    const scalar r,
    const label celli
)
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    scalar worst = 0;
    label exitPatch = -1;
    scalar worstProcessor = 0;
    label processorFace = -1;
    const label end = cellPlaneStart_[celli + 1];
    for (label k = cellBoundaryStart_[celli]; k < end; ++k)
    {
        const facePlane& f = planes_[k];
        const label patchi = f.across;
        const label kind = patchKind_[patchi];
        if (kind == 0)
        {
            continue;
        }
        // (boundary faces' area vectors point out of the mesh)
        const scalar behind = f.distance(x);
        if (kind == 3)
        {
            if (behind > worstProcessor)
            {
                worstProcessor = behind;
                processorFace = f.faceOrOwned;
            }
            continue;
        }
        const scalar allowed = (kind == 1 ? r : 0);
        if (behind > allowed && behind - allowed > worst)
        {
            worst = behind - allowed;
            exitPatch = patchi;
        }
    }
    if (processorFace >= 0)
    {
        // Left for the neighbour processor (who decides about its walls)
        const processorPolyPatch& pp =
            refCast<const processorPolyPatch>
            (
                patches[patches.whichPatch(processorFace)]
            );
        departures_.push_back
        (
            departure
            {
                index, pp.neighbProcNo(), processorFace - pp.start()
            }
        );
        return;
    }
    if (exitPatch >= 0)
    {
        const scalar allowed = (patchKind_[exitPatch] == 1 ? r : 0);
        outside_.push_back
        (
            outsideParticle
            {
                id, exitPatch, patchKind_[exitPatch] == 2, worst + allowed, x
            }
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleTracking::setBoundaries
(
    const labelList& wallPatches,
    const label inletPatch
)
{
    forAll(patchKind_, patchi)
    {
        if (patchKind_[patchi] != 3)
        {
            patchKind_[patchi] = 0;
        }
    }
    for (const label patchi : wallPatches)
    {
        patchKind_[patchi] = 1;
    }
    if (inletPatch >= 0)
    {
        patchKind_[inletPatch] = 2;
        // The first new particle's walk starts at the inlet's centre face
        const polyPatch& inlet = mesh_.boundaryMesh()[inletPatch];
        if (inlet.size() && lastNewParticleCell_ < 0)
        {
            const vectorField Cf(inlet.faceCentres());
            const scalarField magSf(mag(vectorField(inlet.faceAreas())));
            const point centre = sum(magSf*Cf)/sum(magSf);
            label nearest = 0;
            forAll(Cf, facei)
            {
                if (magSqr(Cf[facei] - centre) < magSqr(Cf[nearest] - centre))
                {
                    nearest = facei;
                }
            }
            lastNewParticleCell_ = inlet.faceCells()[nearest];
        }
    }
}


Foam::label Foam::particleTracking::locate(const point& x, label celli)
{
    if (celli < 0)
    {
        // A new particle: a walk from the cell of the last new particle (the
        // injector's neighbourhood), a global search for the first
        if (lastNewParticleCell_ < 0)
        {
            ++injectionSearches_;
            celli = mesh_.findCell(x);
            if (celli < 0)
            {
                ++outsideKept_;
                celli = mesh_.findNearestCell(x);
            }
            lastNewParticleCell_ = celli;
            return celli;
        }
        ++injectionWalks_;
        celli = walk(x, lastNewParticleCell_);
        lastNewParticleCell_ = celli;
        return celli;
    }
    return walk(x, celli);
}


void Foam::particleTracking::locate
(
    const std::size_t n,
    const std::uint64_t* ids,
    const double* x,
    const double* r,
    const std::uint8_t* skip,
    const bool refreshAll
)
{
    refreshed_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (skip && skip[i])
        {
            continue;
        }
        const std::size_t id = std::size_t(ids[i]);
        if (cellOfId_.size() <= id)
        {
            cellOfId_.resize(max(id + 1, 2*cellOfId_.size()), -1);
        }
        if (refreshAll || cellOfId_[id] < 0)
        {
            const point position(x[3*i], x[3*i + 1], x[3*i + 2]);
            const label celli = locate(position, cellOfId_[id]);
            cellOfId_[id] = celli;
            refreshed_.push_back(std::uint32_t(i));
            checkBoundary(ids[i], i, position, r[i], celli);
        }
    }
}


void Foam::particleTracking::locateNew
(
    const std::size_t n,
    const std::uint64_t* ids,
    const double* x,
    const double* r,
    const std::uint8_t* skip
)
{
    locate(n, ids, x, r, skip, false);
    refreshed_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(skip && skip[i]))
        {
            refreshed_.push_back(std::uint32_t(i));
        }
    }
}


void Foam::particleTracking::arrive
(
    const std::uint64_t id,
    const point& x,
    const label proc,
    const label patchFace
)
{
    const label patchi = proc < patchToProc_.size() ? patchToProc_[proc] : -1;
    if (patchi < 0 || patchFace < 0 || patchFace >= mesh_.boundaryMesh()[patchi].size())
    {
        FatalErrorInFunction
            << "A DEM particle (id " << label(id) << ") arrived from processor "
            << proc << " through face " << patchFace << " of a processor"
            << " patch this processor does not have" << abort(FatalError);
    }
    const std::size_t i = std::size_t(id);
    if (cellOfId_.size() <= i)
    {
        cellOfId_.resize(max(i + 1, 2*cellOfId_.size()), -1);
    }
    const label start = mesh_.boundaryMesh()[patchi].faceCells()[patchFace];
    cellOfId_[i] = walk(x, start);
}


void Foam::particleTracking::locateAll
(
    const pneuBend::coupling::DEMCore& core
)
{
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    const double* x = core.positions();
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t id = std::size_t(ids[i]);
        if (cellOfId_.size() <= id)
        {
            cellOfId_.resize(max(id + 1, 2*cellOfId_.size()), -1);
        }
        const point position(x[3*i], x[3*i + 1], x[3*i + 2]);
        cellOfId_[id] = locate(position, cellOfId_[id]);
    }
}


Foam::scalarField Foam::particleTracking::particleVolumeFraction
(
    const pneuBend::coupling::DEMCore& core
)
{
    // Particle volume into the cell of its centre (the cell the drag uses)
    locateAll(core);
    scalarField alphap(mesh_.nCells(), Zero);
    const std::size_t n = core.size();
    const std::uint64_t* ids = core.ids();
    const double* r = core.radii();
    for (std::size_t i = 0; i < n; ++i)
    {
        alphap[cellOfId_[std::size_t(ids[i])]] +=
            4.0/3.0*constant::mathematical::pi*r[i]*r[i]*r[i];
    }
    alphap /= mesh_.V();
    return alphap;
}


void Foam::particleTracking::writeSummary() const
{
    Info<< "    cell tracking: " << walkMoves_ << " walk moves, "
        << injectionSearches_ << " searches and " << injectionWalks_
        << " walks for new particles, "
        << globalSearches_ << " global searches after a failed walk, "
        << outsideKept_ << " positions outside every cell" << nl;
}


// ************************************************************************* //
