/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::mixtureInlet

Description
    With coupling voidFraction: the inlet fixes the mixture's volume flux,
    not the gas's.  The inlet's fixed gas velocity U_set (0/U) is read as
    the mixture's: over a gas step in which particles of volume V_inj enter
    (the cloud's injectedVolume()), the gas inflow is Q_set - V_inj/dt,
    Q_set = -sum(U_set . Sf), and the inlet's gas velocity
        U_inlet = U_set (1 - V_inj/(dt Q_set)) / alphacf
    (alphacf: the gas fraction on the inlet faces), so that the gas volume
    flux alphacf U_inlet . Sf plus the particles' volume entering is Q_set.
    Without it the entering volume pushed the incompressible gas column out
    through the outlet within the step: a pressure pulse of about
    rho L V_inj/(A dt^2) (1.2 kPa in base case A,
    benchmarks/speedAccuracy/results/voidFractionSwing.md).

    An injection patch without a fixed inflow (a fixed bed's walls) has no
    mixture inlet; particles entering there are warned of once.

    The inlet keeps U_set in the written fields (restore() before each
    write), so that a restart reads the set value, not the step's.  A
    void-free gas (alphac = 1, nothing displaced) uses none of this.

SourceFiles
    mixtureInlet.C

\*---------------------------------------------------------------------------*/

#ifndef mixtureInlet_H
#define mixtureInlet_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class mixtureInlet Declaration
\*---------------------------------------------------------------------------*/

class mixtureInlet
{
    // Private Data

        volVectorField& U_;

        //- The inlet patch (-1: inactive)
        const label patchi_;

        //- The inlet's velocity as set
        vectorField setValue_;

        //- Q_set [m^3/s] (all processors)
        scalar setFlux_;

        //- The last step's 1 - V_inj/(dt Q_set)
        scalar factor_;

        //- Particles entered without a mixture inlet (warned once)
        bool warned_;


public:

    // Constructors

        //- The inlet patchi of U (-1, or a patch without a fixed inflow:
        //  inactive)
        mixtureInlet(volVectorField& U, const label patchi);

        //- No copy
        mixtureInlet(const mixtureInlet&) = delete;
        void operator=(const mixtureInlet&) = delete;


    // Member Functions

        //- Sets the inlet's gas velocity for a step of dt in which the
        //  volume injectedVolume enters; alphacf the gas fraction on the faces
        void apply
        (
            const scalar injectedVolume,
            const scalar dt,
            const surfaceScalarField& alphacf
        );

        //- The inlet's velocity as set (before writing)
        void restore();

        //- The last step's 1 - V_inj/(dt Q_set)
        scalar factor() const
        {
            return factor_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
