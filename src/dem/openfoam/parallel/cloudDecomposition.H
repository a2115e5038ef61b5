/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::cloudDecomposition

Description
    The DEM cloud over the processors of a decomposed case (mpirun -np N
    pneuBendFoam -parallel): what the DEM core needs to know of the
    decomposition.

    A particle is owned by the processor of the cell holding its centre.
    The DEM core (pneuBendDEM/DomainExchange.hpp, DEMSystem) moves a
    particle with its whole state to the neighbour processor when its cell
    walk leaves through a processor patch face (particleTracking), keeps
    ghost copies of the particles within contact reach of another
    processor's cells, and makes every process inject the same particles
    (each kept by the processor holding its centre).  This class gives it:

      - the process exchange over MPI on its own communicator (mpiExchange.H);
      - ghostRanks: the processors whose cells come within a reach of a
        point, from the processor patch faces of the whole case (gathered
        once; each face bounded by the sphere around its centre through its
        farthest point, so a point within the reach of a processor's cells
        is always within reach + that radius of the face's centre: never a
        missed ghost, a few more than needed) in a uniform bin grid;
      - the neighbour processors (setNeighbourReach): every processor
        that ghostRanks can name for a point within a reach of this
        processor's cells (each cell bounded by the sphere around its centre
        through its farthest point), made symmetric; the DEM's exchanges then
        go between neighbours only (mpiExchange), and ghostRanks stops
        the run if asked for a larger reach than the neighbours were found
        for;
      - injectionRank: the processor of the global inlet face under an
        injection candidate (the candidate lies on the face's normal, in
        its owner cell);
      - globalFaces: a patch's faces over all processors in processor order,
        or in the undecomposed mesh's order (walls, outlets and the inlet are
        given to every process in full, so the DEM's wall, outlets and
        injector are the same everywhere; the inlet's in the serial order,
        so the injector places the serial run's particles).

Usage
    No keywords: demCloud builds it in a parallel run.

SourceFiles
    cloudDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef cloudDecomposition_H
#define cloudDecomposition_H

#include "fvMesh.H"
#include "demCoreBridge.H"
#include "mpiExchange.H"

#include <unordered_map>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class cloudDecomposition Declaration
\*---------------------------------------------------------------------------*/

class cloudDecomposition
{
    // Private Data

        const fvMesh& mesh_;

        mpiExchange exchange_;

        // Processor faces of the whole case (each once)

            //- Centre and bounding radius of each face
            pointField faceCentre_;
            scalarField faceRadius_;
            //- The two processors of each face
            labelList faceRankA_, faceRankB_;
            //- Bin grid of the faces' bounding spheres
            point gridOrigin_;
            scalar binSize_;
            std::unordered_map<long long, std::vector<label>> bins_;

        //- The largest reach of ghostRanks the neighbours cover (0: not
        //  set, all-to-all exchanges)
        scalar neighbourReach_;

        // The injection patch's faces over all processors

            pointField inletCentre_;
            vectorField inletNormal_;
            List<pointField> inletPoints_;
            labelList inletRank_;


    // Private Member Functions

        long long binKey(const label i, const label j, const label k) const;

        void binIndex(const point& p, label ijk[3]) const;

        //- ghostRanks without the check of the reach
        void ghostRanksWithin
        (
            const double* x,
            const double reach,
            std::vector<int>& ranks
        ) const;

        //- globalFaces in the undecomposed mesh's order
        static pneuBend::coupling::FaceSet originalOrderFaces
        (
            const polyPatch& pp,
            const List<pointField>& procPoints,
            const List<faceList>& procFaces,
            const List<labelList>& procOriginal,
            labelList& faceCounts
        );


public:

    // Constructors

        //- Gathers the processor faces of the mesh and the faces of the
        //  injection patch (-1: none)
        cloudDecomposition(const fvMesh& mesh, const label inletPatch);

        cloudDecomposition(const cloudDecomposition&) = delete;
        void operator=(const cloudDecomposition&) = delete;


    // Member Functions

        mpiExchange& exchange()
        {
            return exchange_;
        }

        //- Finds the neighbour processors for ghostRanks' reaches up to
        //  reach (of points up to reach outside this processor's cells) and
        //  makes the exchange use them only (collective)
        void setNeighbourReach(const scalar reach);

        //- The number of neighbour processors (0: not set)
        label neighbourCount() const
        {
            return exchange_.neighbours().size();
        }

        //- Appends the other processors whose cells may come within reach
        //  of x (conservative: see Description)
        void ghostRanks
        (
            const double* x,
            const double reach,
            std::vector<int>& ranks
        ) const;

        //- The processor holding an injection candidate centre x (the
        //  inlet face under it)
        int injectionRank(const double* x) const;

        //- The faces of patch pp over all processors, in processor order;
        //  faceCounts[p]: how many come from processor p.  With
        //  originalOrder, in the undecomposed mesh's order instead (by
        //  decomposePar's faceProcAddressing; processor order, with a
        //  warning, if a processor has none): the injector's area-weighted
        //  choice of a face by a random number then picks the serial run's
        //  face, so the same particles are injected whatever the
        //  decomposition
        static pneuBend::coupling::FaceSet globalFaces
        (
            const polyPatch& pp,
            labelList& faceCounts,
            const bool originalOrder = false
        );

        //- The number of processor patch faces of the case (each once)
        label processorFaceCount() const
        {
            return faceCentre_.size();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
