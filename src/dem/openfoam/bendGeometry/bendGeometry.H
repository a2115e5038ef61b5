/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::bendGeometry

Description
    The pipe of system/bendGeometryDict (the entries the adapter needs: D,
    RbyD, LhByD, LvByD, cornerLengthByD), read once with the ranges and the
    defaults of applications/utilities/pneuBendMesh/bendGeometry.py, the
    module that defines the geometry and its conventions:
        horizontal pipe axis y = z = 0 from the inlet x = -Lh; R > 0: bend
        centre (0, R, 0), vertical pipe axis x = R up to y = R + Lv;
        R = 0: the mitre, axes meeting at the origin on the plane x + y = 0.
    Used by cloudAnalysis (bend angles, cross-sections) and by coreSetup
    (wallSurface bendGeometry: the DEM's exact wall).

Usage
    system/bendGeometryDict:
    \table
        Property        | Description                          | Required | Default
        D               | pipe diameter [m], > 0                    | no | 0.05
        RbyD            | bend radius / D: 0 (mitre) or > 0.5       | no | 1
        LhByD           | horizontal pipe length / D, > 0           | no | 10
        LvByD           | vertical pipe length / D, > 0             | no | 20
        cornerLengthByD | mitre: bend-half zone length / D, > 0     | no | 1
    \endtable
    (the mesh entries are pneuBendMesh's and are not read here)

SourceFiles
    bendGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef bendGeometry_H
#define bendGeometry_H

#include "objectRegistry.H"
#include "point.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class bendGeometry
{
public:

    // Public data [m]

        scalar D;
        //- Pipe radius D/2
        scalar r;
        //- Bend radius RbyD*D (0: mitre)
        scalar R;
        scalar Lh;
        scalar Lv;
        //- Mitre: length of each bend-half zone along its axis
        scalar Lc;
        bool mitre;
        //- Where it was read (for messages)
        fileName source;


    // Constructors

        //- Read system/bendGeometryDict of the case of obr
        explicit bendGeometry(const objectRegistry& obr);


    // Member Functions

        //- Distance along the pipe axis from the inlet [m] of the axial
        //  position of p: x + Lh in the horizontal pipe, Lh + R theta in the
        //  bend (theta = atan2(x, R - y)), Lh + R pi/2 + y - R in the
        //  vertical pipe; the mitre: x + Lh before the mitre plane
        //  (x + y < 0), Lh + y after it.  Total length axialLength().
        scalar axialDistance(const point& p) const;

        //- Length of the pipe axis, inlet to outlet [m]
        scalar axialLength() const;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
