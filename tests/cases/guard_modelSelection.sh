# label: guard
# timeout: 400
#------------------------------------------------------------------------------
# modelSelection auto picks the least model from the case's numbers and
# prints every choice with its reason; each decision is flipped here by its
# threshold in modelSelectionCoeffs (one gas step per run, coarse case A):
#   - default thresholds on case A (mass loading 2.1, injected solids
#     fraction 0.004, ~4 collisions per particle): voidFree, particle
#     contacts on, multiRate on, timeStep = deltaT/n, the largest with >= 30
#     sub-steps per Hertz contact and <= 0.1 T_R (checked against the times
#     the log reports);
#   - oneWayMassLoading 10 -> oneWay; particleContactCollisions 100 -> off;
#     multiRateSolidsFraction 1e-3 -> off; stepsPerContact 60 -> a smaller
#     step;
#   - voidFractionSolidsFraction 1e-3 -> voidFraction;
#   - a bad value of modelSelection or of a threshold stops with a message
#     naming the dictionary, the entry and the allowed values or range.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
coupledCase 0.0002 1
cp constant/cloudProperties constant/cloudProperties.orig

runWith()
{
    local log=$1; shift
    cp constant/cloudProperties.orig constant/cloudProperties
    printf '%s\n' "modelSelection auto;" "$@" >> constant/cloudProperties
    rm -rf 0.0002
    pneuBendFoam > "$log" 2>&1
}

runWith log.default || { tail -30 log.default; exit 1; }
runWith log.flipped "modelSelectionCoeffs { oneWayMassLoading 10; particleContactCollisions 100; multiRateSolidsFraction 1e-3; stepsPerContact 60; }" \
    || { tail -30 log.flipped; exit 1; }
runWith log.voidFraction "modelSelectionCoeffs { voidFractionSolidsFraction 1e-3; }" \
    || { tail -30 log.voidFraction; exit 1; }
sed -i 's/modelSelection auto;/modelSelection automatic;/' constant/cloudProperties
pneuBendFoam > log.badMode 2>&1 && { echo "FAIL modelSelection automatic was accepted"; exit 1; }
runWith log.badThreshold "modelSelectionCoeffs { stepsPerContact 5; }" \
    && { echo "FAIL stepsPerContact 5 was accepted"; exit 1; }

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, re, sys
ok = True
def check(cond, text):
    global ok
    print(('ok   ' if cond else 'FAIL ') + text)
    ok = ok and cond

def decisions(name):
    log = open(name).read()
    get = lambda pattern: (re.search(pattern, log, re.M) or [None, None])[1]
    return log, {
        'coupling': get(r'^    coupling (\w+) \(case: '),
        'particleParticle': get(r'^    particleParticle (\w+) \(case: '),
        'multiRate': get(r'^    multiRate (\w+) \(case: '),
        'timeStep': get(r'^    timeStep (\S+) s = deltaT/'),
        'running': get(r'^demCloud demCloud: coupling (\w+), interpolation'),
        'subStep': get(r'^    DEM sub-step (\S+) s: Rayleigh time'),
    }

log, d = decisions('log.default')
check(d['coupling'] == 'voidFree' and d['running'] == 'voidFree', 'default: coupling voidFree (%s)' % d)
check(d['particleParticle'] == 'on', 'default: particle-particle contacts on')
check(d['multiRate'] == 'on', 'default: multiRate on')
tc = float(re.search(r'Hertz contact time at \S+ m/s (\S+) s', log).group(1))
tr = float(re.search(r'Rayleigh time (\S+) s \(dt/T_R', log).group(1))
deltaT = 2e-4
n = math.ceil(deltaT / min(tc / 30, 0.1 * tr) - 1e-9)
check(d['timeStep'] is not None and abs(float(d['timeStep']) - deltaT / n) < 1e-12
      and abs(float(d['subStep']) - deltaT / n) < 1e-12,
      'default: timeStep %s = deltaT/%d (t_c %.3g s, T_R %.3g s), used by the run' % (d['timeStep'], n, tc, tr))
check(all(k in log for k in ('mass loading', 'collision number')), 'reasons give the numbers')

log, f = decisions('log.flipped')
check(f['coupling'] == 'oneWay' and f['running'] == 'oneWay', 'oneWayMassLoading 10: coupling oneWay')
check(f['particleParticle'] == 'off', 'particleContactCollisions 100: particle-particle contacts off')
check(f['multiRate'] == 'off', 'multiRateSolidsFraction 1e-3: multiRate off')
check(float(f['timeStep']) < float(d['timeStep']), 'stepsPerContact 60: smaller DEM step (%s < %s)'
      % (f['timeStep'], d['timeStep']))

log, v = decisions('log.voidFraction')
check(v['coupling'] == 'voidFraction' and v['running'] == 'voidFraction',
      'voidFractionSolidsFraction 1e-3: coupling voidFraction')

bad = open('log.badMode').read()
check("Entry 'modelSelection'" in bad and 'auto' in bad and 'manual' in bad,
      'bad modelSelection: error names the entry and the allowed values')
bad = open('log.badThreshold').read()
check("Entry 'stepsPerContact'" in bad and 'modelSelectionCoeffs' in bad and 'allowed range' in bad,
      'bad threshold: error names the dictionary, the entry and the range')
sys.exit(0 if ok else 1)
PYEOF
