# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Restarts of a decomposed cloud: coupled_functions' decomposableCase (base
# case A coarse, laminar gas solved to round-off, the bend cluster and the
# inlet's injection, written at 0.01 and 0.02 s), decomposed over 2
# processors across the bend (manualDecomposition 2).  At t = 0.02 s:
#   1. decomposed, restarted at 0.01 s from its own processor*/0.01 (startFrom
#      latestTime) = the uninterrupted decomposed run: positions within
#      1e-12 m, velocities within 1e-10 m/s (the same decomposition, the
#      same operations: round-off only from the restart's full-precision
#      text);
#   2. serial to 0.01 s, then decomposePar -time 0.01 and
#      pneuBendDEMState -decompose (each particle to its cell's processor),
#      decomposed to 0.02 s = the serial run;
#   3. decomposed to 0.01 s, then reconstructPar -time 0.01 and
#      pneuBendDEMState -reconstruct, serial to 0.02 s = the serial run;
# 2 and 3 within 1e-9 m and 1e-7 m/s, as parallel_cloudAgreement (the
# summation order of the decomposed force sums differs).  The same
# particles and mass account in all; a decomposePar'd serial state without
# pneuBendDEMState -decompose stops (every processor would hold every
# particle) instead of running with the particles duplicated.
#------------------------------------------------------------------------------
set -o pipefail
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)

mkdir serial && cd serial || exit 1
decomposableCase 0.02 0.01 || exit 1
cd .. || exit 1
cp -r serial parallel
( cd serial && pneuBendFoam > log.pneuBendFoam 2>&1 ) || { tail -30 serial/log.pneuBendFoam; fail "the serial run"; }
( cd parallel && manualDecomposition 2 && "${mpi[@]}" pneuBendFoam -parallel > log.pneuBendFoam 2>&1 ) \
    || { tail -30 parallel/log.pneuBendFoam; fail "the decomposed run"; }

# 1. decomposed restart
cp -r parallel restart1
rm -rf restart1/processor*/0.02
( cd restart1 && "${mpi[@]}" pneuBendFoam -parallel > log.restart 2>&1 ) \
    || { tail -30 restart1/log.restart; fail "the decomposed restart"; }

# 2. serial -> decomposed
cp -r serial restart2
rm -rf restart2/0.02
(
    cd restart2 || exit 1
    manualDecomposition 2 -time 0.01 || exit 1
    # decomposePar copied the serial uniform/ into both processors: the
    # particles twice; the run must refuse that
    if "${mpi[@]}" pneuBendFoam -parallel > log.duplicated 2>&1; then
        echo "FAIL: the decomposed run with every particle on both processors ran"; exit 1
    fi
    echo "decomposePar without pneuBendDEMState -decompose: stopped with '$(grep -m1 -o 'demState[^.]*' log.duplicated | head -c 160)'"
    rm -rf processor*/0.02
    pneuBendDEMState -decompose -time 0.01 > log.pneuBendDEMState 2>&1 || { tail log.pneuBendDEMState; exit 1; }
    "${mpi[@]}" pneuBendFoam -parallel > log.restart 2>&1 || { tail -30 log.restart; exit 1; }
) || fail "serial -> decomposed restart"

# 3. decomposed -> serial
cp -r parallel restart3
rm -rf restart3/processor*/0.02 restart3/0.0*
(
    cd restart3 || exit 1
    reconstructPar -time 0.01 > log.reconstructPar 2>&1 || { tail log.reconstructPar; exit 1; }
    pneuBendDEMState -reconstruct -time 0.01 > log.pneuBendDEMState 2>&1 || { tail log.pneuBendDEMState; exit 1; }
    pneuBendFoam > log.restart 2>&1 || { tail -30 log.restart; exit 1; }
) || fail "decomposed -> serial restart"

"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import glob, os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, stateParticles
import numpy as np
t = '0.02'
def states(case):
    files = sorted(glob.glob('%s/processor*/%s/uniform/demState' % (case, t)))
    return stateParticles(files or ['%s/%s/uniform/demState' % (case, t)])
def account(case, log):
    return re.findall(r': (\d+) in domain, (\d+) injected, (\d+) exited, (\d+) lost, (\d+) back',
                      open(os.path.join(case, log)).read())[-1]
serial, parallel = states('serial'), states('parallel')
check(len(serial) > 300, 'serial: %d particles at t = %s s' % (len(serial), t))
for case, reference, name, tx, tv in (
        ('restart1', parallel, 'decomposed restart vs decomposed', 1e-12, 1e-10),
        ('restart2', serial, 'serial -> decomposed vs serial', 1e-9, 1e-7),
        ('restart3', serial, 'decomposed -> serial vs serial', 1e-9, 1e-7)):
    rows = states(case)
    same = rows.shape == reference.shape and np.array_equal(rows[:, 0], reference[:, 0])
    check(same, '%s: the same %d particles (%d)' % (name, len(reference), len(rows)))
    if same:
        dx = np.abs(rows[:, 3:6] - reference[:, 3:6]).max()
        dv = np.abs(rows[:, 6:9] - reference[:, 6:9]).max()
        check(dx < tx, '%s: largest position difference %.2e m (< %g)' % (name, dx, tx))
        check(dv < tv, '%s: largest velocity difference %.2e m/s (< %g)' % (name, dv, tv))
    check(account(case, 'log.restart') == account('serial', 'log.pneuBendFoam'),
          '%s: account %s, serial %s' % (name, account(case, 'log.restart'), account('serial', 'log.pneuBendFoam')))
finish()
PY
echo PASS
