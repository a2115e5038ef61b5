/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
\*---------------------------------------------------------------------------*/

#include "coreSetup.H"
#include "cloudDecomposition.H"
#include "bendGeometry.H"
#include "dictionaryChecks.H"

#include "wallPolyPatch.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::coreSetup::maxInletSolidsFraction = 0.3;

const Foam::scalar Foam::coreSetup::maxParticleDensity = 3e4;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::dictionaryChecks;

pneuBend::coupling::ElasticData readElastic(const dictionary& d)
{
    checkKeywords(d, wordList({"shearModulus", "poissonsRatio", "density"}));
    pneuBend::coupling::ElasticData e;
    e.shearModulus = readPositive(d, "shearModulus");
    e.poissonRatio = readScalarInRange(d, "poissonsRatio", -1, 0.5, false, false);
    return e;
}


pneuBend::coupling::PairData readPair(const dictionary& d)
{
    checkKeywords
    (
        d,
        wordList({"restitution", "slidingFriction", "rollingFriction"})
    );
    pneuBend::coupling::PairData p;
    p.restitution = readScalarInRange(d, "restitution", 0, 1);
    p.slidingFriction = readScalarInRange(d, "slidingFriction", 0, GREAT, true);
    p.rollingFriction = readScalarInRange(d, "rollingFriction", 0, GREAT, true);
    return p;
}


// The faces of one patch as a FaceSet (local points)
pneuBend::coupling::FaceSet patchFaces(const polyPatch& pp)
{
    pneuBend::coupling::FaceSet fs;
    const pointField& pts = pp.localPoints();
    fs.points.resize(3*pts.size());
    forAll(pts, i)
    {
        for (direction k = 0; k < 3; ++k)
        {
            fs.points[3*i + k] = pts[i][k];
        }
    }
    const faceList& faces = pp.localFaces();
    fs.faces.resize(faces.size());
    forAll(faces, facei)
    {
        fs.faces[facei].assign(faces[facei].begin(), faces[facei].end());
    }
    fs.facePatch.assign(faces.size(), pp.index());
    return fs;
}


label patchIndex
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& key,
    const word& name
)
{
    const label patchi = mesh.boundaryMesh().findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << ": no patch '"
            << name << "' in the mesh; patches: " << mesh.boundaryMesh().names()
            << exit(FatalIOError);
    }
    return patchi;
}


void readSizeDistribution
(
    const dictionary& sd,
    pneuBend::coupling::InjectionData& injection
)
{
    injection.sizeType = readChoice
    (
        sd, "type", wordList({"fixed", "uniform", "truncatedNormal"})
    );
    injection.radius = injection.minRadius = injection.maxRadius = 0;
    injection.meanRadius = injection.standardDeviation = 0;
    if (injection.sizeType == "fixed")
    {
        checkKeywords(sd, wordList({"type", "diameter"}));
        injection.radius = 0.5*readPositive(sd, "diameter");
        injection.minRadius = injection.maxRadius = injection.radius;
        return;
    }
    if (injection.sizeType == "uniform")
    {
        checkKeywords
        (
            sd, wordList({"type", "minDiameter", "maxDiameter"})
        );
    }
    else
    {
        checkKeywords
        (
            sd,
            wordList
            ({
                "type", "minDiameter", "maxDiameter",
                "meanDiameter", "standardDeviation"
            })
        );
        injection.meanRadius = 0.5*readPositive(sd, "meanDiameter");
        injection.standardDeviation =
            0.5*readPositive(sd, "standardDeviation");
    }
    injection.minRadius = 0.5*readPositive(sd, "minDiameter");
    injection.maxRadius = 0.5*readPositive(sd, "maxDiameter");
    if (injection.maxRadius < injection.minRadius)
    {
        FatalIOErrorInFunction(sd)
            << "Entry 'maxDiameter' in " << sd.name()
            << " must be >= minDiameter" << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

pneuBend::coupling::CoreSettings Foam::coreSetup::readSettings
(
    const dictionary& dict,
    const vector& g
)
{
    pneuBend::coupling::CoreSettings settings;
    for (direction k = 0; k < 3; ++k)
    {
        settings.gravity[k] = g[k];
    }
    settings.skin = dict.found("skin")
        ? readScalarInRange(dict, "skin", 0, 0.1) : 0.4e-3;
    {
        const dictionary& cm = dict.subDict("contactModel");
        checkKeywords
        (
            cm,
            wordList
            ({"normalTangential", "normalDamping", "rolling", "particleParticle"})
        );
        settings.normalTangentialModel =
            readChoice(cm, "normalTangential", wordList({"hertzMindlin"}));
        settings.rollingModel = readChoice
        (
            cm, "rolling", wordList({"constantDirectionalTorque", "none"})
        );
        // The normal damping: what restitution the law delivers
        // (pneuBendDEM/ContactModel.hpp)
        settings.normalDamping =
            cm.found("normalDamping")
          ? readChoice
            (
                cm,
                "normalDamping",
                wordList({"calibrated", "clippedReference", "unclipped"})
            )
          : word("calibrated");
        Info<< "Contact model: " << settings.normalTangentialModel
            << ", normal damping " << settings.normalDamping
            << (
                   settings.normalDamping == "calibrated"
                 ? " (delivers the set restitution, no attraction)"
                 : settings.normalDamping == "unclipped"
                 ? " (delivers the set restitution; the normal force may"
                   " attract near separation)"
                 : " (the net normal force clipped at zero: delivers more"
                   " than the set restitution, 0.472 for 0.4)"
               )
            << ", rolling " << settings.rollingModel << endl;
        // Collision-free tracking for comparison: particleParticle off
        settings.particleParticleContacts =
            !cm.found("particleParticle")
         || readChoice(cm, "particleParticle", wordList({"on", "off"}))
         == "on";
    }
    // Multi-rate stepping: free flight over the gas step
    settings.multiRate =
        dict.found("multiRate")
     && readChoice(dict, "multiRate", wordList({"on", "off"})) == "on";
    settings.multiRateMaxReach = 2e-3;
    settings.multiRateAccelerationSafety = 2;
    settings.multiRateMargin = 1e-4;
    if (dict.found("multiRateCoeffs"))
    {
        const dictionary& mr = dict.subDict("multiRateCoeffs");
        checkKeywords
        (
            mr, wordList({"maxReach", "accelerationSafety", "margin"})
        );
        if (mr.found("maxReach"))
        {
            settings.multiRateMaxReach =
                readScalarInRange(mr, "maxReach", 0, 0.1);
        }
        if (mr.found("accelerationSafety"))
        {
            settings.multiRateAccelerationSafety =
                readScalarInRange(mr, "accelerationSafety", 1, 1000, true);
        }
        if (mr.found("margin"))
        {
            settings.multiRateMargin =
                readScalarInRange(mr, "margin", 0, 0.1, true);
        }
    }
    {
        const dictionary& pd = dict.subDict("particle");
        settings.particleElastic = readElastic(pd);
        // (osmium, the densest element, 22590 kg/m^3)
        settings.particleDensity =
            readScalarInRange(pd, "density", 0, maxParticleDensity);
    }
    {
        const dictionary& wd = dict.subDict("wall");
        if (wd.found("density"))
        {
            FatalIOErrorInFunction(wd)
                << "Entry 'density' in " << wd.name() << " is not used:"
                << " the wall is fixed; allowed keywords:"
                << " (shearModulus poissonsRatio)" << exit(FatalIOError);
        }
        settings.wallElastic = readElastic(wd);
    }
    settings.particleParticle = readPair(dict.subDict("particleParticle"));
    settings.particleWall = readPair(dict.subDict("particleWall"));
    return settings;
}


Foam::labelList Foam::coreSetup::wallPatches
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    labelList walls;
    if (dict.found("wallPatches"))
    {
        const wordList names(dict.get<wordList>("wallPatches"));
        walls.setSize(names.size());
        forAll(names, i)
        {
            walls[i] = patchIndex(mesh, dict, "wallPatches", names[i]);
        }
    }
    else
    {
        DynamicList<label> wallTypes;
        forAll(patches, patchi)
        {
            if (isA<wallPolyPatch>(patches[patchi]))
            {
                wallTypes.append(patchi);
            }
        }
        walls.transfer(wallTypes);
    }
    if (walls.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No wall patches: set 'wallPatches' in " << dict.name()
            << "; patches: " << patches.names() << exit(FatalIOError);
    }
    return walls;
}


Foam::wordList Foam::coreSetup::outletNames(const dictionary& dict)
{
    wordList names(wordList({"outlet"}));
    if (dict.found("outlets"))
    {
        names = dict.get<wordList>("outlets");
    }
    return names;
}


pneuBend::coupling::InjectionData Foam::coreSetup::readInjection
(
    const fvMesh& mesh,
    const dictionary& dict,
    const scalar startTime,
    const scalar timeOffset,
    label& inletPatch,
    scalar& inletArea
)
{
    const dictionary& inj = dict.subDict("injection");
    checkKeywords
    (
        inj,
        wordList
        ({
            "patch", "solidsMassFlux", "massFlowRate", "velocity", "seed",
            "sizeDistribution", "deliveryTolerance"
        })
    );
    inletPatch = patchIndex(mesh, inj, "patch", inj.get<word>("patch"));
    inletArea = gSum(mag(mesh.boundaryMesh()[inletPatch].faceAreas()));

    pneuBend::coupling::InjectionData injection;
    if (inj.found("solidsMassFlux") == inj.found("massFlowRate"))
    {
        FatalIOErrorInFunction(inj)
            << "Give exactly one of 'solidsMassFlux' [kg/m^2/s] or"
            << " 'massFlowRate' [kg/s] in " << inj.name()
            << exit(FatalIOError);
    }
    if (inj.found("solidsMassFlux"))
    {
        injection.massFlowRate =
            readScalarInRange(inj, "solidsMassFlux", 0, GREAT, true)
           *inletArea;
    }
    else
    {
        injection.massFlowRate =
            readScalarInRange(inj, "massFlowRate", 0, GREAT, true);
    }
    {
        const vector v = readVector(inj, "velocity");
        for (direction k = 0; k < 3; ++k)
        {
            injection.velocity[k] = v[k];
        }
    }
    {
        const label seed =
            inj.found("seed") ? readWholeNumber(inj, "seed") : 12345;
        if (seed < 0)
        {
            FatalIOErrorInFunction(inj)
                << "Entry 'seed' in " << inj.name() << " = " << seed
                << " must be >= 0" << exit(FatalIOError);
        }
        injection.seed = std::uint64_t(seed);
    }
    injection.startTime = max(startTime - timeOffset, 0);
    readSizeDistribution(inj.subDict("sizeDistribution"), injection);
    return injection;
}


void Foam::coreSetup::checkInjection
(
    const fvMesh& mesh,
    const dictionary& dict,
    const labelList& wallPatches,
    const wordList& outletNames,
    const label inletPatch,
    const scalar inletArea,
    const pneuBend::coupling::InjectionData& injection,
    const scalar particleDensity,
    const scalar injectionStartTime
)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const dictionary& inj = dict.subDict("injection");
    const word& inletName = patches[inletPatch].name();
    if (inj.found("deliveryTolerance"))
    {
        readScalarInRange(inj, "deliveryTolerance", 0, 1);
    }

    const bool injecting = injection.massFlowRate > 0;
    for (const word& name : outletNames)
    {
        patchIndex(mesh, dict, "outlets", name);
    }

    // Walls, outlets and the inlet: distinct patches
    for (const label patchi : wallPatches)
    {
        const bool isOutlet = outletNames.found(patches[patchi].name());
        if ((injecting && patchi == inletPatch) || isOutlet)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'wallPatches' in " << dict.name() << " names the "
                << (isOutlet ? "outlet" : "injection")
                << " patch '" << patches[patchi].name() << "': the particles"
                << " would collide with it; allowed: patches other than the"
                << " injection patch '" << inletName << "' and the outlets "
                << outletNames << exit(FatalIOError);
        }
    }
    if (injecting && outletNames.found(inletName))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'outlets' in " << dict.name() << " names the"
            << " injection patch '" << inletName << "': the particles would"
            << " leave where they are injected" << exit(FatalIOError);
    }

    // Every open patch a particle can reach is a wall or an outlet (or the
    // inlet): else the particles reaching it are lost
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if
        (
            polyPatch::constraintType(pp.type())
         || wallPatches.found(patchi)
         || outletNames.found(pp.name())
         || patchi == inletPatch
         || pp.empty()
        )
        {
            continue;
        }
        FatalIOErrorInFunction(dict)
            << "Entry 'outlets' in " << dict.name()
            << (outletNames.empty() ? " is empty, and" : ": ")
            << " patch '" << pp.name() << "' (type " << pp.type() << ") is"
            << " neither in 'outlets' " << outletNames << " nor in"
            << " 'wallPatches' "
            << UIndirectList<word>(patches.names(), wallPatches)
            << ": no particle could leave there, every particle reaching it"
            << " would be lost; name it in 'outlets' (or 'wallPatches')"
            << exit(FatalIOError);
    }

    // The injection velocity must point into the domain
    const vectorField& Sf = patches[inletPatch].faceAreas();
    const vector inward = -gSum(Sf)/max(mag(gSum(Sf)), VSMALL);
    const vector v
    (
        injection.velocity[0], injection.velocity[1], injection.velocity[2]
    );
    const scalar vn = v & inward;
    if (injection.massFlowRate > 0 && !(vn > 0))
    {
        FatalIOErrorInFunction(inj)
            << "Entry 'velocity' in " << inj.name() << " = " << v
            << " does not point into the domain at patch '" << inletName
            << "': its component along the inlet's inward normal " << inward
            << " is " << vn << " m/s, which must be > 0 (the particles would"
            << " leave at once, or pile up at the inlet)" << exit(FatalIOError);
    }

    // The particles must fit the inlet
    const scalar inletDiameter =
        std::sqrt(4*inletArea/constant::mathematical::pi);
    if (injecting && 2*injection.maxRadius >= inletDiameter)
    {
        FatalIOErrorInFunction(inj)
            << "Entry 'sizeDistribution' in " << inj.name() << ": particles"
            << " of diameter up to " << 2*injection.maxRadius << " m are"
            << " larger than the inlet '" << inletName << "' (equivalent"
            << " diameter " << inletDiameter << " m): they cannot be placed;"
            << " the largest diameter must be < " << inletDiameter << " m"
            << exit(FatalIOError);
    }

    // The solids fraction of the injected stream, mdot/(rho_p v_n A): the
    // injector places the particles one by one without overlap
    const scalar alphaIn =
        injection.massFlowRate/(particleDensity*max(vn, VSMALL)*inletArea);
    if (alphaIn > maxInletSolidsFraction)
    {
        FatalIOErrorInFunction(inj)
            << "The injection of " << inj.name() << " asks for a solids"
            << " volume fraction mdot/(rho_p v_n A) = " << alphaIn
            << " in the injected stream (" << injection.massFlowRate
            << " kg/s, rho_p " << particleDensity << " kg/m^3, v_n " << vn
            << " m/s, A " << inletArea << " m^2): above "
            << maxInletSolidsFraction << ", no dilute model holds it and the"
            << " injector cannot place it (spheres placed one by one without"
            << " overlap fill a layer to about 0.3)." << nl
            << "    Lower 'solidsMassFlux' or 'massFlowRate', or raise the"
            << " normal velocity" << exit(FatalIOError);
    }

    // Fewer than one particle over the run
    const scalar meanRadius =
        injection.sizeType == "fixed" ? injection.radius
      : injection.sizeType == "uniform"
      ? 0.5*(injection.minRadius + injection.maxRadius)
      : injection.meanRadius;
    const scalar particleMass =
        particleDensity*4.0/3.0*constant::mathematical::pi*pow3(meanRadius);
    const scalar injectionTime =
        mesh.time().endTime().value()
      - max(injectionStartTime, mesh.time().value());
    if
    (
        injection.massFlowRate > 0 && injectionTime > 0
     && particleMass > injection.massFlowRate*injectionTime
    )
    {
        WarningInFunction
            << "The injection of " << inj.name() << " delivers no particle"
            << " in this run: one particle of the mean diameter " << 2*meanRadius
            << " m weighs " << particleMass << " kg, "
            << particleMass/injection.massFlowRate << " s of the mass flow "
            << injection.massFlowRate << " kg/s, more than the run's "
            << injectionTime << " s of injection" << endl;
    }
}


void Foam::coreSetup::checkDelivery
(
    const pneuBend::coupling::DEMCore& core,
    const dictionary& dict,
    const word& cloudName,
    const bool final
)
{
    const pneuBend::coupling::InjectionStatus s = core.injectionStatus();
    if (!(s.requestedMass > 0))
    {
        return;
    }
    const dictionary& inj = dict.subDict("injection");
    const scalar tolerance =
        inj.found("deliveryTolerance")
      ? readScalarInRange(inj, "deliveryTolerance", 0, 1) : 0.02;
    // (the mass of the next particle is waiting for its turn, not missing)
    const scalar shortfall = max(s.backlogMass - s.nextParticleMass, 0);
    Info<< "demCloud " << cloudName << " injection: delivered "
        << s.injectedMass << " kg of " << s.requestedMass << " kg requested ("
        << 100*s.injectedMass/s.requestedMass << " %), "
        << label(s.injectedCount) << " particles, "
        << label(s.failedAttempts) << " placements refused" << endl;
    if (shortfall > tolerance*s.requestedMass && shortfall > 3*s.nextParticleMass)
    {
        FatalIOErrorInFunction(inj)
            << "The injection of " << inj.name() << " cannot place what was"
            << " asked: delivered " << s.injectedMass << " kg of "
            << s.requestedMass << " kg requested ("
            << 100*s.injectedMass/s.requestedMass << " %; allowed shortfall"
            << " 'deliveryTolerance' " << tolerance << ")." << nl
            << "    Why: no room in the inlet region: "
            << label(s.failedAttempts) << " placements were refused because"
            << " the new particle overlapped a particle or the wall (30"
            << " attempts per particle, the rest carried over): the inlet"
            << " region is occupied, by the particles injected before (too"
            << " dense a stream) or by particles placed there (e.g."
            << " manualInjection)." << nl
            << "    Lower 'solidsMassFlux' or 'massFlowRate', raise the"
            << " injection velocity (fewer particles per inlet layer), or"
            << " clear the inlet" << exit(FatalIOError);
    }
    else if (final && shortfall > 3*s.nextParticleMass)
    {
        WarningInFunction
            << "The injection of " << inj.name() << " delivered "
            << s.injectedMass << " kg of " << s.requestedMass << " kg"
            << " requested (" << 100*s.injectedMass/s.requestedMass
            << " %, within 'deliveryTolerance' " << tolerance << ")" << endl;
    }
}


void Foam::coreSetup::addGeometry
(
    pneuBend::coupling::DEMCore& core,
    const fvMesh& mesh,
    const dictionary& dict,
    const labelList& wallPatches,
    const wordList& outletNames,
    const label inletPatch,
    const pneuBend::coupling::InjectionData& injection,
    List<labelList>& wallFaceCounts
)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    // (decomposed: the faces of every processor)
    const auto faces =
        [&](const polyPatch& pp, labelList& counts, const bool serialOrder)
    {
        if (Pstream::parRun())
        {
            return cloudDecomposition::globalFaces(pp, counts, serialOrder);
        }
        counts = labelList(1, pp.size());
        return patchFaces(pp);
    };
    wallFaceCounts.setSize(wallPatches.size());
    try
    {
        forAll(wallPatches, k)
        {
            core.addWalls
            (
                faces(patches[wallPatches[k]], wallFaceCounts[k], false)
            );
        }
        addWallSurface(core, mesh, dict);
        labelList counts;
        for (const word& name : outletNames)
        {
            const label patchi = patchIndex(mesh, dict, "outlets", name);
            core.addOutlet(name, faces(patches[patchi], counts, false));
        }
        core.addInjector
        (
            "injection", injection, faces(patches[inletPatch], counts, true)
        );
    }
    catch (const pneuBend::coupling::CoreError& e)
    {
        FatalIOErrorInFunction(dict)
            << "In " << dict.name() << ": " << e.what()
            << " (parameter " << e.parameter() << ")" << exit(FatalIOError);
    }
}


void Foam::coreSetup::addManualInjection
(
    pneuBend::coupling::DEMCore& core,
    const fvMesh& mesh,
    const dictionary& dict,
    const word& cloudName,
    const bool restart
)
{
    if (!dict.found("manualInjection"))
    {
        return;
    }
    fileName file(dict.get<fileName>("manualInjection"));
    file.expand();
    if (!file.isAbsolute())
    {
        file = mesh.time().globalPath()/file;
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'manualInjection' in " << dict.name() << ": no file "
            << file << " (a particle file: x y z vx vy vz wx wy wz radius"
            << " per line, relative to the case)" << exit(FatalIOError);
    }
    // (a restart has them in its demState)
    if (restart)
    {
        return;
    }
    try
    {
        // (decomposed: each processor adds the particles in its cells)
        label n = 0;
        if (Pstream::parRun())
        {
            n = label
            (
                core.addParticlesFromFile
                (
                    file,
                    [&mesh](const double* x)
                    {
                        // One owner: the lowest rank with a cell holding x (a
                        // point on a processor face is in the cells of both;
                        // one outside every cell goes to the master, which
                        // reports it lost as a serial run does); the file's
                        // order is the same on every processor
                        const bool found =
                            mesh.findCell(point(x[0], x[1], x[2])) >= 0;
                        label owner =
                            found ? Pstream::myProcNo() : Pstream::nProcs();
                        reduce(owner, minOp<label>());
                        return
                            owner == Pstream::myProcNo()
                         || (owner == Pstream::nProcs() && Pstream::master());
                    }
                )
            );
            reduce(n, sumOp<label>());
        }
        else
        {
            n = label(core.addParticlesFromFile(file));
        }
        Info<< "demCloud " << cloudName << ": " << n
            << " particles from " << file << endl;
    }
    catch (const pneuBend::coupling::CoreError& e)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'manualInjection' in " << dict.name() << ": "
            << e.what() << exit(FatalIOError);
    }
}


// ************************************************************************* //
