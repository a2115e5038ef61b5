# label: guard
# timeout: 300
#------------------------------------------------------------------------------
# The coupling half of the stability map (benchmarks/stabilityMap/coupling)
# in its -short mode, and what it proves about the drag source:
#   - a shear perturbation of a periodic fixed bed is multiplied per gas step
#     by the analytic G: explicit |1 - N|/(1 + D), semiImplicit
#     |1 + N/s - N|/(1 + N/s + D) (N the coupling number the solver logs, s
#     the law's slip stiffness, D < 1e-3 the viscous damping), within
#     5 % + 0.005 (the N of the first step is used for the whole run, while
#     the slip, and with it s, changes by 1 % as the perturbation decays);
#   - explicit past N = 2 grows (G > 1) and diverges, semiImplicit at the same
#     step decays;
#   - the solver's guard (default explicitCouplingLimit 2) warns at 1 < N < 2
#     and refuses N > 2 with its diagnosis at the first step (never NaN);
#   - voidFree and voidFraction reproduce their laws' plug-flow drag per bed
#     volume to 1e-6, and the table gives voidFree's error;
#   - the tables have their rows and the PNGs exist.
#------------------------------------------------------------------------------
mkdir -p benchmarks/stabilityMap
cp "$PNEUBEND_DIR"/benchmarks/stabilityMap/{coupling,couplingMap.py,bedCase.py} benchmarks/stabilityMap/
cd benchmarks/stabilityMap
./coupling -short > log.coupling 2>&1 || { cat log.coupling; exit 1; }
cat log.coupling

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, os, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, passed
results = 'work/short/results'
rows = [l.split() for l in open(results + '/dragSource.txt') if l.startswith('gasStep')]
check(len(rows) == 6, 'dragSource: 6 runs (3 gas steps x explicit/semiImplicit), found %d' % len(rows))
for r in rows:
    dt, drag, N, s, G, Gth, raw, guard = float(r[2]), r[3], float(r[4]), float(r[5]), float(r[7]), float(r[8]), r[10], r[11]
    check(all(math.isfinite(v) for v in (N, s)) and 1 <= s <= 2, '%s dt %g: N %.3f and s %.3f finite, 1 <= s <= 2' % (drag, dt, N, s))
    if G > 1:
        check(drag == 'explicit' and N > 2, '%s dt %g: grows (G = %.3f) only as explicit past N = 2 (N = %.3f)' % (drag, dt, G, N))
    if math.isfinite(G) and G < 1:
        check(abs(G - Gth) < 0.05 * Gth + 0.005, '%s dt %g, N = %.3f: G = %.4f against analytic %.4f' % (drag, dt, N, G, Gth))
    if drag == 'explicit' and N > 2:
        check(G > 1 or raw.startswith('diverged'), 'explicit N = %.3f: the raw method grows (G = %.3f, %s)' % (N, G, raw))
        check(guard == 'refused', 'explicit N = %.3f: the guard refuses it (%s)' % (N, guard))
    elif drag == 'explicit' and N > 1:
        check(guard == 'warned', 'explicit N = %.3f: the guard warns (%s)' % (N, guard))
    elif drag == 'explicit':
        check(guard == 'stable', 'explicit N = %.3f: the guard is quiet (%s)' % (N, guard))
    else:
        check(raw == 'stable' and G < 1, 'semiImplicit N = %.3f: stable, G = %.4f' % (N, G))
check(any(r[3] == 'explicit' and float(r[4]) > 2 for r in rows), 'the short series has an explicit run past N = 2')
vf = [l.split() for l in open(results + '/voidFree.txt') if not l.startswith('#') and l.split()[2:3] in (['voidFree'], ['voidFraction'])]
check(len(vf) == 4, 'voidFree: 4 runs, found %d' % len(vf))
for r in vf:
    check(abs(float(r[3]) / float(r[4]) - 1) < 1e-6, '%s alpha_p %s: drag %s N/m^3 = analytic %s' % (r[2], r[1], r[3], r[4]))
errors = [l.split() for l in open(results + '/voidFree.txt') if l.startswith('error')]
check(len(errors) == 2 and all(math.isfinite(float(e[3])) for e in errors), 'voidFree: 2 error rows')
for png in ('dragSource.png', 'voidFree.png'):
    check(os.path.getsize(os.path.join(results, png)) > 10000, png + ' written')
sys.exit(0 if passed() else 1)
PYEOF
