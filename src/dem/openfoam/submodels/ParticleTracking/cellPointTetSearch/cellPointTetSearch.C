/*---------------------------------------------------------------------------*\
  pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "cellPointTetSearch.H"
#include "cellPointWeight.H"
#include "polyMeshTetDecomposition.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cellPointTetSearch::cellPointTetSearch(const polyMesh& mesh)
:
    mesh_(mesh),
    cellTetStart_(mesh.nCells() + 1, 0),
    tets_(),
    geometry_()
{
    const faceList& faces = mesh.faces();
    const cellList& cells = mesh.cells();
    forAll(cells, celli)
    {
        label nTets = 0;
        for (const label facei : cells[celli])
        {
            nTets += faces[facei].size() - 2;
        }
        cellTetStart_[celli + 1] = cellTetStart_[celli] + nTets;
    }
    tets_.setSize(cellTetStart_.last());
    forAll(cells, celli)
    {
        const List<tetIndices> cellTets =
            polyMeshTetDecomposition::cellTetIndices(mesh, celli);
        label tetI = cellTetStart_[celli];
        for (const tetIndices& tetIs : cellTets)
        {
            tets_[tetI++] = tetIs;
        }
    }
    // pointToBarycentric's matrix, determinant and inverse, per tetrahedron
    geometry_.setSize(tets_.size());
    forAll(tets_, tetI)
    {
        const tetPointRef t = tets_[tetI].tet(mesh);
        const vector e0(t.a() - t.d());
        const vector e1(t.b() - t.d());
        const vector e2(t.c() - t.d());
        const tensor edges
        (
            e0.x(), e1.x(), e2.x(),
            e0.y(), e1.y(), e2.y(),
            e0.z(), e1.z(), e2.z()
        );
        tetGeometry& g = geometry_[tetI];
        g.determinant = det(edges);
        g.inverseEdges =
            (mag(g.determinant) < SMALL ? tensor::zero : inv(edges, g.determinant));
        g.fourthVertex = t.d();
        g.facePoints = tets_[tetI].faceTriIs(mesh);
        g.cell = tets_[tetI].cell();
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::cellPointTetSearch::holds
(
    const label tetI,
    const point& position,
    const scalar cellVolume,
    barycentric& weights
) const
{
    // cellPointWeight::findTetrahedron's test: a non-degenerate tetrahedron
    // and barycentric coordinates all above -tol (tol = SMALL)
    const scalar tol = cellPointWeight::tol;
    // tetrahedron::pointToBarycentric with its matrix's inverse stored
    const tetGeometry& g = geometry_[tetI];
    const scalar det = g.determinant;
    if (mag(det) < SMALL)
    {
        weights = barycentric(0.25, 0.25, 0.25, 0.25);
    }
    else
    {
        const vector res = g.inverseEdges & (position - g.fourthVertex);
        weights[0] = res.x();
        weights[1] = res.y();
        weights[2] = res.z();
        weights[3] = 1 - cmptSum(res);
    }
    if (mag(det/cellVolume) > tol)
    {
        const scalar u = weights[0];
        const scalar v = weights[1];
        const scalar w = weights[2];
        return
            u + tol > 0 && v + tol > 0 && w + tol > 0 && u + v + w < 1 + tol;
    }
    return false;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::cellPointTetSearch::find
(
    const point& position,
    const label celli,
    const label hint,
    barycentric& weights
) const
{
    const label first = cellTetStart_[celli];
    const label end = cellTetStart_[celli + 1];
    const scalar cellVolume = mesh_.cellVolumes()[celli];

    if (hint >= first && hint < end && holds(hint, position, cellVolume, weights))
    {
        return hint;
    }
    for (label tetI = first; tetI < end; ++tetI)
    {
        if (tetI != hint && holds(tetI, position, cellVolume, weights))
        {
            return tetI;
        }
    }

    // No tetrahedron holds the point (it lies just outside the cell): the
    // nearest one, and the coordinates there without the determinant check
    scalar nearestDistance = VGREAT;
    label nearest = first;
    for (label tetI = first; tetI < end; ++tetI)
    {
        const scalar distance =
            tets_[tetI].tet(mesh_).nearestPoint(position).distance();
        if (distance < nearestDistance)
        {
            nearestDistance = distance;
            nearest = tetI;
        }
    }
    weights = tets_[nearest].tet(mesh_).pointToBarycentric(position);
    return nearest;
}


// ************************************************************************* //
