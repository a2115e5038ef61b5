# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# The cloud decomposed with the gas: base case A (coarse mesh, two-way
# coupled, 100 gas steps of 2e-4 s, the exact pipe wall) with a dense
# cluster of 300 particles sliding round the bend's outer wall (manual
# injection) and the inlet's mass-flow injection, run in serial and with
# `mpirun -np N pneuBendFoam -parallel` over decompositions that cut
#   np 2: the bend at 45 deg (the cluster crosses it, in contact with the
#         wall and each other);
#   np 3: the inlet in two halves (z < 0, z > 0: each injects its own
#         particles) and the pipe 0.06 m downstream of it (the injected
#         particles cross it, and the line where the three meet), and the
#         bend at 45 deg;
#   np 4: slabs along the pipe (the inlet's 60 mm, to x = -0.2 m, to the
#         bend at 45 deg, the rest), so that processors 0 and 2, 1 and 3 lie
#         far apart: the DEM's exchanges go between neighbours only, and the
#         log must name 1, 2, 2 and 1 neighbours (np 2: 1 and 1; np 3: 2 each).
# Checks against the serial run at t = 0.02 s (each processor's
# uniform/demState, full precision): the same particles (ids), every
# position within 1e-9 m and velocity within 1e-7 m/s (the gas is solved
# to 1e-13 here, so the runs differ by round-off in the order of the
# sums, which a chaotic granular flow amplifies but not to 1e-9 in 100
# steps; a laminar gas: coupled_functions' decomposableCase), the same injected/exited/lost counts, the mass balance closed on
# every processor and in total; particles did move between processors.
# The processors' states are compared, not a reconstruction.
#------------------------------------------------------------------------------
set -o pipefail
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }

mkdir serial && cd serial || exit 1
decomposableCase 0.02 0.02 || exit 1
cd .. || exit 1
for np in 2 3 4; do cp -r serial np$np; done

( cd serial && pneuBendFoam > log.pneuBendFoam 2>&1 ) || { tail -30 serial/log.pneuBendFoam; fail "the serial run"; }

mpi=(mpirun --allow-run-as-root --oversubscribe)
for np in 2 3 4; do
    ( cd "np$np" && manualDecomposition "$np" ) || fail "decomposePar of np $np"
    ( cd "np$np" && "${mpi[@]}" -np "$np" pneuBendFoam -parallel > log.pneuBendFoam 2>&1 ) \
        || { tail -30 "np$np/log.pneuBendFoam"; fail "the run on $np processors"; }
done

"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import glob, os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, stateParticles, checkCloudBalances
import numpy as np
t = '0.02'
serialLog = open('serial/log.pneuBendFoam').read()
serial = stateParticles(['serial/%s/uniform/demState' % t])
def counts(log):
    return re.findall(r'demCloud demCloud: (\d+) in domain, (\d+) injected, (\d+) exited, (\d+) lost, (\d+) back', log)[-1]
check(len(serial) > 300, 'serial: %d particles at t = %s s' % (len(serial), t))
expectedNeighbours = {2: [1, 1], 3: [2, 2, 2], 4: [1, 2, 2, 1]}
for np_ in (2, 3, 4):
    log = open('np%d/log.pneuBendFoam' % np_).read()
    m = re.search(r'neighbours per processor:((?: \d+)+)', log)
    neighbours = [int(n) for n in m.group(1).split()] if m else None
    check(neighbours == expectedNeighbours[np_],
          'np %d: DEM neighbours per processor %s (expected %s)' % (np_, neighbours, expectedNeighbours[np_]))
    states = sorted(glob.glob('np%d/processor*/%s/uniform/demState' % (np_, t)))
    check(len(states) == np_, 'np %d: a demState per processor (%d)' % (np_, len(states)))
    rows = stateParticles(states)
    same = rows.shape == serial.shape and np.array_equal(rows[:, 0], serial[:, 0])
    check(same, 'np %d: the same %d particle ids as serial (%d)' % (np_, len(serial), len(rows)))
    if same:
        dx = np.abs(rows[:, 3:6] - serial[:, 3:6]).max()
        dv = np.abs(rows[:, 6:9] - serial[:, 6:9]).max()
        check(dx < 1e-9, 'np %d: largest position difference %.2e m (< 1e-9)' % (np_, dx))
        check(dv < 1e-7, 'np %d: largest velocity difference %.2e m/s (< 1e-7)' % (np_, dv))
    check(counts(log) == counts(serialLog),
          'np %d: in domain/injected/exited/lost/inlet %s, serial %s' % (np_, counts(log), counts(serialLog)))
    checkCloudBalances('np %d' % np_, log, len(rows))
    moved = [int(m) for m in re.findall(r'(\d+) particles moved between processors', log)]
    check(sum(moved) > 0, 'np %d: %d particle transfers between processors' % (np_, sum(moved)))
finish()
PY
echo PASS
