/*---------------------------------------------------------------------------*\
    pneuBend: CFD-DEM of dilute pneumatic conveying through pipe bends
-------------------------------------------------------------------------------
Application
    pneuBendDecompose

Description
    A decomposition of a bend case (system/bendGeometryDict) along its pipe
    axis, for decomposePar's manual method: writes constant/cellDecomposition
    (a processor per cell), to be used with

        method          manual;
        manualCoeffs    { dataFile "cellDecomposition"; }

    The particles gather in the bend and the rope, so a decomposition that
    balances the cells (scotch, or a plain cut along the axis) leaves the
    DEM unbalanced, and a decomposed run waits at every DEM sub-step for the
    processor with the most particles.  The gas and the DEM phases
    synchronise separately (the linear solvers' reductions, the DEM's
    exchange per sub-step), so both must be balanced, not their sum.

    The cells are ordered by the axial distance of their centre from the
    inlet (bendGeometry::axialDistance) and cut into N x M slabs of equal
    cell count (N processors, M slabs each), each cut moved to the nearest
    gap between two layers of cells (within a cross-section's cells, the
    inlet patch's faces), so that every processor boundary is a clean pipe
    cross-section:
      - M = 1 (the default, no particles needed): processor k holds the
        k-th slab, a contiguous stretch of the pipe; the processor
        boundaries are pipe cross-sections.
      - M > 1 with the particles of earlier times (-time, -latestTime: the
        mean count per cell over the times' lagrangian/<cloud>): the slabs
        go, heaviest particle load first, to the processor with the least
        particle load among those holding fewer than M, so every processor
        holds about the same number of cells (to a cross-section's per cut)
        and of particles (a processor's cells then lie in up to M
        stretches).  Each extra cut costs the gas solve: on base case A
        (benchmarks/coupledRun/results/decomposed.md) M = 2 balanced the
        particles (DEM work 1.06x the mean against scotch's 1.3x) and came
        level with scotch, M = 4 cut through layers was slower; it pays
        where the particles are far from balanced.

    It prints per processor the cells, the particle share and its stretches
    of the pipe (axial distance / D), the processor faces, and the DEM's
    expected load imbalance (most particles / mean).

Usage
    \verbatim
    pneuBendDecompose [-np N] [-slabsPerProcessor M] [-time T | -latestTime]
                      [-cloud demCloud]
    \endverbatim
    -np defaults to numberOfSubdomains of system/decomposeParDict.

SourceFiles
    pneuBendDecompose.C

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "timeSelector.H"
#include "Time.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "labelIOList.H"
#include "passiveParticleCloud.H"
#include "bendGeometry.H"

#include <algorithm>
#include <numeric>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Decomposition of a bend case along its pipe axis, balanced in the"
        " cells and (-slabsPerProcessor M > 1 with -time) in the particles:"
        " writes constant/cellDecomposition for decomposePar's manual method"
    );
    argList::noParallel();
    timeSelector::addOptions(false, false);
    argList::addOption
    (
        "np", "N",
        "processors (default: numberOfSubdomains of system/decomposeParDict)"
    );
    argList::addOption
    (
        "slabsPerProcessor", "M",
        "stretches of the pipe per processor, 1 (default) to 16; M > 1"
        " balances the particles of the times selected (-time, -latestTime)"
    );
    argList::addOption("cloud", "name", "the cloud (default demCloud)");

    #include "setRootCase.H"
    #include "createTime.H"

    const bool withParticles = args.found("time") || args.found("latestTime");
    const instantList times = timeSelector::select0(runTime, args);

    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion, runTime.timeName(), runTime,
            IOobject::MUST_READ
        )
    );

    // The processors and slabs
    label nProcs = 0;
    if (!args.readIfPresent("np", nProcs))
    {
        IOdictionary decomposeDict
        (
            IOobject
            (
                "decomposeParDict", runTime.system(), runTime,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        nProcs = decomposeDict.get<label>("numberOfSubdomains");
    }
    const label nCells = mesh.nCells();
    if (nProcs < 2 || nProcs > nCells)
    {
        FatalErrorInFunction
            << "-np (or numberOfSubdomains of system/decomposeParDict) = "
            << nProcs << " is outside the allowed range [2, " << nCells
            << "] (the mesh's cells)" << exit(FatalError);
    }
    const label slabsPer = args.getOrDefault<label>("slabsPerProcessor", 1);
    if (slabsPer < 1 || slabsPer > 16 || nProcs*slabsPer > nCells)
    {
        FatalErrorInFunction
            << "-slabsPerProcessor " << slabsPer << " is outside the allowed"
            << " range [1, 16] (and N x M at most the cells)"
            << exit(FatalError);
    }
    if (slabsPer > 1 && !withParticles)
    {
        FatalErrorInFunction
            << "-slabsPerProcessor " << slabsPer << " balances the particles"
            << " of earlier times: give -time or -latestTime (a case with"
            << " lagrangian/<cloud> there), or use -slabsPerProcessor 1"
            << exit(FatalError);
    }
    const word cloudName = args.getOrDefault<word>("cloud", "demCloud");

    // The particle load: the mean count per cell over the times
    scalarField load(nCells, Zero);
    label nTimes = 0;
    if (withParticles)
    {
        forAll(times, timei)
        {
            runTime.setTime(times[timei], timei);
            const passiveParticleCloud cloud(mesh, cloudName, false);
            Info<< "Time " << runTime.timeName() << ": " << cloud.size()
                << " particles of " << cloudName << endl;
            if (cloud.size() == 0)
            {
                continue;
            }
            for (const passiveParticle& p : cloud)
            {
                load[p.cell()] += 1;
            }
            ++nTimes;
        }
        if (nTimes == 0)
        {
            FatalErrorInFunction
                << "No particles of cloud " << cloudName << " at the times"
                << " selected: the particle load needs lagrangian/"
                << cloudName << " at -time or -latestTime"
                << exit(FatalError);
        }
        load /= nTimes;
    }

    // The cells along the pipe axis, in N x M slabs of equal cell count
    const bendGeometry geometry(mesh);
    const vectorField& centres = mesh.cellCentres();
    std::vector<scalar> axial(nCells);
    forAll(centres, celli)
    {
        axial[celli] = geometry.axialDistance(centres[celli]);
    }
    std::vector<label> order(nCells);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(), order.end(),
        [&axial](label a, label b) { return axial[a] < axial[b]; }
    );
    // Each cut at the widest gap in axial distance within a cross-section's
    // cells (the inlet's faces) of the equal-cell position: between two
    // layers of cells, so that the processor boundary is a clean pipe
    // cross-section (a cut through a layer leaves a jagged interface, which
    // slows the gas solve more than its extra faces suggest)
    const label nSlabs = nProcs*slabsPer;
    const label inletPatch = mesh.boundaryMesh().findPatchID("inlet");
    const label window =
        inletPatch >= 0 ? mesh.boundaryMesh()[inletPatch].size() : 0;
    labelList cut(nSlabs + 1);
    cut[0] = 0;
    cut[nSlabs] = nCells;
    for (label k = 1; k < nSlabs; ++k)
    {
        const label target = label((k*nCells)/nSlabs);
        label best = target;
        scalar widest = -1;
        const label lo = max(target - window, cut[k - 1] + 1);
        const label hi = min(target + window, nCells - 1);
        for (label i = lo; i <= hi; ++i)
        {
            const scalar gap = axial[order[i]] - axial[order[i - 1]];
            // (the nearest to the target among equally wide gaps)
            if
            (
                gap > widest*(1 + 1e-9)
             || (gap >= widest*(1 - 1e-9) && mag(i - target) < mag(best - target))
            )
            {
                widest = gap;
                best = i;
            }
        }
        cut[k] = best;
    }
    labelList slabOfCell(nCells);
    scalarList slabLoad(nSlabs, Zero);
    scalarList slabFrom(nSlabs, GREAT), slabTo(nSlabs, -GREAT);
    label slab = 0;
    for (label k = 0; k < nCells; ++k)
    {
        while (k >= cut[slab + 1])
        {
            ++slab;
        }
        const label celli = order[k];
        slabOfCell[celli] = slab;
        slabLoad[slab] += load[celli];
        slabFrom[slab] = min(slabFrom[slab], axial[celli]);
        slabTo[slab] = max(slabTo[slab], axial[celli]);
    }

    // The slabs to the processors
    labelList procOfSlab(nSlabs);
    if (slabsPer == 1)
    {
        forAll(procOfSlab, slab)
        {
            procOfSlab[slab] = slab;
        }
    }
    else
    {
        std::vector<label> heaviest(nSlabs);
        std::iota(heaviest.begin(), heaviest.end(), 0);
        std::stable_sort
        (
            heaviest.begin(), heaviest.end(),
            [&slabLoad](label a, label b) { return slabLoad[a] > slabLoad[b]; }
        );
        scalarList procLoad(nProcs, Zero);
        labelList procSlabs(nProcs, Zero);
        for (const label slab : heaviest)
        {
            label best = -1;
            for (label proci = 0; proci < nProcs; ++proci)
            {
                if
                (
                    procSlabs[proci] < slabsPer
                 && (best < 0 || procLoad[proci] < procLoad[best])
                )
                {
                    best = proci;
                }
            }
            procOfSlab[slab] = best;
            procLoad[best] += slabLoad[slab];
            ++procSlabs[best];
        }
    }

    labelIOList decomposition
    (
        IOobject
        (
            "cellDecomposition", mesh.facesInstance(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        labelList(nCells)
    );
    labelList procCells(nProcs, Zero);
    scalarList procLoad(nProcs, Zero);
    forAll(decomposition, celli)
    {
        const label proci = procOfSlab[slabOfCell[celli]];
        decomposition[celli] = proci;
        ++procCells[proci];
        procLoad[proci] += load[celli];
    }
    label processorFaces = 0;
    for (label facei = 0; facei < mesh.nInternalFaces(); ++facei)
    {
        if
        (
            decomposition[mesh.faceOwner()[facei]]
         != decomposition[mesh.faceNeighbour()[facei]]
        )
        {
            ++processorFaces;
        }
    }
    decomposition.write();

    // The report
    const scalar totalLoad = sum(load);
    Info<< nl << "pneuBendDecompose: " << nProcs << " processors, "
        << slabsPer << " slab(s) of equal cells each, along the axis of "
        << geometry.source << " (" << geometry.axialLength()/geometry.D
        << " D)" << nl;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        Info<< "    processor " << proci << ": " << procCells[proci]
            << " cells";
        if (withParticles)
        {
            Info<< ", " << 100*procLoad[proci]/max(totalLoad, VSMALL)
                << " % of the particles";
        }
        // (its stretches, neighbouring slabs joined)
        Info<< ", axial distance / D";
        for (label slab = 0; slab < nSlabs; ++slab)
        {
            if (procOfSlab[slab] != proci)
            {
                continue;
            }
            label last = slab;
            while (last + 1 < nSlabs && procOfSlab[last + 1] == proci)
            {
                ++last;
            }
            Info<< " [" << slabFrom[slab]/geometry.D << ", "
                << slabTo[last]/geometry.D << "]";
            slab = last;
        }
        Info<< nl;
    }
    Info<< "    " << processorFaces << " processor faces" << nl;
    if (withParticles)
    {
        Info<< "    particles: mean " << totalLoad << " over " << nTimes
            << " time(s); DEM load imbalance (most particles / mean) "
            << max(procLoad)/max(totalLoad/nProcs, VSMALL) << nl;
    }
    Info<< "Wrote " << decomposition.objectPath() << nl
        << "decomposePar with: method manual; manualCoeffs { dataFile"
        << " \"cellDecomposition\"; }" << nl << endl;

    Info<< "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
