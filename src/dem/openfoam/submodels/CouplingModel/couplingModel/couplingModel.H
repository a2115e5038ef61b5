/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::couplingModel

Description
    Base class of the coupling between the gas and the DEM particles: what
    the particles feel (drag or none) and what the gas gets back (the
    momentum source, the gas volume fraction), and the drag law that
    follows from it by default.

        coupling       drag on the particles   the gas gets      default drag law
        voidFree       yes                     S                 schillerNaumann
        voidFraction   yes                     S, alphac         diFelice
        oneWay         yes                     nothing (S = 0)   schillerNaumann
        none           no                      nothing           -

    alphac is the gas fraction of each cell: 1 but with voidFraction.

Usage
    In constant/cloudProperties:
    \verbatim
    coupling        voidFree;       // voidFree | voidFraction | oneWay | none
    \endverbatim

    \table
        Property | Description                              | Required | Default
        coupling | voidFree, voidFraction, oneWay or none   | yes |
    \endtable

    modelSelection auto may replace the case's coupling at start-up
    (modelSelection/modelSelection.H).

SourceFiles
    couplingModel.C
    couplingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef couplingModel_H
#define couplingModel_H

#include "fvMesh.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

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

class particleTracking;

/*---------------------------------------------------------------------------*\
                       Class couplingModel Declaration
\*---------------------------------------------------------------------------*/

class couplingModel
{
protected:

    // Protected Data

        const fvMesh& mesh_;

        //- Gas volume fraction per cell (1 but with coupling voidFraction)
        scalarField alphac_;


public:

    //- Runtime type information
    TypeName("couplingModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            couplingModel,
            dictionary,
            (
                const fvMesh& mesh,
                const dictionary& cloudDict
            ),
            (mesh, cloudDict)
        );


    // Constructors

        couplingModel(const fvMesh& mesh, const dictionary& cloudDict);

        //- No copy
        couplingModel(const couplingModel&) = delete;
        void operator=(const couplingModel&) = delete;


    // Selectors

        //- The entry coupling of the cloud dictionary, checked
        static word read(const dictionary& cloudDict);

        //- The coupling modelType (read(), or modelSelection's choice)
        static autoPtr<couplingModel> New
        (
            const fvMesh& mesh,
            const dictionary& cloudDict,
            const word& modelType
        );


    //- Destructor
    virtual ~couplingModel() = default;


    // Member Functions

        //- Drag on the particles
        virtual bool drag() const
        {
            return true;
        }

        //- The gas gets the particles' momentum source
        virtual bool twoWay() const = 0;

        //- The particles displace gas (a gas volume fraction)
        virtual bool displacesGas() const
        {
            return false;
        }

        //- The drag law without a dragModel entry
        virtual word defaultDragModel() const
        {
            return "schillerNaumann";
        }

        //- Gas volume fraction per cell
        const scalarField& alphac() const
        {
            return alphac_;
        }

        //- After each DEM step (and at start-up): the gas volume fraction
        //  from the particles in their cells
        virtual void updateVoidFraction
        (
            particleTracking&,
            const pneuBend::coupling::DEMCore&
        )
        {}

        //- Volume of the particles injected since the previous
        //  updateVoidFraction [m^3] (all processors; 0 but with a gas
        //  volume fraction)
        virtual scalar injectedVolume() const
        {
            return 0;
        }

        //- At the state checks: the peak local solids fraction (dictName:
        //  the cloud dictionary's, for the messages)
        virtual void checkRegime
        (
            const scalar,
            const word&
        )
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
