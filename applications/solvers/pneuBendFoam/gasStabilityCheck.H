// Gas stability guards, after CourantNo.H each time step:
// - PISO mode (one outer corrector) above a Courant number of 1: a warning
//   with the time step for Co 1 and what the stability map found, once;
// - a Courant number past maxCourantDivergence means the gas has diverged or
//   is about to: stop with the diagnosis instead of writing garbage.  Default
//   15: the stability map (benchmarks/stabilityMap/results/gasCourant.txt)
//   has the developed flow stable to Co 19 for 1-3 outer correctors and
//   diverging from Co 20, too slowly for a limit of 100 in PISO mode (runs at
//   Co 20-54 ended with the pressure drop off by a factor up to 200); the
//   cases run at about 1.
// The safe gas step for Co 1 from a healthy step: the last one at Co <= 1,
// or the run's first (not a step of a divergence already under way)
if
(
    std::isfinite(CoNum) && CoNum <= maxCourantDivergence
 && (CoNum <= 1 || !courantSafeFromStep)
)
{
    courantSafeDeltaT = runTime.deltaTValue()/max(CoNum, SMALL);
    courantSafeFromStep = true;
}
if (!std::isfinite(CoNum) || CoNum > maxCourantDivergence)
{
    FatalErrorInFunction
        << "The gas flow diverged at t = " << runTime.timeName()
        << " s: maximum Courant number " << CoNum << " > "
        << maxCourantDivergence << " ('maxCourantDivergence' in "
        << pimple.dict().name() << ")." << nl
        << "    Reduce 'deltaT' in system/controlDict (the safe value for"
        << " one outer corrector is below " << courantSafeDeltaT
        << " s, a Courant number of 1 at the last step with Co <= 1 or at"
        << " the run's first step) or raise 'nOuterCorrectors'."
        << exit(FatalError);
}
if (CoNum > 1 && pimple.nCorrPIMPLE() == 1)
{
    if (!courantWarned)
    {
        WarningInFunction
            << "Maximum Courant number " << CoNum << " > 1 at t = "
            << runTime.timeName() << " s with nOuterCorrectors 1 (PISO"
            << " mode).  The stability map (gas alone, developed flow:"
            << " benchmarks/stabilityMap/results/gasCourant.txt) has it"
            << " stable to Co 19, with a pressure-drop error of 1 % from"
            << " Co 4-7 for any number of outer correctors; a transient or"
            << " a finer cell can fail earlier: use deltaT < "
            << runTime.deltaTValue()/CoNum << " s for Co 1" << endl;
        courantWarned = true;
    }
}
