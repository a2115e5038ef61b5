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
#         bend at 45 deg.
# Checks against the serial run at t = 0.02 s (each processor's
# uniform/demState, full precision): the same particles (ids), every
# position within 1e-9 m and velocity within 1e-7 m/s (the gas is solved
# to 1e-13 here, so the runs differ by round-off in the order of the
# sums, which a chaotic granular flow amplifies but not to 1e-9 in 100
# steps; laminar gas, see below), the same injected/exited/lost counts, the mass balance closed on
# every processor and in total; particles did move between processors.
# The processors' states are compared, not a reconstruction.
#------------------------------------------------------------------------------
set -o pipefail
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }

mkdir serial && cd serial || exit 1
coupledCase 0.02 0.02 || exit 1
# Full-precision output; the gas laminar and solved to round-off (the
# decomposed and the serial linear solvers then agree to 7e-11 m/s in U
# after 10 steps).  With k-epsilon and wall functions the decomposed gas of
# OpenFOAM v1912 alone (no cloud) differs from the serial one by up to
# 1 % in k, epsilon and p_rgh in the bend's wall cells after 10 steps (found
# here, open: benchmarks/coupledRun/README.md), which would swamp the
# particles' agreement; the cloud's own decomposition is what this tests
sed -i 's/^simulationType .*/simulationType laminar;/' constant/turbulenceProperties
foamDictionary -entry writePrecision -set 17 system/controlDict > /dev/null
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
for s in p_rgh p_rghFinal; do
    foamDictionary -entry "solvers/$s" -set "{ solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0; }" system/fvSolution > /dev/null
done
for s in '"(U|k|epsilon)"' '"(U|k|epsilon)Final"'; do
    foamDictionary -entry "solvers/$s" -set "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-13; relTol 0; }" system/fvSolution > /dev/null
done
foamDictionary -entry multiRate -set off constant/cloudProperties > /dev/null
foamDictionary -entry wallSurface -set bendGeometry constant/cloudProperties > /dev/null
foamDictionary -entry manualInjection -set '"bendCluster"' constant/cloudProperties > /dev/null

# The cluster: a lattice (3.2 mm, particles of radius 1.4 mm) in the bend
# between 20 and 40 deg, 8-20 mm from the outer wall, moving along the
# bend at 5 m/s
"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import math
R, r, a = 0.05, 0.025, 1.4e-3
rows = []
for i in range(7):
    theta = math.radians(20 + i*3.2)
    for j in range(5):
        rho = R + r - 0.008 - j*3.2e-3
        for k in range(9):
            z = (k - 4)*3.2e-3
            if (rho - R)**2 + z*z > (r - a - 1e-3)**2:
                continue
            x, y = rho*math.sin(theta), R - rho*math.cos(theta)
            rows.append('%.9g %.9g %.9g %.9g %.9g 0 0 0 0 %g' % (x, y, z, 5*math.cos(theta), 5*math.sin(theta), a))
open('bendCluster', 'w').write('\n'.join(rows) + '\n')
print('bendCluster: %d particles' % len(rows))
PY
postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1 || { tail log.writeCellCentres; exit 1; }
cd .. || exit 1
for np in 2 3; do cp -r serial np$np; done

( cd serial && pneuBendFoam > log.pneuBendFoam 2>&1 ) || { tail -30 serial/log.pneuBendFoam; fail "the serial run"; }

# Manual decompositions by cell centre (bend angle 45 deg: x + y = R)
decompose() {
    local np=$1
    (
    cd "np$np" || exit 1
    "$PNEUBEND_PYTHON" - "$np" <<'PY' || exit 1
import re, sys
np = int(sys.argv[1])
text = open('0/C').read()
body = text[text.index('internalField'):]
n = int(re.search(r'nonuniform List<vector>\s*(\d+)', body).group(1))
cells = re.findall(r'\(([-+.\deE]+) ([-+.\deE]+) ([-+.\deE]+)\)', body)[:n]
R = 0.05
procs = []
for x, y, z in cells:
    x, y, z = float(x), float(y), float(z)
    upper = x > 0 and x + y > R
    if np == 2:
        procs.append(1 if upper else 0)
    elif x < -0.44:
        procs.append(0 if z < 0 else 1)
    else:
        procs.append(0 if upper else 2)
out = ['FoamFile { version 2.0; format ascii; class labelList; object cellDecomposition; }',
       str(n), '(', *map(str, procs), ')']
open('constant/cellDecomposition', 'w').write('\n'.join(out) + '\n')
print('np %d: cells per processor %s' % (np, [procs.count(p) for p in range(np)]))
PY
    cat > system/decomposeParDict <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $np;
method          manual;
coeffs          { dataFile "cellDecomposition"; }
DICT
    decomposePar > log.decomposePar 2>&1 || { tail log.decomposePar; exit 1; }
    )
}

mpi=(mpirun --allow-run-as-root --oversubscribe)
for np in 2 3; do
    decompose $np || fail "decomposePar of np $np"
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
for np_ in (2, 3):
    log = open('np%d/log.pneuBendFoam' % np_).read()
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
