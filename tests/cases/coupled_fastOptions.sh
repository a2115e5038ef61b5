# label: coupled
# timeout: 600
#------------------------------------------------------------------------------
# The two coupling-cost options against the reference treatment, on coarse
# case A from t = 0 to 0.02 s (two-way, ~90 particles):
#   reference       interpolationInterval 1, multiRate off
#   interval10      gas velocity at the particles refreshed every 10 DEM
#                   sub-steps (the drag law every sub-step)
#   multiRate       free particles advanced over the whole gas step
# Checks: every run loses no particle and balances mass and interphase
# momentum to round-off; multiRate really flies most particle-steps free;
# the headline numbers agree with the reference: pressure drop to 1e-5
# relative (the particles change it by ~1e-3), mean particle velocity to
# 1e-4 relative and mean position to 1e-6 m (the held gas velocity moves by
# at most 10 sub-steps x 1e-6 s x 12 m/s = 0.12 mm, a 2 % change across a
# cell; the free flight's error is ~1e-9 m per gas step, see MultiRateTest).
# The cellPoint tetrahedron search (cellPointTetSearch, the particle's last
# tetrahedron tried first) is checked against interpolationCellPoint's own
# search at every interpolation of the reference run (debug switch
# demCloud): the same gas velocity to the last bit.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
coupledCase 0.02 0.02
foamDictionary -entry timeStep -set 1e-6 constant/cloudProperties > /dev/null
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
cp constant/cloudProperties constant/cloudProperties.orig

for variant in reference interval10 multiRate; do
    cp constant/cloudProperties.orig constant/cloudProperties
    case $variant in
        reference)  echo "interpolationInterval 1; multiRate off;" >> constant/cloudProperties ;;
        interval10) echo "interpolationInterval 10; multiRate off;" >> constant/cloudProperties ;;
        multiRate)  echo "interpolationInterval 1; multiRate on;" >> constant/cloudProperties ;;
    esac
    rm -rf 0.02 postProcessing
    pneuBendFoam > log.$variant 2>&1 || { tail -30 log.$variant; exit 1; }
    mkdir -p result.$variant
    cp -r 0.02/lagrangian result.$variant/
    cp postProcessing/pressureDrop/0/pressureDrop.dat result.$variant/
done

# The reference again, every interpolation compared with OpenFOAM's search
cp constant/cloudProperties.orig constant/cloudProperties
echo "interpolationInterval 1; multiRate off;" >> constant/cloudProperties
cp system/controlDict system/controlDict.orig
echo "DebugSwitches { demCloud 1; }" >> system/controlDict
rm -rf 0.02 postProcessing
pneuBendFoam > log.tetCheck 2>&1 || { tail -30 log.tetCheck; exit 1; }
cp system/controlDict.orig system/controlDict

"$PNEUBEND_PYTHON" - <<'PYEOF'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, vectors, meanVector, checkCloudBalances

def result(variant):
    base = 'result.%s/lagrangian/demCloud/' % variant
    positions = vectors(base + 'positions')
    velocities = vectors(base + 'U')
    rows = [l.split() for l in open('result.%s/pressureDrop.dat' % variant) if not l.startswith('#')]
    log = open('log.%s' % variant).read()
    return positions, velocities, float(rows[-1][3]), log

ref = result('reference')
for variant in ('reference', 'interval10', 'multiRate'):
    positions, velocities, dp, log = result(variant)
    checkCloudBalances(variant, log, len(positions))
    if variant == 'reference':
        continue
    check(len(positions) == len(ref[0]), '%-10s particle count %d = reference %d' % (variant, len(positions), len(ref[0])))
    dpError = abs(dp - ref[2]) / ref[2]
    check(dpError < 1e-5, '%-10s pressure drop %.6f Pa, reference %.6f (relative %.1e < 1e-5)' % (variant, dp, ref[2], dpError))
    mu, mr = meanVector(velocities), meanVector(ref[1])
    uError = max(abs(a - b) for a, b in zip(mu, mr)) / max(abs(c) for c in mr)
    check(uError < 1e-4, '%-10s mean particle velocity relative difference %.1e < 1e-4' % (variant, uError))
    mx, mxr = meanVector(positions), meanVector(ref[0])
    xError = max(abs(a - b) for a, b in zip(mx, mxr))
    check(xError < 1e-6, '%-10s mean particle position difference %.1e m < 1e-6 m' % (variant, xError))

log = ref[3]
freeLog = open('log.multiRate').read()
m = re.search(r'\((\S+) particle-steps at the DEM sub-step, (\S+) of them in free flight\)', freeLog)
share = float(m.group(2)) / float(m.group(1))
check(share > 0.3, 'multiRate: %.0f %% of the particle-steps in free flight' % (100 * share))
m = re.search(r'tetrahedron search checked against interpolationCellPoint: (\d+) interpolations, largest difference (\S+) m/s',
              open('log.tetCheck').read())
check(m is not None and int(m.group(1)) > 1000 and float(m.group(2)) == 0,
      'cellPoint tetrahedron search: %s interpolations, largest difference from interpolationCellPoint %s m/s (must be 0)'
      % (m.group(1), m.group(2)) if m else 'cellPoint tetrahedron search: no check line in log.tetCheck')
finish()
PYEOF
