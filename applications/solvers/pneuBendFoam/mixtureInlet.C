/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "mixtureInlet.H"
#include "fixedValueFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mixtureInlet::mixtureInlet(volVectorField& U, const label patchi)
:
    U_(U),
    patchi_(patchi),
    setFlux_(0),
    factor_(1),
    warned_(false)
{
    if (patchi_ < 0)
    {
        return;
    }
    const fvPatchVectorField& inlet = U_.boundaryField()[patchi_];
    const scalar flux = -gSum(vectorField(inlet) & inlet.patch().Sf());
    if (!returnReduce(inlet.fixesValue() || inlet.empty(), andOp<bool>()) || flux <= 0)
    {
        // (an injection patch without a fixed inflow: a fixed bed's
        // walls; a particle volume that enters there is warned of, once)
        Info<< "coupling voidFraction: the injection patch "
            << inlet.patch().name() << " has no fixed gas inflow (type "
            << inlet.type() << ", volume flux " << flux << " m^3/s): no"
            << " mixture inlet" << nl << endl;
        return;
    }
    setValue_ = inlet;
    setFlux_ = flux;
    Info<< "coupling voidFraction: the inlet " << inlet.patch().name()
        << " fixes the mixture's volume flux " << setFlux_ << " m^3/s"
        << nl << endl;
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::mixtureInlet::apply
(
    const scalar injectedVolume,
    const scalar dt,
    const surfaceScalarField& alphacf
)
{
    if (patchi_ < 0 || setFlux_ <= 0)
    {
        if (injectedVolume > 0 && !warned_)
        {
            warned_ = true;
            WarningInFunction
                << "coupling voidFraction: particles enter (" << injectedVolume
                << " m^3 in the gas step of " << dt << " s) where no inlet"
                << " fixes the gas inflow: their volume pushes the gas"
                << " column (a pressure pulse each such step)" << endl;
        }
        return;
    }
    factor_ = 1 - injectedVolume/(dt*setFlux_);
    if (factor_ <= 0)
    {
        FatalErrorInFunction
            << "coupling voidFraction: the particles injected in the gas step"
            << " of " << dt << " s (" << injectedVolume << " m^3) displace"
            << " more than the inlet's volume flux of the step ("
            << dt*setFlux_ << " m^3): the injection is too dense for a"
            << " gas volume fraction at the inlet" << exit(FatalError);
    }
    U_.boundaryFieldRef()[patchi_] ==
        setValue_*factor_/alphacf.boundaryField()[patchi_];
}


void Foam::mixtureInlet::restore()
{
    if (patchi_ >= 0 && setFlux_ > 0)
    {
        U_.boundaryFieldRef()[patchi_] == setValue_;
    }
}


// ************************************************************************* //
