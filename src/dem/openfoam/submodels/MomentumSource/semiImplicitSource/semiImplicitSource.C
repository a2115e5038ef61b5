/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "semiImplicitSource.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace momentumSources
{
    defineTypeNameAndDebug(semiImplicitSource, 0);
    addToRunTimeSelectionTable
    (
        momentumSource,
        semiImplicitSource,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::momentumSources::semiImplicitSource::semiImplicitSource
(
    const fvMesh& mesh,
    const dictionary& cloudDict
)
:
    momentumSource(mesh, cloudDict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::momentumSources::semiImplicitSource::correctParticles
(
    const volVectorField& U,
    const bool twoWay
)
{
    // The gas took S - K u^n + K u^(n+1): beyond S, K (u^(n+1) - u^n) per
    // cell, which each particle of the cell owes by its share of K
    vector total(Zero);
    if (!twoWay || linearisationVelocity_.size() != U.size())
    {
        return total;
    }
    const scalar dtf = mesh_.time().deltaTValue();
    // The change of the gas velocity the implicit part took, smoothed as K
    // was: the gas took sum_c K_c du_c V_c with K smoothed, which is
    // sum_i f_i/|u - v_i| (smoothed du) at particle i's cell (the smoothing
    // is symmetric, sourceSmoothing), so each particle owes its share of
    // the smoothed du
    vectorField change(U.primitiveField() - linearisationVelocity_);
    if (smoothing_.active())
    {
        volVectorField du
        (
            IOobject
            (
                "semiImplicitVelocityChange",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedVector(dimVelocity, Zero)
        );
        du.primitiveFieldRef() = change;
        smoothing_.smooth(du);
        change = du.primitiveField();
    }
    for (std::size_t k = 0; k < coefficientIds_.size(); ++k)
    {
        const label celli = coefficientCells_[k];
        const vector J = (coefficients_[k]*dtf)*change[celli];
        const std::size_t id = std::size_t(coefficientIds_[k]);
        if (correctionOfId_.size() <= id)
        {
            correctionOfId_.resize(max(id + 1, 2*correctionOfId_.size()), Zero);
        }
        correctionOfId_[id] += J;
        correctedIds_.push_back(coefficientIds_[k]);
        total += J;
    }
    // (into the run's total at the next finishStep: with concurrentDEM the
    // DEM thread adds its own meanwhile)
    correctionImpulse_ += total;
    return total;
}


void Foam::momentumSources::semiImplicitSource::reportCouplingNumber
(
    const scalar,
    const scalar,
    const word&
) const
{
    Info<< " (dragSource semiImplicit: stable at any N)" << nl;
}


// ************************************************************************* //
