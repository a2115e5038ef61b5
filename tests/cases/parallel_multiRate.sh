# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Multi-rate stepping decomposed: parallel_cloudAgreement's case (coarse
# base case A, laminar gas solved to round-off, the exact pipe wall, the
# dense cluster sliding round the bend and the inlet's injection; 100 gas
# steps of 2e-4 s = 100 DEM sub-steps each) with `multiRate on`
# (maxReach 4 mm, so that the injected particles at 7-10 m/s qualify), run
#   serial, multiRate on   (the reference)
#   serial, multiRate off  (what free flight changes)
#   np 3 (parallel_cloudAgreement's: the inlet cut in two halves, the pipe
#   0.06 m downstream of it and the bend at 45 deg), multiRate on.
# A decomposed run frees only particles clear of the other processor's
# domain (pneuBendDEM/FreeFlight.hpp), a subset of serial's free ones, so
# its trajectories lie between the two serial runs': every particle (by
# id) must agree with the serial multi-rate run within the serial runs'
# own difference (free flight's integration error, the only thing the
# subsets change) plus the decomposed round-off of parallel_cloudAgreement
# (1e-9 m, 1e-7 m/s); free particle-steps in the decomposed run, fewer than
# serial's (the cut through the inlet passes through the injected
# particles, the ones that fly free); the same injected/exited/lost counts and the mass balance
# closed; the momentum balance (drag on the particles against the gas
# source) over all processors to round-off.
#------------------------------------------------------------------------------
set -o pipefail
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }

mkdir serial && cd serial || exit 1
decomposableCase 0.02 0.02 || exit 1
foamDictionary -entry multiRate -set on constant/cloudProperties > /dev/null
foamDictionary -entry multiRateCoeffs -set "{ maxReach 4e-3; }" constant/cloudProperties > /dev/null
cd .. || exit 1
for run in serialOff np3; do cp -r serial "$run"; done
foamDictionary -entry multiRate -set off serialOff/constant/cloudProperties > /dev/null

for run in serial serialOff; do
    ( cd "$run" && pneuBendFoam > log.pneuBendFoam 2>&1 ) || { tail -30 "$run/log.pneuBendFoam"; fail "the $run run"; }
done
for np in 3; do
    ( cd "np$np" && manualDecomposition "$np" ) || fail "decomposePar of np $np"
    ( cd "np$np" && mpirun --allow-run-as-root --oversubscribe -np "$np" pneuBendFoam -parallel \
          > log.pneuBendFoam 2>&1 < /dev/null ) \
        || { tail -30 "np$np/log.pneuBendFoam"; fail "the multi-rate run on $np processors"; }
done

"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import glob, os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, stateParticles, checkCloudBalances
import numpy as np
t = '0.02'
def counts(log):
    return re.findall(r'demCloud demCloud: (\d+) in domain, (\d+) injected, (\d+) exited, (\d+) lost, (\d+) back', log)[-1]
def freeSteps(log):
    m = re.findall(r'\(([0-9.e+]+) particle-steps at the DEM sub-step, ([0-9.e+]+) of them in free flight', log)
    return float(m[-1][0]), float(m[-1][1])
logs = {run: open('%s/log.pneuBendFoam' % run).read() for run in ('serial', 'serialOff', 'np3')}
serial = stateParticles(['serial/%s/uniform/demState' % t])
off = stateParticles(['serialOff/%s/uniform/demState' % t])
check(len(serial) > 300, 'serial: %d particles at t = %s s' % (len(serial), t))
steps, free = freeSteps(logs['serial'])
check(free > 0.02*steps, 'serial multi-rate: %.4g of %.4g particle-steps in free flight' % (free, steps))
same = off.shape == serial.shape and np.array_equal(off[:, 0], serial[:, 0])
check(same, 'serial, multiRate off: the same particles')
dxOff = np.abs(off[:, 3:6] - serial[:, 3:6]).max() if same else 0.0
dvOff = np.abs(off[:, 6:9] - serial[:, 6:9]).max() if same else 0.0
print('serial multiRate off against on: %.3g m, %.3g m/s' % (dxOff, dvOff))
for np_ in (3,):
    log = logs['np%d' % np_]
    rows = stateParticles(sorted(glob.glob('np%d/processor*/%s/uniform/demState' % (np_, t))))
    same = rows.shape == serial.shape and np.array_equal(rows[:, 0], serial[:, 0])
    check(same, 'np %d: the same %d particle ids as serial (%d)' % (np_, len(serial), len(rows)))
    if same:
        dx = np.abs(rows[:, 3:6] - serial[:, 3:6]).max()
        dv = np.abs(rows[:, 6:9] - serial[:, 6:9]).max()
        check(dx <= dxOff + 1e-9, 'np %d: largest position difference %.3g m (<= %.3g + 1e-9)' % (np_, dx, dxOff))
        check(dv <= dvOff + 1e-7, 'np %d: largest velocity difference %.3g m/s (<= %.3g + 1e-7)' % (np_, dv, dvOff))
    check(counts(log) == counts(logs['serial']),
          'np %d: in domain/injected/exited/lost/inlet %s, serial %s' % (np_, counts(log), counts(logs['serial'])))
    checkCloudBalances('np %d' % np_, log, len(rows))
    stepsNp, freeNp = freeSteps(log)
    check(0 < freeNp < free, 'np %d: %.4g particle-steps in free flight, fewer than serial %.4g (those within '
          'reach of another domain are sub-stepped)' % (np_, freeNp, free))
    moved = [int(m) for m in re.findall(r'(\d+) particles moved between processors', log)]
    check(sum(moved) > 0, 'np %d: %d particle transfers between processors' % (np_, sum(moved)))
# the momentum balance over all processors (the drag impulse on the particles
# against the gas source's integral: equal to round-off; once the master's
# own impulse against the global integral, relative error up to 4)
for run in ('serial', 'np3'):
    error = float(re.findall(r'largest relative momentum-balance error ([0-9.eE+-]+)', logs[run])[-1])
    check(error < 1e-10, '%s: largest relative momentum-balance error %.3g (< 1e-10)' % (run, error))
finish()
PY
echo PASS
