/*---------------------------------------------------------------------------*\
  pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Class
    Foam::modelSelection

Description
    Picks the least model a scene needs (cloudProperties modelSelection
    auto), from the dimensionless numbers of the case at start-up, and
    prints every choice with its reason.  With modelSelection manual (the
    default) the case's own entries stand.

    Regime numbers (from the case: the injection, the inlet's gas flow, the
    mesh's extent):
        mass loading          m_s/m_g, solids over gas mass flow
        solids fraction       alpha = m_s/(rho_p v_inj A) of the injected
                              stream
        collision number      collisions per particle over its passage,
                              N = n pi d^2 (c v_inj) L/v_inj = 6 alpha c L/d
                              (kinetic estimate: number density
                              n = alpha/(pi d^3/6), relative speed c v_inj,
                              path length L = the sum of the mesh's extents)

    Decisions (thresholds in modelSelectionCoeffs):
        coupling        oneWay below oneWayMassLoading (the particles cannot
                        change the gas); voidFraction above
                        voidFractionSolidsFraction (the gas displaced by the
                        particles matters); voidFree otherwise.  dragSource
                        and interpolation are kept.
        particleParticle off below particleContactCollisions collisions per
                        particle (collisions too rare to change the answer;
                        the default keeps them on in every bend of the
                        study, where they set the rope's dispersion)
        multiRate       on below multiRateSolidsFraction (most particles
                        fly free over a gas step)
        timeStep        the largest DEM step that divides the gas step and
                        resolves a Hertz contact at maxImpactSpeed with at
                        least stepsPerContact sub-steps and stays below
                        rayleighFraction of the Rayleigh time

Usage
    In constant/cloudProperties:
    \verbatim
    modelSelection      auto;           // manual (default) | auto
    modelSelectionCoeffs                // optional: the thresholds
    {
        oneWayMassLoading           0.01;
        voidFractionSolidsFraction  0.01;
        particleContactCollisions   0.1;
        collisionRelativeSpeed      0.3;    // c: relative speed / v_inj
        multiRateSolidsFraction     0.01;
        stepsPerContact             30;
        rayleighFraction            0.1;
    }
    \endverbatim

SourceFiles
    modelSelection.C

\*---------------------------------------------------------------------------*/

#ifndef modelSelection_H
#define modelSelection_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class modelSelection
{
public:

    //- The numbers that decide the models
    struct regime
    {
        scalar massLoading;
        scalar solidsFraction;
        scalar collisionNumber;
        scalar pathLength;
        scalar meanDiameter;
    };

private:

        bool automatic_;
        scalar oneWayMassLoading_;
        scalar voidFractionSolidsFraction_;
        scalar particleContactCollisions_;
        scalar collisionRelativeSpeed_;
        scalar multiRateSolidsFraction_;
        scalar stepsPerContact_;
        scalar rayleighFraction_;

public:

    //- Reads modelSelection and modelSelectionCoeffs from the cloud
    //  dictionary (every entry checked)
    explicit modelSelection(const dictionary& cloudDict);

    bool automatic() const
    {
        return automatic_;
    }

    scalar collisionRelativeSpeed() const
    {
        return collisionRelativeSpeed_;
    }

    //- The collision number 6 alpha c L/d
    scalar collisionNumber
    (
        const scalar solidsFraction,
        const scalar pathLength,
        const scalar meanDiameter
    ) const;

    //- Chooses the coupling ("oneWay", "voidFraction" or "voidFree"; the
    //  choice "none" of the case is kept), particle-particle contacts and
    //  multi-rate stepping; prints each choice and its reason
    void select
    (
        const regime& r,
        word& coupling,
        bool& particleParticle,
        bool& multiRate
    ) const;

    //- The DEM step: the largest deltaT/n <= min(contactTime/
    //  stepsPerContact, rayleighFraction rayleighTime); prints it
    scalar selectTimeStep
    (
        const scalar deltaT,
        const scalar contactTime,
        const scalar rayleighTime,
        const scalar maxImpactSpeed
    ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
