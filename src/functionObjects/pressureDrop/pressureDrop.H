/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::pressureDrop

Group
    grpPneuBendFunctionObjects

Description
    Writes the gas pressure drop between two patches (inlet and outlet of
    the conveying line) over time, in pascals, in two forms:

    - static:       dp = rho (<p>_in - <p>_out)
    - piezometric:  dp* = rho (<p - g.x>_in - <p - g.x>_out)
                        = dp + rho g.(<x>_out - <x>_in)

    where <> is the area average over a patch and p the kinematic pressure
    of an incompressible solver (or, with rho rhoInf 1, a static pressure in
    pascals).  The static drop includes the gas's hydrostatic head, rho |g| H
    over the rise H of the line (about 12 Pa for 1 m of air); the
    piezometric drop excludes it and is the frictional plus bend loss.

    Output: postProcessing/<name>/<startTime>/pressureDrop.dat with the
    columns  time  p_in  p_out  dp  dp_piezometric  hydrostaticHead
    (all in Pa).

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        pressureDrop
        {
            type            pressureDrop;
            libs            ("libpneuBendFunctionObjects.so");
            writeControl    timeStep;
            writeInterval   1;

            inlet           inlet;
            outlet          outlet;
            rho             rhoInf;
            rhoInf          1.225;
        }
    }
    \endverbatim

    \table
        Property   | Description                               | Required | Default
        type       | pressureDrop                              | yes |
        inlet      | name of the upstream patch                | no  | inlet
        outlet     | name of the downstream patch              | no  | outlet
        p          | name of the pressure field                | no  | p
        rho        | rhoInf (kinematic p) or none (p in Pa)    | no  | rhoInf
        rhoInf     | gas density [kg/m^3]                      | if rho rhoInf |
    \endtable

    Gravity is read from constant/g when present (zero otherwise).

SourceFiles
    pressureDrop.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_pressureDrop_H
#define functionObjects_pressureDrop_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class pressureDrop Declaration
\*---------------------------------------------------------------------------*/

class pressureDrop
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- Index of the upstream patch
        label inletPatchi_;

        //- Index of the downstream patch
        label outletPatchi_;

        //- Name of the pressure field
        word pName_;

        //- Factor from the pressure field to pascals (rhoInf, or 1)
        scalar pressureToPascal_;

        //- Gravitational acceleration [m/s^2]
        vector gravity_;


    // Private Member Functions

        //- Index of the named patch, with an error naming the entry
        label patchIndex(const dictionary& dict, const word& key) const;

        //- Area average of the pressure field and of g.x over a patch
        void patchAverages
        (
            const label patchi,
            scalar& pressure,
            scalar& gravityPotential
        ) const;

        //- No copy construct
        pressureDrop(const pressureDrop&) = delete;

        //- No copy assignment
        void operator=(const pressureDrop&) = delete;


protected:

        //- Output file header
        virtual void writeFileHeader(Ostream& os) const;


public:

    //- Runtime type information
    TypeName("pressureDrop");


    // Constructors

        //- Construct from Time and dictionary
        pressureDrop
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~pressureDrop() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Nothing to compute between writes
        virtual bool execute();

        //- Write the pressure drop
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
