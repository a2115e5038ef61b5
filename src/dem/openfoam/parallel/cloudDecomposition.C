/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "cloudDecomposition.H"
#include "processorPolyPatch.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"
#include "ListListOps.H"
#include "labelIOList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudDecomposition::cloudDecomposition
(
    const fvMesh& mesh,
    const label inletPatch
)
:
    mesh_(mesh),
    exchange_(),
    gridOrigin_(Zero),
    binSize_(1),
    neighbourReach_(0)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const pointField& points = mesh.points();
    const label myProc = Pstream::myProcNo();

    // This processor's processor faces towards higher ranks (each face of
    // the case once)
    List<pointField> procCentres(Pstream::nProcs());
    List<scalarField> procRadii(Pstream::nProcs());
    List<labelList> procOther(Pstream::nProcs());
    {
        DynamicList<point> c;
        DynamicList<scalar> r;
        DynamicList<label> other;
        for (const polyPatch& pp : patches)
        {
            const processorPolyPatch* ppp = isA<processorPolyPatch>(pp);
            if (!ppp || ppp->neighbProcNo() < myProc)
            {
                continue;
            }
            forAll(pp, facei)
            {
                const face& f = pp[facei];
                const point centre = f.centre(points);
                scalar radius = 0;
                for (const label pointi : f)
                {
                    radius = max(radius, mag(points[pointi] - centre));
                }
                c.append(centre);
                r.append(radius);
                other.append(ppp->neighbProcNo());
            }
        }
        procCentres[myProc] = c;
        procRadii[myProc] = r;
        procOther[myProc] = other;
    }
    Pstream::gatherList(procCentres);
    Pstream::scatterList(procCentres);
    Pstream::gatherList(procRadii);
    Pstream::scatterList(procRadii);
    Pstream::gatherList(procOther);
    Pstream::scatterList(procOther);

    faceCentre_ =
        ListListOps::combine<pointField>(procCentres, accessOp<pointField>());
    faceRadius_ =
        ListListOps::combine<scalarField>(procRadii, accessOp<scalarField>());
    faceRankB_ =
        ListListOps::combine<labelList>(procOther, accessOp<labelList>());
    faceRankA_.setSize(faceRankB_.size());
    {
        label k = 0;
        forAll(procOther, proci)
        {
            for (label j = 0; j < procOther[proci].size(); ++j)
            {
                faceRankA_[k++] = proci;
            }
        }
    }

    // Bins of about twice the largest face radius
    if (faceCentre_.size())
    {
        boundBox bb(faceCentre_, false);
        gridOrigin_ = bb.min();
        binSize_ = max(2*max(faceRadius_), SMALL);
        forAll(faceCentre_, facei)
        {
            const scalar r = faceRadius_[facei];
            label lo[3], hi[3];
            binIndex(faceCentre_[facei] - vector(r, r, r), lo);
            binIndex(faceCentre_[facei] + vector(r, r, r), hi);
            for (label i = lo[0]; i <= hi[0]; ++i)
            for (label j = lo[1]; j <= hi[1]; ++j)
            for (label k = lo[2]; k <= hi[2]; ++k)
            {
                bins_[binKey(i, j, k)].push_back(facei);
            }
        }
    }

    // The injection patch over all processors
    if (inletPatch >= 0)
    {
        const polyPatch& pp = patches[inletPatch];
        List<pointField> centres(Pstream::nProcs());
        List<vectorField> normals(Pstream::nProcs());
        List<List<pointField>> facePoints(Pstream::nProcs());
        centres[myProc] = pp.faceCentres();
        normals[myProc] = pp.faceNormals();
        facePoints[myProc].setSize(pp.size());
        forAll(pp, facei)
        {
            facePoints[myProc][facei] = pp[facei].points(points);
        }
        Pstream::gatherList(centres);
        Pstream::scatterList(centres);
        Pstream::gatherList(normals);
        Pstream::scatterList(normals);
        Pstream::gatherList(facePoints);
        Pstream::scatterList(facePoints);
        DynamicList<label> rank;
        forAll(centres, proci)
        {
            for (label j = 0; j < centres[proci].size(); ++j)
            {
                rank.append(proci);
            }
        }
        inletRank_.transfer(rank);
        inletCentre_ =
            ListListOps::combine<pointField>(centres, accessOp<pointField>());
        inletNormal_ =
            ListListOps::combine<vectorField>(normals, accessOp<vectorField>());
        inletPoints_ =
            ListListOps::combine<List<pointField>>
            (
                facePoints, accessOp<List<pointField>>()
            );
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

long long Foam::cloudDecomposition::binKey
(
    const label i,
    const label j,
    const label k
) const
{
    // (offset so that bins just below the origin stay distinct)
    const long long m = 1 << 20;
    return ((static_cast<long long>(i) + m)*2*m + (j + m))*2*m + (k + m);
}


void Foam::cloudDecomposition::binIndex(const point& p, label ijk[3]) const
{
    for (direction d = 0; d < 3; ++d)
    {
        ijk[d] = label(std::floor((p[d] - gridOrigin_[d])/binSize_));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cloudDecomposition::setNeighbourReach(const scalar reach)
{
    // A point x within `reach` outside a cell lies within reach + the cell's
    // radius of its centre, and ghostRanks(x, r <= reach) names faces within
    // r + their radius of x: so ghostRanks(centre, 2 reach + cell radius)
    // names every processor it can name for such a point
    neighbourReach_ = reach;
    const pointField& points = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    const vectorField& centres = mesh_.cellCentres();
    std::vector<int> ranks;
    // (the size bounded below: GCC warns of a negative one otherwise)
    boolList named(max(Pstream::nProcs(), 1), false);
    forAll(centres, celli)
    {
        scalar radius = 0;
        for (const label pointi : cellPoints[celli])
        {
            radius = max(radius, mag(points[pointi] - centres[celli]));
        }
        const point& c = centres[celli];
        const double x[3] = {c.x(), c.y(), c.z()};
        ranks.clear();
        ghostRanksWithin(x, 2*reach + radius, ranks);
        for (const int p : ranks)
        {
            named[p] = true;
        }
    }
    // Symmetric: a processor that names this one is a neighbour too
    List<boolList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = named;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    labelList neighbours;
    forAll(all, p)
    {
        if (p != Pstream::myProcNo() && (named[p] || all[p][Pstream::myProcNo()]))
        {
            neighbours.append(p);
        }
    }
    exchange_.setNeighbours(neighbours);
}


void Foam::cloudDecomposition::ghostRanks
(
    const double* x,
    const double reach,
    std::vector<int>& ranks
) const
{
    if (neighbourReach_ > 0 && reach > neighbourReach_)
    {
        FatalErrorInFunction
            << "A DEM ghost reach of " << reach << " m (particle radii, the"
            << " skin and the stray between two locations) exceeds the "
            << neighbourReach_ << " m the neighbour processors were found for"
            << " at the start of the run (from the largest radius then and the"
            << " injector's): a particle larger than twice the injection's"
            << " largest?" << exit(FatalError);
    }
    ghostRanksWithin(x, reach, ranks);
}


void Foam::cloudDecomposition::ghostRanksWithin
(
    const double* x,
    const double reach,
    std::vector<int>& ranks
) const
{
    if (faceCentre_.empty())
    {
        return;
    }
    const point p(x[0], x[1], x[2]);
    const label myProc = Pstream::myProcNo();
    label lo[3], hi[3];
    binIndex(p - vector(reach, reach, reach), lo);
    binIndex(p + vector(reach, reach, reach), hi);
    const std::size_t first = ranks.size();
    for (label i = lo[0]; i <= hi[0]; ++i)
    for (label j = lo[1]; j <= hi[1]; ++j)
    for (label k = lo[2]; k <= hi[2]; ++k)
    {
        const auto bin = bins_.find(binKey(i, j, k));
        if (bin == bins_.end())
        {
            continue;
        }
        for (const label facei : bin->second)
        {
            const scalar d = reach + faceRadius_[facei];
            if (magSqr(p - faceCentre_[facei]) > d*d)
            {
                continue;
            }
            for (const label proci : {faceRankA_[facei], faceRankB_[facei]})
            {
                bool listed = proci == myProc;
                for (std::size_t n = first; n < ranks.size() && !listed; ++n)
                {
                    listed = ranks[n] == proci;
                }
                if (!listed)
                {
                    ranks.push_back(int(proci));
                }
            }
        }
    }
}


int Foam::cloudDecomposition::injectionRank(const double* x) const
{
    // The inlet face whose fan triangles, projected along the face normal,
    // hold x's projection; the nearest face centre if none does (a point
    // on an edge shared by two processors' faces)
    const point p(x[0], x[1], x[2]);
    label best = -1;
    scalar bestDistance = GREAT;
    forAll(inletCentre_, facei)
    {
        const point& c = inletCentre_[facei];
        const vector& n = inletNormal_[facei];
        const point q = p - ((p - c) & n)*n;
        const pointField& pts = inletPoints_[facei];
        bool inside = false;
        forAll(pts, k)
        {
            const point& a = pts[k];
            const point& b = pts[(k + 1) % pts.size()];
            const scalar s1 = ((a - c) ^ (q - c)) & n;
            const scalar s2 = ((b - a) ^ (q - a)) & n;
            const scalar s3 = ((c - b) ^ (q - b)) & n;
            if
            (
                (s1 >= 0 && s2 >= 0 && s3 >= 0)
             || (s1 <= 0 && s2 <= 0 && s3 <= 0)
            )
            {
                inside = true;
                break;
            }
        }
        if (inside)
        {
            return int(inletRank_[facei]);
        }
        const scalar d = magSqr(q - c);
        if (d < bestDistance)
        {
            bestDistance = d;
            best = facei;
        }
    }
    return best >= 0 ? int(inletRank_[best]) : 0;
}


pneuBend::coupling::FaceSet Foam::cloudDecomposition::originalOrderFaces
(
    const polyPatch& pp,
    const List<pointField>& procPoints,
    const List<faceList>& procFaces,
    const List<labelList>& procOriginal,
    labelList& faceCounts
)
{
    // (processor, face) of every face, by its undecomposed label
    DynamicList<label> original, proc, local;
    forAll(procFaces, proci)
    {
        forAll(procFaces[proci], facei)
        {
            original.append(procOriginal[proci][facei]);
            proc.append(proci);
            local.append(facei);
        }
    }
    labelList order;
    sortedOrder(original, order);
    pneuBend::coupling::FaceSet fs;
    faceCounts.setSize(Pstream::nProcs());
    faceCounts = 0;
    for (const label k : order)
    {
        const face& f = procFaces[proc[k]][local[k]];
        std::vector<int> labels(f.size());
        forAll(f, j)
        {
            const point& pt = procPoints[proc[k]][f[j]];
            labels[j] = int(fs.points.size()/3);
            fs.points.push_back(pt.x());
            fs.points.push_back(pt.y());
            fs.points.push_back(pt.z());
        }
        fs.faces.push_back(labels);
        ++faceCounts[proc[k]];
    }
    fs.facePatch.assign(fs.faces.size(), pp.index());
    return fs;
}


pneuBend::coupling::FaceSet Foam::cloudDecomposition::globalFaces
(
    const polyPatch& pp,
    labelList& faceCounts,
    const bool originalOrder
)
{
    const label myProc = Pstream::myProcNo();
    List<pointField> procPoints(Pstream::nProcs());
    List<faceList> procFaces(Pstream::nProcs());
    List<labelList> procOriginal(Pstream::nProcs());
    procPoints[myProc] = pp.localPoints();
    procFaces[myProc] = pp.localFaces();
    bool haveOriginal = false;
    if (originalOrder)
    {
        // decomposePar's faceProcAddressing: 1 + the face's label in the
        // undecomposed mesh (negative: flipped)
        const polyMesh& mesh = pp.boundaryMesh().mesh();
        const labelIOList addressing
        (
            IOobject
            (
                "faceProcAddressing",
                mesh.facesInstance(),
                polyMesh::meshSubDir,
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE,
                false
            )
        );
        haveOriginal = addressing.size() == mesh.nFaces();
        if (haveOriginal)
        {
            procOriginal[myProc].setSize(pp.size());
            forAll(pp, facei)
            {
                procOriginal[myProc][facei] =
                    mag(addressing[pp.start() + facei]) - 1;
            }
        }
    }
    Pstream::gatherList(procPoints);
    Pstream::scatterList(procPoints);
    Pstream::gatherList(procFaces);
    Pstream::scatterList(procFaces);
    if (originalOrder)
    {
        reduce(haveOriginal, andOp<bool>());
        if (!haveOriginal)
        {
            WarningInFunction
                << "Patch " << pp.name() << ": no faceProcAddressing on every"
                << " processor (a mesh not from decomposePar?): its faces in"
                << " processor order, so the injected particles depend on the"
                << " decomposition" << endl;
        }
        else
        {
            Pstream::gatherList(procOriginal);
            Pstream::scatterList(procOriginal);
            return originalOrderFaces(pp, procPoints, procFaces, procOriginal, faceCounts);
        }
    }

    pneuBend::coupling::FaceSet fs;
    faceCounts.setSize(Pstream::nProcs());
    label pointOffset = 0;
    forAll(procPoints, proci)
    {
        for (const point& pt : procPoints[proci])
        {
            fs.points.push_back(pt.x());
            fs.points.push_back(pt.y());
            fs.points.push_back(pt.z());
        }
        for (const face& f : procFaces[proci])
        {
            std::vector<int> labels(f.size());
            forAll(f, k)
            {
                labels[k] = int(f[k] + pointOffset);
            }
            fs.faces.push_back(labels);
        }
        faceCounts[proci] = procFaces[proci].size();
        pointOffset += procPoints[proci].size();
    }
    fs.facePatch.assign(fs.faces.size(), pp.index());
    return fs;
}


// ************************************************************************* //
