/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::particleTracking

Description
    The mesh cell of every DEM particle, kept by the particle's DEM id.

    Each located particle's cell is updated by a face-crossing walk from its
    last cell: leave through the interior face whose plane the centre lies
    furthest outside of, until no such face is left.  A newly injected
    particle walks from the cell of the last new particle (the injector's
    neighbourhood), the first one from the cell of the inlet face nearest
    the inlet's centre (the global search's cell octree costs more than
    thousands of walks: 1.3e8 instructions on the coarse base case's 3840
    cells, benchmarks/coupledRun/results/kernelSpeed.md); without an inlet
    face here the first one, and a walk that has not settled in 50 moves,
    use one global search (polyMesh::findCell, octree).  A centre
    outside every cell (within the wall triangulation tolerance) keeps its
    last cell.  Every case is counted and reported at the end of the run.
    A particle is never without a cell.

    In a decomposed run the walk stops at the processor's boundary: a centre
    beyond the plane of a processor patch face of its cell (the farthest
    one) has left for the neighbour processor and is listed in departures()
    with that face; the neighbour starts its walk in the face's cell on its
    side (arrive()).

    The particles are located every interpolationInterval DEM sub-steps (the
    demCloud's drag callback), and at once when new; particles flying free
    over the gas step (multiRate) are skipped.

Usage
    No keywords of its own: the cloud calls it (cloudProperties'
    interpolationInterval sets how often).

SourceFiles
    particleTracking.C

\*---------------------------------------------------------------------------*/

#ifndef particleTracking_H
#define particleTracking_H

#include "fvMesh.H"

#include <cstdint>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace pneuBend
{
namespace coupling
{
    class DEMCore;
}
}

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class particleTracking Declaration
\*---------------------------------------------------------------------------*/

class particleTracking
{
public:

    //- A particle found beyond a processor patch face (departures())
    struct departure
    {
        std::size_t index;
        label proc;
        label patchFace;
    };

    //- A particle found beyond a wall or inlet face (outside())
    struct outsideParticle
    {
        std::uint64_t id;
        label patch;
        bool inlet;
        //- Distance of the centre behind the face [m]
        scalar distance;
        point position;
    };


private:

    // Private Data

        const fvMesh& mesh_;

        //- Kind of each patch: 0 other, 1 wall, 2 inlet (setBoundaries),
        //  3 processor
        labelList patchKind_;

        //- The particles (index, neighbour processor, face in the processor
        //  patch) found beyond a processor face since clearDepartures()
        std::vector<departure> departures_;

        //- The processor patch towards each processor (-1: none)
        labelList patchToProc_;

        //- The particles found outside since the last clearOutside()
        std::vector<outsideParticle> outside_;

        //- Cell of each particle by DEM id (-1: none)
        std::vector<label> cellOfId_;

        //- The particles (indices, ascending) located in the last
        //  locate() call
        std::vector<std::uint32_t> refreshed_;

        //- A face of a cell as the walk and the boundary check use it: its
        //  centre, area vector and |area| (copies of the mesh's, so the
        //  plane distance is the same arithmetic on the same values), and
        //  what lies across it
        struct facePlane
        {
            vector centre;
            vector area;
            scalar magArea;
            //- Interior faces: the cell across; boundary faces: the patch
            label across;
            //- Boundary faces: the mesh face; interior faces: whether the
            //  cell owns the face (1) or not (0)
            label faceOrOwned;

            //- Signed distance of x from the face's plane, along the area
            //  vector
            scalar distance(const point& x) const
            {
                return ((x - centre) & area)/magArea;
            }
        };

        //- The faces of cell i, contiguous and in cells()[i]'s order, the
        //  interior ones in planes_[cellPlaneStart_[i]] ..
        //  planes_[cellBoundaryStart_[i] - 1], then the boundary ones up to
        //  planes_[cellPlaneStart_[i + 1] - 1] (the mesh does not move).
        //  Both passes over a cell read one record per face instead of the
        //  cell's face list and four mesh-wide face lists.
        labelList cellPlaneStart_;
        labelList cellBoundaryStart_;
        List<facePlane> planes_;

        // Counters of the run

            label walkMoves_;
            label injectionWalks_;
            label lastNewParticleCell_;
            label globalSearches_;
            label injectionSearches_;
            label outsideKept_;


    // Private Member Functions

        //- The cell containing x by a walk from celli across the faces
        //  that x lies beyond (a global search if it does not settle)
        label walk(const point& x, label celli);

        //- Lists particle id in outside_ if x, of radius r, lies beyond a
        //  wall face of celli by more than r or beyond an inlet face, and
        //  particle index in departures_ if beyond a processor face
        void checkBoundary
        (
            const std::uint64_t id,
            const std::size_t index,
            const point& x,
            const scalar r,
            const label celli
        );


public:

    // Constructors

        //- Construct for the mesh, no particle located yet
        explicit particleTracking(const fvMesh& mesh);

        //- No copy
        particleTracking(const particleTracking&) = delete;
        void operator=(const particleTracking&) = delete;


    // Member Functions

        //- The wall patches and the injection patch (-1: none) whose faces a
        //  particle must not cross (see Description)
        void setBoundaries(const labelList& wallPatches, const label inletPatch);

        //- The particles found beyond a wall or inlet face by locate()
        //  since the last clearOutside()
        const std::vector<outsideParticle>& outside() const
        {
            return outside_;
        }

        void clearOutside()
        {
            outside_.clear();
        }

        //- The particles found beyond a processor face by locate() since
        //  the last clearDepartures()
        const std::vector<departure>& departures() const
        {
            return departures_;
        }

        void clearDepartures()
        {
            departures_.clear();
        }

        //- A particle (id, centre x) arrived from processor proc through
        //  face patchFace of the processor patch between the two: its cell
        //  on this side by a walk from that face's cell
        void arrive
        (
            const std::uint64_t id,
            const point& x,
            const label proc,
            const label patchFace
        );

        //- Cell of point x from the walk starting in celli (-1: a new
        //  particle; see Description)
        label locate(const point& x, label celli);

        //- Locates the n particles (ids, positions x by 3, radii r) not
        //  skipped: all with refreshAll, else only the new ones;
        //  refreshed() lists them; a located particle beyond a wall or
        //  inlet face is listed in outside()
        void locate
        (
            const std::size_t n,
            const std::uint64_t* ids,
            const double* x,
            const double* r,
            const std::uint8_t* skip,
            const bool refreshAll
        );

        //- After the n particles were located in this DEM sub-step (and
        //  reordered, added or removed since): locates the new ones and
        //  lists every one not skipped as refreshed
        void locateNew
        (
            const std::size_t n,
            const std::uint64_t* ids,
            const double* x,
            const double* r,
            const std::uint8_t* skip
        );

        //- Cell of each particle by DEM id (-1: none)
        const std::vector<label>& cellOfId() const
        {
            return cellOfId_;
        }

        std::vector<label>& cellOfId()
        {
            return cellOfId_;
        }

        //- The particles (indices, ascending) located by the last
        //  locate(n, ...): between refreshes only the new ones, mostly
        //  none, so that the interpolation passes over no particle
        const std::vector<std::uint32_t>& refreshed() const
        {
            return refreshed_;
        }

        //- Locates every particle of the core (cellOfId() then holds the
        //  cell of each)
        void locateAll(const pneuBend::coupling::DEMCore& core);

        //- Particle volume per cell volume, each particle's volume in the
        //  cell of its centre (the particles located first)
        scalarField particleVolumeFraction
        (
            const pneuBend::coupling::DEMCore& core
        );

        //- The end-of-run line of the cell tracking's counters
        void writeSummary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
