# label: coupled
# timeout: 600
#------------------------------------------------------------------------------
# concurrentDEM on (cloudProperties): the DEM step on a thread of its own,
# beside the gas solve of the same gas step, against a copy of the gas
# velocity of the step's start; the gas step takes the drag source of the DEM
# step that ran beside the previous gas step (the run's first step is
# sequential).  Coarse case A from t = 0 to 0.02 s with a write at 0.01 s:
#   sequential      concurrentDEM off (the default)
#   concurrent      concurrentDEM on, run twice
# Checks: both concurrent runs give the same particles to the last bit (no
# data race: the threads share nothing while they run); none is lost; mass
# and the interphase momentum of every DEM step balance to round-off; the DEM
# ran on its thread (the profile's wait line); the headline numbers agree with
# the sequential run: the mean pressure drop to 1e-3 relative, the mean
# particle velocity to 1e-3 relative and the mean position to 1e-5 m.  The
# source comes one gas step (2e-4 s) late: in this start-up, where the
# injected count grows from 0 to 90 over the 100 gas steps and the particles'
# drag carries a few per cent of the pressure drop, the late source is up to
# a few per cent low at the start and 1 % at the end, so dp is low by 1-4e-4
# at every write (measured); the particles see the gas of the step's start
# in both runs and relax on the drag time of about 0.1 s.  In a developed,
# statistically steady flow the lag costs nothing measurable (the chart).
# With dragSource semiImplicit (its source linearised about the gas velocity
# its DEM step saw, dragVelocity()) concurrent and sequential agree to the
# same tolerances.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
coupledCase 0.02 0.01
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
cp constant/cloudProperties constant/cloudProperties.orig

for variant in sequential concurrent1 concurrent2 semiSequential semiConcurrent; do
    cp constant/cloudProperties.orig constant/cloudProperties
    case $variant in
        sequential) ;;
        concurrent*) echo "concurrentDEM on;" >> constant/cloudProperties ;;
        semiSequential)
            foamDictionary -entry dragSource -set semiImplicit constant/cloudProperties > /dev/null ;;
        semiConcurrent)
            echo "concurrentDEM on;" >> constant/cloudProperties
            foamDictionary -entry dragSource -set semiImplicit constant/cloudProperties > /dev/null ;;
    esac
    rm -rf 0.01 0.02 postProcessing
    pneuBendFoam > log.$variant 2>&1 || { tail -30 log.$variant; exit 1; }
    mkdir -p result.$variant
    cp -r 0.02/lagrangian result.$variant/
    cp postProcessing/pressureDrop/0/pressureDrop.dat result.$variant/
done

"$PNEUBEND_PYTHON" - <<'PYEOF'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, vectors, meanVector, checkCloudBalances

def result(variant):
    base = 'result.%s/lagrangian/demCloud/' % variant
    rows = [l.split() for l in open('result.%s/pressureDrop.dat' % variant) if not l.startswith('#')]
    dp = sum(float(r[3]) for r in rows) / len(rows)
    return vectors(base + 'positions'), vectors(base + 'U'), dp, open('log.%s' % variant).read()

seq = result('sequential')
for variant in ('sequential', 'concurrent1', 'concurrent2', 'semiSequential', 'semiConcurrent'):
    positions, velocities, dp, log = result(variant)
    checkCloudBalances(variant, log, len(positions))

c1, c2 = result('concurrent1'), result('concurrent2')
check(c1[0] == c2[0] and c1[1] == c2[1] and c1[2] == c2[2],
      'the two concurrent runs agree to the last bit (%d particles, dp %.9f = %.9f Pa)' % (len(c1[0]), c1[2], c2[2]))
m = re.search(r'waiting for the DEM thread\s+(\S+) s', c1[3])
check(m is not None and 'concurrentDEM: the DEM and coupling lines ran on the DEM thread' in c1[3],
      'concurrent: the run profile books the DEM on its thread (wait %s s)' % (m.group(1) if m else '?'))
check('waiting for the DEM thread' not in seq[3], 'sequential: no DEM thread')

def agree(run, base, what):
    check(len(run[0]) == len(base[0]), '%s: particle count %d = sequential %d' % (what, len(run[0]), len(base[0])))
    dpError = abs(run[2] - base[2]) / base[2]
    check(dpError < 1e-3, '%s: mean pressure drop %.6f Pa, sequential %.6f (relative %.1e < 1e-3)'
          % (what, run[2], base[2], dpError))
    mu, ms = meanVector(run[1]), meanVector(base[1])
    uError = max(abs(a - b) for a, b in zip(mu, ms)) / max(abs(c) for c in ms)
    check(uError < 1e-3, '%s: mean particle velocity relative difference %.1e < 1e-3' % (what, uError))
    xError = max(abs(a - b) for a, b in zip(meanVector(run[0]), meanVector(base[0])))
    check(xError < 1e-5, '%s: mean particle position difference %.1e m < 1e-5 m' % (what, xError))

agree(c1, seq, 'explicit')
semiSeq, semiConc = result('semiSequential'), result('semiConcurrent')
check('semiImplicit drag balance' in semiConc[3] and 'concurrentDEM: the DEM and coupling lines ran' in semiConc[3],
      'semiImplicit concurrent: the implicit drag and the DEM thread both ran')
agree(semiConc, semiSeq, 'semiImplicit')
finish()
PYEOF
