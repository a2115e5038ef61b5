/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "pressureDrop.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "uniformDimensionedFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(pressureDrop, 0);
    addToRunTimeSelectionTable(functionObject, pressureDrop, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::label Foam::functionObjects::pressureDrop::patchIndex
(
    const dictionary& dict,
    const word& key
) const
{
    const word patchName(dict.lookupOrDefault<word>(key, key));
    const label patchi = mesh_.boundaryMesh().findPatchID(patchName);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": entry '" << key
            << "' names patch '" << patchName << "', which is not in the"
            << " mesh. Allowed: " << mesh_.boundaryMesh().names()
            << exit(FatalIOError);
    }
    return patchi;
}


void Foam::functionObjects::pressureDrop::patchAverages
(
    const label patchi,
    scalar& pressure,
    scalar& gravityPotential
) const
{
    const volScalarField& p = lookupObject<volScalarField>(pName_);
    const scalarField& pp = p.boundaryField()[patchi];
    const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
    const vectorField& Cf = mesh_.Cf().boundaryField()[patchi];

    const scalar area = gSum(magSf);
    pressure = gSum(pp*magSf)/area;
    gravityPotential = gSum((Cf & gravity_)*magSf)/area;
}


void Foam::functionObjects::pressureDrop::writeFileHeader(Ostream& os) const
{
    writeHeader(os, "Gas pressure drop between inlet and outlet [Pa]");
    writeHeaderValue(os, "inlet", mesh_.boundaryMesh()[inletPatchi_].name());
    writeHeaderValue(os, "outlet", mesh_.boundaryMesh()[outletPatchi_].name());
    writeHeaderValue(os, "gravity", gravity_);
    writeCommented(os, "Time");
    writeTabbed(os, "p_in");
    writeTabbed(os, "p_out");
    writeTabbed(os, "dp");
    writeTabbed(os, "dp_piezometric");
    writeTabbed(os, "hydrostaticHead");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::pressureDrop::pressureDrop
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    inletPatchi_(-1),
    outletPatchi_(-1),
    pName_("p"),
    pressureToPascal_(1),
    gravity_(Zero)
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::pressureDrop::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    inletPatchi_ = patchIndex(dict, "inlet");
    outletPatchi_ = patchIndex(dict, "outlet");
    pName_ = dict.lookupOrDefault<word>("p", "p");

    const word rhoMode(dict.lookupOrDefault<word>("rho", "rhoInf"));
    if (rhoMode == "rhoInf")
    {
        pressureToPascal_ = dict.get<scalar>("rhoInf");
        if (pressureToPascal_ <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "Function object " << name() << ": entry 'rhoInf' must be"
                << " > 0 (gas density in kg/m^3), found " << pressureToPascal_
                << exit(FatalIOError);
        }
    }
    else if (rhoMode == "none")
    {
        pressureToPascal_ = 1;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name() << ": entry 'rho' is '" << rhoMode
            << "'. Allowed: rhoInf (kinematic pressure) or none (pressure"
            << " in Pa)" << exit(FatalIOError);
    }

    IOobject gIO
    (
        "g",
        time_.constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        gravity_ = uniformDimensionedVectorField(gIO).value();
    }

    return true;
}


bool Foam::functionObjects::pressureDrop::execute()
{
    return true;
}


bool Foam::functionObjects::pressureDrop::write()
{
    scalar pIn, gxIn, pOut, gxOut;
    patchAverages(inletPatchi_, pIn, gxIn);
    patchAverages(outletPatchi_, pOut, gxOut);

    const scalar k = pressureToPascal_;
    const scalar dp = k*(pIn - pOut);
    const scalar dpPiezometric = k*((pIn - gxIn) - (pOut - gxOut));

    // rho g.(x_out - x_in) < 0 for a rising line: the head is its negative
    const scalar hydrostaticHead = dp - dpPiezometric;

    if (Pstream::master())
    {
        writeCurrentTime(file());
        file()
            << token::TAB << k*pIn
            << token::TAB << k*pOut
            << token::TAB << dp
            << token::TAB << dpPiezometric
            << token::TAB << hydrostaticHead
            << endl;
    }

    Log << type() << ' ' << name() << ": dp = " << dp
        << " Pa, without the hydrostatic head " << dpPiezometric << " Pa"
        << nl << endl;

    return true;
}


// ************************************************************************* //
