/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "wallWear.H"
#include "demCoreBridge.H"
#include "calculatedFvPatchFields.H"
#include "surfaceFields.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallWear::wallWear(const fvMesh& mesh, const labelList& wallPatches)
:
    mesh_(mesh),
    wallPatches_(wallPatches),
    unmappedReported_(0)
{
    const wordList names
    ({
        "wallImpacts", "wallImpactEnergy", "wallNormalWork",
        "wallTangentialWork"
    });
    const dimensionSet perArea(dimless/dimArea);
    const dimensionSet energyPerArea(dimEnergy/dimArea);
    fields_.setSize(names.size());
    forAll(names, i)
    {
        fields_.set
        (
            i,
            new volScalarField
            (
                IOobject
                (
                    names[i],
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::READ_IF_PRESENT,
                    IOobject::AUTO_WRITE
                ),
                mesh_,
                dimensionedScalar(i == 0 ? perArea : energyPerArea, Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::wallWear::addDecomposed
(
    const std::vector<pneuBend::dem::WallFaceWear>& wear,
    std::uint64_t unmapped
)
{
    const label nProcs = Pstream::nProcs();
    label nGlobal = 0;
    for (const labelList& counts : globalFaceCounts_)
    {
        nGlobal += sum(counts);
    }
    // The four sums of every global face, summed over the processors (a
    // processor that recorded nothing yet sends zeros)
    scalarList sums(4*nGlobal, Zero);
    if (label(wear.size()) == nGlobal)
    {
        for (label i = 0; i < nGlobal; ++i)
        {
            sums[4*i] = scalar(wear[i].impacts);
            sums[4*i + 1] = wear[i].impactEnergy;
            sums[4*i + 2] = wear[i].normalWork;
            sums[4*i + 3] = wear[i].tangentialWork;
        }
    }
    else if (!wear.empty())
    {
        FatalErrorInFunction
            << "Internal: the core's wear has " << wear.size() << " faces, the"
            << " wall patches " << nGlobal << " over the processors"
            << abort(FatalError);
    }
    reduce(sums, sumOp<scalarList>());
    label totalUnmapped = label(unmapped);
    reduce(totalUnmapped, sumOp<label>());
    if (totalUnmapped > label(unmappedReported_))
    {
        WarningInFunction
            << totalUnmapped - label(unmappedReported_) << " particle-wall"
            << " contact(s) (contact-steps) had no wall face within the"
            << " search reach of their contact point: their wear is not in"
            << " the wear fields (" << totalUnmapped << " in the run)" << endl;
        unmappedReported_ = std::uint64_t(totalUnmapped);
    }

    label offset = 0;
    forAll(wallPatches_, k)
    {
        const label patchi = wallPatches_[k];
        const labelList& counts = globalFaceCounts_[k];
        label mine = offset;
        for (label proci = 0; proci < Pstream::myProcNo(); ++proci)
        {
            mine += counts[proci];
        }
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        forAll(magSf, facei)
        {
            for (label f = 0; f < 4; ++f)
            {
                fields_[f].boundaryFieldRef()[patchi][facei] +=
                    sums[4*(mine + facei) + f]/magSf[facei];
            }
        }
        for (label proci = 0; proci < nProcs; ++proci)
        {
            offset += counts[proci];
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallWear::add(pneuBend::coupling::DEMCore& core)
{
    std::vector<pneuBend::dem::WallFaceWear> wear = core.takeWallWear();
    std::uint64_t unmapped = core.unmappedWearContacts();
    if (Pstream::parRun())
    {
        addDecomposed(wear, unmapped);
        return;
    }
    if (unmapped > unmappedReported_)
    {
        WarningInFunction
            << unmapped - unmappedReported_ << " particle-wall contact(s)"
            << " (contact-steps) had no wall face within the search reach of"
            << " their contact point: their wear is not in the wear fields ("
            << unmapped << " in the run; the wall surface is farther from the"
            << " mesh's wall faces than a particle radius + skin?)" << endl;
        unmappedReported_ = unmapped;
    }
    if (wear.empty())
    {
        return;
    }
    std::size_t corei = 0;
    for (const label patchi : wallPatches_)
    {
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        scalarField& impacts = fields_[0].boundaryFieldRef()[patchi];
        scalarField& energy = fields_[1].boundaryFieldRef()[patchi];
        scalarField& normalWork = fields_[2].boundaryFieldRef()[patchi];
        scalarField& tangentialWork = fields_[3].boundaryFieldRef()[patchi];
        forAll(magSf, facei)
        {
            const pneuBend::dem::WallFaceWear& w = wear[corei++];
            impacts[facei] += scalar(w.impacts)/magSf[facei];
            energy[facei] += w.impactEnergy/magSf[facei];
            normalWork[facei] += w.normalWork/magSf[facei];
            tangentialWork[facei] += w.tangentialWork/magSf[facei];
        }
    }
}


// ************************************************************************* //
