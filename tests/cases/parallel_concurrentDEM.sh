# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# concurrentDEM decomposed: the DEM thread of every processor steps its
# particles and exchanges them and their ghosts with the other processors
# (mpiExchange, a communicator of its own) while the main thread solves the
# gas with OpenFOAM's Pstream (MPI_THREAD_MULTIPLE, which pneuBendFoam asks
# for: mpiThreadSupport.C).  parallel_cloudAgreement's case (coarse base case
# A, laminar gas solved to round-off, the exact pipe wall, the dense cluster
# sliding round the bend and the inlet's injection; 100 gas steps of 2e-4 s)
# with `concurrentDEM on`, run
#   serial      concurrentDEM on (the reference: the same lagged coupling)
#   np 3        parallel_cloudAgreement's cut (the inlet in two halves, the
#               pipe 0.06 m downstream of it, the bend at 45 deg),
#               concurrentDEM on
#   np 3 seq    the same decomposition, concurrentDEM off (what the lag
#               changes: the concurrent run must not be this one)
#   np 3 split  as np 3, stopped at 0.01 s and restarted from the
#               processors' latest time
# Checks at t = 0.02 s: the np 3 concurrent run says MPI gave
# MPI_THREAD_MULTIPLE and its profile books the DEM on its thread, and on a
# machine of fewer than 6 cores it warns that its 6 threads share cores; the same
# particles as the serial concurrent run, every position within 1e-9 m and
# velocity within 1e-7 m/s (parallel_cloudAgreement's round-off), the same
# injected/exited/lost counts, the mass balance closed on every processor
# and in total, particles moved between processors; the sequential np 3 run
# differs from it by more than that (the DEM saw another gas field), so the
# agreement is that of the concurrent coupling, not of the sequential one;
# the split run continues as the straight np 3 run (1e-12 m, 1e-10 m/s: the
# lagged source is in each processor's restart state).
#------------------------------------------------------------------------------
set -o pipefail
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }

mkdir serial && cd serial || exit 1
decomposableCase 0.02 0.02 || exit 1
foamDictionary -entry concurrentDEM -set on constant/cloudProperties > /dev/null
cd .. || exit 1
for run in np3 np3seq np3split; do cp -r serial "$run"; done
foamDictionary -entry concurrentDEM -set off np3seq/constant/cloudProperties > /dev/null
foamDictionary -entry endTime -set 0.01 np3split/system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.01 np3split/system/controlDict > /dev/null

( cd serial && pneuBendFoam > log.pneuBendFoam 2>&1 ) || { tail -30 serial/log.pneuBendFoam; fail "the serial run"; }
for run in np3 np3seq np3split; do
    ( cd "$run" && manualDecomposition 3 ) || fail "decomposePar of $run"
    ( cd "$run" && mpirun --allow-run-as-root --oversubscribe -np 3 pneuBendFoam -parallel \
          > log.pneuBendFoam 2>&1 < /dev/null ) \
        || { tail -30 "$run/log.pneuBendFoam"; fail "the $run run"; }
done
# the split run: stopped at 0.01 s, restarted from its processors' latest time
foamDictionary -entry endTime -set 0.02 np3split/system/controlDict > /dev/null
( cd np3split && mpirun --allow-run-as-root --oversubscribe -np 3 pneuBendFoam -parallel \
      > log.restart 2>&1 < /dev/null ) || { tail -30 np3split/log.restart; fail "the np3split restart"; }

"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import glob, os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, stateParticles, checkCloudBalances
import numpy as np
t = '0.02'
def counts(log):
    return re.findall(r'demCloud demCloud: (\d+) in domain, (\d+) injected, (\d+) exited, (\d+) lost, (\d+) back', log)[-1]
logs = {run: open('%s/log.pneuBendFoam' % run).read() for run in ('serial', 'np3', 'np3seq')}
serial = stateParticles(['serial/%s/uniform/demState' % t])
check(len(serial) > 300, 'serial: %d particles at t = %s s' % (len(serial), t))
log = logs['np3']
check('concurrentDEM: the DEM exchanges on its thread beside the gas solve (MPI_THREAD_MULTIPLE)' in log,
      'np 3: decomposed with the DEM on its own thread (MPI_THREAD_MULTIPLE)')
check('concurrentDEM: the DEM and coupling lines ran on the DEM thread' in log,
      'np 3: the run profile books the DEM on its thread')
# (3 processes on this machine's cores: fewer than 2 per process)
import multiprocessing
if multiprocessing.cpu_count() < 6:
    check('a DEM thread beside each gas solve needs 2 cores per process' in log,
          'np 3 on %d cores: the log warns that the threads share cores' % multiprocessing.cpu_count())
check('concurrentDEM' not in logs['np3seq'].split('Starting time loop')[-1],
      'np 3 sequential: no DEM thread')
rows = {}
for run in ('np3', 'np3seq'):
    rows[run] = stateParticles(sorted(glob.glob('%s/processor*/%s/uniform/demState' % (run, t))))
    check(rows[run].shape == serial.shape and np.array_equal(rows[run][:, 0], serial[:, 0]),
          '%s: the same %d particle ids as serial (%d)' % (run, len(serial), len(rows[run])))
if rows['np3'].shape == serial.shape:
    dx = np.abs(rows['np3'][:, 3:6] - serial[:, 3:6]).max()
    dv = np.abs(rows['np3'][:, 6:9] - serial[:, 6:9]).max()
    check(dx < 1e-9, 'np 3 concurrent: largest position difference %.2e m from serial concurrent (< 1e-9)' % dx)
    check(dv < 1e-7, 'np 3 concurrent: largest velocity difference %.2e m/s from serial concurrent (< 1e-7)' % dv)
if rows['np3seq'].shape == serial.shape:
    dvSeq = np.abs(rows['np3seq'][:, 6:9] - serial[:, 6:9]).max()
    check(dvSeq > 1e-5, 'np 3 sequential: %.2e m/s from serial concurrent (> 1e-5: the lag shows)' % dvSeq)
split = stateParticles(sorted(glob.glob('np3split/processor*/%s/uniform/demState' % t)))
restartLog = open('np3split/log.restart').read()
check('concurrentDEM restart with the lagged DEM step\'s source' in restartLog,
      'np 3 split at 0.01 s: the restart takes the lagged step\'s source')
if split.shape == rows['np3'].shape and np.array_equal(split[:, 0], rows['np3'][:, 0]):
    dxs = np.abs(split[:, 3:6] - rows['np3'][:, 3:6]).max()
    dvs = np.abs(split[:, 6:9] - rows['np3'][:, 6:9]).max()
    check(dxs < 1e-12 and dvs < 1e-10, 'np 3 stopped at 0.01 s and restarted: %.2e m, %.2e m/s from the straight '
          'run at 0.02 s (< 1e-12, 1e-10: it continues as the straight run)' % (dxs, dvs))
else:
    check(False, 'np 3 split: the same particles as the straight run (%d, %d)' % (len(split), len(rows['np3'])))
check(counts(log) == counts(logs['serial']),
      'np 3: in domain/injected/exited/lost/inlet %s, serial %s' % (counts(log), counts(logs['serial'])))
checkCloudBalances('np 3', log, len(rows['np3']))
moved = [int(m) for m in re.findall(r'(\d+) particles moved between processors', log)]
check(sum(moved) > 0, 'np 3: %d particle transfers between processors' % sum(moved))
finish()
PY
echo PASS
