/*---------------------------------------------------------------------------*\
  pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::cellPointTetSearch

Description
    The tetrahedron of a cell that holds a point, for cellPoint
    interpolation, with the cells' tetrahedra decomposed once and a hint
    (the particle's tetrahedron at its last interpolation) tried first.

    OpenFOAM's interpolationCellPoint::interpolate(position, celli)
    decomposes the cell into its tetrahedra (polyMeshTetDecomposition::
    cellTetIndices, a heap-allocated list) at every call and takes the first
    one whose barycentric coordinates of the point are all above -SMALL
    (cellPointWeight::findTetrahedron), or else the nearest one.  Between two
    interpolations a particle moves a small fraction of a cell, so its last
    tetrahedron nearly always still holds it: found() tries the hint with
    the same test and the same arithmetic, then the cell's tetrahedra in
    OpenFOAM's order with the same fall-back to the nearest.  The weights
    and the interpolated value are those of OpenFOAM's search, bit for bit,
    except where two tetrahedra of a cell overlap (warped faces) or touch
    the point to within SMALL, where the hint's tetrahedron is kept.  The
    demCloud debug switch compares every interpolation with OpenFOAM's.

    What tetPointRef::pointToBarycentric and tetIndices::faceTriIs compute
    from the mesh at every call (the face's base point and orientation, the
    matrix of the edges to the fourth vertex, its determinant and inverse)
    is computed once per tetrahedron and stored contiguously (about 120
    bytes per tetrahedron), so a test of the hint is one 3 x 3 product from
    one record instead of a walk through the face, point and cell-centre
    lists; the arithmetic of each query is OpenFOAM's, in its order, so the
    coordinates are the same bit for bit.

Usage
    \verbatim
    cellPointTetSearch search(mesh);
    barycentric weights;
    tetI = search.find(position, celli, tetI, weights);   // tetI: the hint
    const vector Ug =
        interpolator.interpolate(weights, search.tet(tetI));
    \endverbatim

SourceFiles
    cellPointTetSearch.C

\*---------------------------------------------------------------------------*/

#ifndef cellPointTetSearch_H
#define cellPointTetSearch_H

#include "polyMesh.H"
#include "tetIndices.H"
#include "barycentric.H"
#include "triFace.H"
#include "tensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class cellPointTetSearch Declaration
\*---------------------------------------------------------------------------*/

class cellPointTetSearch
{
    // Private data

        const polyMesh& mesh_;

        //- The tetrahedra of cell i are tets_[cellTetStart_[i]] ...
        //  tets_[cellTetStart_[i + 1] - 1], in cellTetIndices' order
        labelList cellTetStart_;
        List<tetIndices> tets_;

        //- What a point's barycentric coordinates in a tetrahedron need:
        //  pointToBarycentric's inverse of the edge matrix (a - d, b - d,
        //  c - d), its fourth vertex d and determinant, and the points of
        //  the cell-point interpolation (faceTriIs) with the cell
        struct tetGeometry
        {
            tensor inverseEdges;
            point fourthVertex;
            scalar determinant;
            triFace facePoints;
            label cell;
        };
        List<tetGeometry> geometry_;


    // Private Member Functions

        //- Whether tetrahedron tetI holds position (cellPointWeight's test);
        //  its barycentric coordinates of position in weights
        bool holds
        (
            const label tetI,
            const point& position,
            const scalar cellVolume,
            barycentric& weights
        ) const;


public:

    // Constructors

        //- Decompose every cell of the mesh (a static mesh)
        explicit cellPointTetSearch(const polyMesh& mesh);

        //- No copy
        cellPointTetSearch(const cellPointTetSearch&) = delete;
        void operator=(const cellPointTetSearch&) = delete;


    // Member Functions

        //- The tetrahedron of celli for position, hint tried first (-1 or
        //  a tetrahedron of another cell: none), and the barycentric
        //  coordinates of position in it
        label find
        (
            const point& position,
            const label celli,
            const label hint,
            barycentric& weights
        ) const;

        //- Tetrahedron tetI
        const tetIndices& tet(const label tetI) const
        {
            return tets_[tetI];
        }

        //- The mesh points of tetrahedron tetI's face triangle, as
        //  tetIndices::faceTriIs gives them (the cell-point interpolation's
        //  points for weights 1, 2, 3)
        const triFace& facePoints(const label tetI) const
        {
            return geometry_[tetI].facePoints;
        }

        //- The cell of tetrahedron tetI (the weight 0 of the interpolation)
        label cell(const label tetI) const
        {
            return geometry_[tetI].cell;
        }

        //- Number of tetrahedra of the mesh
        label size() const
        {
            return tets_.size();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
