# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Restart of a coupled run: base case A (coarse, two-way) run continuously
# 0 -> 0.02 s, and split: 0 -> 0.01 s, then a second run from the written
# 0.01 (startFrom latestTime: gas fields binary, uniform/demState and
# uniform/demCloudState) to 0.02 s.  At 0.02 s the DEM states (particle ids,
# positions, velocities, angular velocities at full precision), the mass
# account and the pressure drop must agree.
# Tolerance: the restart files hold every quantity at full precision (the
# gas fields in binary, the DEM state at max_digits10), so the continued
# run repeats the same arithmetic up to round-off (found: |dx| ~ 1e-16 m,
# |dv| ~ 1e-13 m/s, |dw| ~ 1e-10 rad/s, dp identical to its 9 printed
# digits); 1e-9 m / 1e-9 m/s / 1e-6 rad/s and 1e-6 Pa leave room only for
# round-off amplified over 0.01 s, nothing a wrong or missing restart
# quantity gives (a lost RNG state, mass accumulator or contact history
# changes the particle set or shifts particles by >> 1e-6 m).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
top=$(pwd)

mkdir "$top/continuous" "$top/split"
cd "$top/continuous"
coupledCase 0.02 0.01
cp -r 0 constant system "$top/split/"
pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -30 log.pneuBendFoam; exit 1; }

cd "$top/split"
foamDictionary -entry endTime -set 0.01 system/controlDict > /dev/null
pneuBendFoam > log.first 2>&1 || { tail -30 log.first; exit 1; }
foamDictionary -entry endTime -set 0.02 system/controlDict > /dev/null
pneuBendFoam > log.second 2>&1 || { tail -30 log.second; exit 1; }
grep -q 'demCloud demCloud: restart from' log.second || { echo "FAIL: no DEM restart"; exit 1; }
grep 'demCloud demCloud: restart from' log.second

"$PNEUBEND_PYTHON" - "$top/continuous" "$top/split" <<'PYEOF'
import sys
import numpy as np
a, b = sys.argv[1], sys.argv[2]

def state(case):
    lines = open(case + '/0.02/uniform/demState').read().split('\n')
    account = [l for l in lines if l.startswith('account ')][0]
    k = [i for i, l in enumerate(lines) if l.startswith('particles ')][0]
    n = int(lines[k].split()[1])
    rows = np.array([[float(x) for x in lines[k + 1 + i].split()[:12]] for i in range(n)])
    rows = rows[np.argsort(rows[:, 0])]
    return account, rows

acA, pA = state(a)
acB, pB = state(b)
ok = True
print('continuous: %s' % acA)
print('split:      %s' % acB)
ok = ok and acA.split()[1] == acB.split()[1] and acA.split()[3] == acB.split()[3]
ok = ok and pA.shape == pB.shape and np.array_equal(pA[:, 0], pB[:, 0])
if ok:
    dx = np.abs(pA[:, 3:6] - pB[:, 3:6]).max()
    dv = np.abs(pA[:, 6:9] - pB[:, 6:9]).max()
    dw = np.abs(pA[:, 9:12] - pB[:, 9:12]).max()
    print('%d particles; max |dx| %.3e m, |dv| %.3e m/s, |dw| %.3e rad/s' % (len(pA), dx, dv, dw))
    ok = dx < 1e-9 and dv < 1e-9 and dw < 1e-6
else:
    print('FAIL: particle sets differ')
dpA = np.loadtxt(a + '/postProcessing/pressureDrop/0/pressureDrop.dat')
import glob
files = glob.glob(b + '/postProcessing/pressureDrop/*/pressureDrop.dat')
dpB = np.loadtxt(max(files, key=lambda f: float(f.split('/')[-2])))
ddp = abs(dpA[-1, 3] - dpB[-1, 3])
print('dp at 0.02 s: continuous %.9g Pa, split %.9g Pa (difference %.2e)' % (dpA[-1, 3], dpB[-1, 3], ddp))
ok = ok and abs(dpA[-1, 0] - 0.02) < 1e-12 and abs(dpB[-1, 0] - 0.02) < 1e-12 and ddp < 1e-6
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
PYEOF
