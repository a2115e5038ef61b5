/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::wallWear

Description
    The wall wear map of the cloud: volScalarFields whose wall-patch values
    are, per unit face area and accumulated over the run (read back on a
    restart),
        wallImpacts         particle-wall impacts [1/m^2]
        wallImpactEnergy    normal kinetic energy brought at onset,
                            1/2 m vn^2 [J/m^2]
        wallNormalWork      work of the normal contact force [J/m^2]
        wallTangentialWork  work of the tangential contact force [J/m^2]
    (pneuBendDEM/Results.hpp, WallFaceWear), written at the case's write times
    (AUTO_WRITE); ParaView shows them on the wall patch.  The core's wear of
    every wall face since the last gas step is added after each DEM step.
    With wallSurface bendGeometry or triSurface (coreSetup.H) each contact
    counts on the wall face nearest its point; a contact with no wall face
    within the search reach is reported in a warning (its wear is missing).
    In a decomposed run every processor's core holds the wall faces of all
    processors (a contact near a processor boundary records its wear on the
    nearest face whoever owns it); the wear is summed over the processors
    and each takes its own faces' share.

Usage
    No keywords: the wall patches are the cloud's wallPatches.

SourceFiles
    wallWear.C

\*---------------------------------------------------------------------------*/

#ifndef wallWear_H
#define wallWear_H

#include "volFields.H"
#include "PtrList.H"

#include <cstdint>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace pneuBend
{
namespace coupling
{
    class DEMCore;
}
namespace dem
{
    struct WallFaceWear;
}
}

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class wallWear Declaration
\*---------------------------------------------------------------------------*/

class wallWear
{
    // Private Data

        const fvMesh& mesh_;

        //- The wall patches given to the core, in its face order
        const labelList wallPatches_;

        //- wallImpacts, wallImpactEnergy, wallNormalWork,
        //  wallTangentialWork
        PtrList<volScalarField> fields_;

        //- Contacts without a wall face already reported
        std::uint64_t unmappedReported_;

        //- Decomposed run: the faces of each wall patch from each
        //  processor (the core holds every processor's wall faces, in
        //  patch then processor order); empty in serial
        List<labelList> globalFaceCounts_;


    // Private Member Functions

        //- add() of a decomposed run
        void addDecomposed
        (
            const std::vector<pneuBend::dem::WallFaceWear>& wear,
            std::uint64_t unmapped
        );


public:

    // Constructors

        //- Creates (or, on a restart, reads) the fields
        wallWear(const fvMesh& mesh, const labelList& wallPatches);

        //- No copy
        wallWear(const wallWear&) = delete;
        void operator=(const wallWear&) = delete;


    // Member Functions

        //- Adds the core's wall wear since the last call (decomposed: the
        //  sum over the processors of their wear on this one's faces)
        void add(pneuBend::coupling::DEMCore& core);

        //- Decomposed run: how many faces of each wall patch each
        //  processor gave the core (coreSetup::addGeometry)
        void setGlobalFaceCounts(const List<labelList>& faceCounts)
        {
            globalFaceCounts_ = faceCounts;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
