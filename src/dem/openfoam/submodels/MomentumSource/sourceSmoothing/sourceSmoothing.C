/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "sourceSmoothing.H"
#include "dictionaryChecks.H"
#include "surfaceFields.H"

#include <chrono>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sourceSmoothing::sourceSmoothing
(
    const fvMesh& mesh,
    const dictionary& cloudDict
)
:
    mesh_(mesh),
    length_(0),
    nSteps_(0),
    faceWeight_(),
    patchWeight_(mesh.boundary().size()),
    seconds_(0)
{
    const word key("sourceSmoothingLength");
    if (!cloudDict.found(key))
    {
        return;
    }
    // The kernel must fit in the domain: L at most a quarter of the mesh's
    // smallest extent
    const boundBox box(mesh.points(), true);
    const scalar largest = 0.25*cmptMin(box.span());
    length_ = dictionaryChecks::readScalarInRange
    (
        cloudDict, key, 0, largest, true, true
    );
    if (length_ <= 0)
    {
        return;
    }

    // sum_f |S_f|/|d_f| / V of every cell, over its internal and coupled
    // faces (walls, inlets and outlets pass no flux)
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const scalarField& magSf = mesh.magSf().primitiveField();
    const scalarField& deltaCoeffs = mesh.deltaCoeffs().primitiveField();
    scalarField conductance(mesh.nCells(), 0);
    faceWeight_ = magSf*deltaCoeffs;
    forAll(owner, facei)
    {
        conductance[owner[facei]] += faceWeight_[facei];
        conductance[neighbour[facei]] += faceWeight_[facei];
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        if (!patch.coupled())
        {
            patchWeight_.set(patchi, new scalarField());
            continue;
        }
        patchWeight_.set
        (
            patchi,
            new scalarField
            (
                scalarField(mesh.magSf().boundaryField()[patchi])
               *scalarField(mesh.deltaCoeffs().boundaryField()[patchi])
            )
        );
        const labelUList& faceCells = patch.faceCells();
        forAll(faceCells, i)
        {
            conductance[faceCells[i]] += patchWeight_[patchi][i];
        }
    }
    const scalar largestRate =
        returnReduce(max(conductance/mesh.V().field()), maxOp<scalar>());
    nSteps_ = max(label(1), label(std::ceil(2*sqr(length_)*largestRate)));
    const scalar tau = sqr(length_)/nSteps_;
    faceWeight_ *= tau;
    forAll(patchWeight_, patchi)
    {
        patchWeight_[patchi] *= tau;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::sourceSmoothing::smoothField
(
    GeometricField<Type, fvPatchField, volMesh>& field
) const
{
    if (nSteps_ == 0)
    {
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    const scalarField& V = mesh_.V().field();
    Field<Type>& phi = field.primitiveFieldRef();
    Field<Type> change(phi.size());
    for (label step = 0; step < nSteps_; ++step)
    {
        // (the coupled patches' neighbour values)
        field.correctBoundaryConditions();
        change = Zero;
        forAll(owner, facei)
        {
            const label own = owner[facei];
            const label nei = neighbour[facei];
            const Type flux = faceWeight_[facei]*(phi[nei] - phi[own]);
            change[own] += flux;
            change[nei] -= flux;
        }
        forAll(field.boundaryField(), patchi)
        {
            const fvPatchField<Type>& patchField =
                field.boundaryField()[patchi];
            if (!patchField.coupled())
            {
                continue;
            }
            const Field<Type> neighbourValues
            (
                patchField.patchNeighbourField()
            );
            const labelUList& faceCells = patchField.patch().faceCells();
            const scalarField& weight = patchWeight_[patchi];
            forAll(faceCells, i)
            {
                const label celli = faceCells[i];
                change[celli] += weight[i]*(neighbourValues[i] - phi[celli]);
            }
        }
        forAll(phi, celli)
        {
            phi[celli] += change[celli]/V[celli];
        }
    }
    field.correctBoundaryConditions();
    seconds_ += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - start
    ).count();
}


void Foam::sourceSmoothing::smooth(volScalarField& field) const
{
    smoothField(field);
}


void Foam::sourceSmoothing::smooth(volVectorField& field) const
{
    smoothField(field);
}


void Foam::sourceSmoothing::report() const
{
    if (nSteps_ == 0)
    {
        Info<< "Momentum source: in the particles' cells (no smoothing)"
            << nl;
        return;
    }
    const scalar smallestCell =
        Foam::cbrt(gMin(mesh_.V().field()));
    const scalar largestCell =
        Foam::cbrt(gMax(mesh_.V().field()));
    Info<< "Momentum source: smoothed over L = " << length_
        << " m (diffusion in " << nSteps_ << " steps; a point source's"
        << " kernel has the standard deviation sqrt(2) L = "
        << std::sqrt(2.0)*length_ << " m per axis; the cells' cube roots of"
        << " volume " << smallestCell << " .. " << largestCell << " m)"
        << nl;
}


// ************************************************************************* //
