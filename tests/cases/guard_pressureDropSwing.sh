# label: guard
# timeout: 400
#------------------------------------------------------------------------------
# The guard of a gas that oscillates without diverging (pneuBendFoam's
# pressureDropSwing.H): base case A at 16 m/s (the sweeps' top gas velocity)
# with speed fast's DEM step and drag source but the fixed gas step of
# 1e-3 s that speed fast had before its Courant target (Co about 8.2),
# particles injected from t = 0.  Its pressure drop alternates from step to
# step once the particles are in (about 40/470 Pa at 0.6 s in a longer run,
# measured 2026-12-17); the run must stop
# with the guard's FatalError before t = 0.3 s, naming the measured swing,
# the Courant number and the safe gas step.  Checks and their tolerances:
#   - non-zero exit, the message, at a time past the guard's start (one
#     flow-through time, printed at start-up) and before the end time;
#   - its Courant number within 7.5-9 (the fixed step's 8.2 of the 3 s run;
#     the start of the injection moves it by a few %) and its safe step
#     deltaT x 6.5/Co to the message's 6 digits (1e-5 relative);
#   - its swing relative to the mean is past the limit 0.1, so is the
#     window ending at each of the 19 steps before (pressureDrop.dat,
#     written every step here, 8 digits; 1e-6: the file's rounding), and
#     the window ending 20 steps before is not (or was not checked yet),
#     i.e. the guard stopped at the 20th step in a row past its limit (an
#     oscillation that persists; the message says how many) and computes
#     the same dp as the pressureDrop function object's dp_piezometric.
# The counterpart that must not trip (the same case at speed fast's Courant
# target) is tests/cases/coupled_fastCourant.sh.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
copyTutorial baseCaseA swing
cd swing
sed -i "s/^speed .*/speed       fast;/" system/caseSettings
sed -i "s/^Uinlet .*/Uinlet          (16 0 0);/" 0/U
sed -i 's/writeInterval   10;/writeInterval   1;/' system/controlDict
# (the controlDict and cloudProperties include these last: they override)
cat > system/controlDict.short <<'EOF'
adjustTimeStep  no;     // the fixed 1e-3 s of speed fast before its Courant target
deltaT          1e-3;
endTime         0.3;
EOF
cat > constant/cloudProperties.short <<'EOF'
injectionStartTime 0;
analysis { windowStart 0; }
EOF
blockMesh > log.blockMesh 2>&1
status=0
pneuBendFoam > log.pneuBendFoam 2>&1 || status=$?
tail -n 30 log.pneuBendFoam | grep -A8 "oscillates" || true
STATUS=$status "$PNEUBEND_PYTHON" - <<'PYEOF'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish

log = open('log.pneuBendFoam').read()
check(int(os.environ['STATUS']) != 0, 'pneuBendFoam stopped with exit status %s' % os.environ['STATUS'])
m = re.search(r'The gas oscillates from step to step at t = (\S+) s: over the last (\d+) gas steps the piezometric'
              r' pressure drop inlet-outlet swings between (\S+) and (\S+) Pa, a mean step-to-step swing of (\S+) Pa'
              r' = (\S+) of the mean pressure drop \(limit (\S+),', log)
check(m is not None, "the guard's message: the swing")
if not m:
    finish()
tStop, window, dpMin, dpMax, swing, relSwing, limit = m.groups()
tStop, window, limit, relSwing = float(tStop), int(window), float(limit), float(relSwing)
start = float(re.search(r'Pressure-drop swing guard: .* from t = (\S+) s', log).group(1))
check(start < tStop < 0.3, 'stopped at t = %g s, after the guard\'s start %g s and before the end 0.3 s' % (tStop, start))
c = re.search(r'The maximum Courant number is (\S+) at deltaT (\S+) s\.  Safe gas step: deltaT <= (\S+) s'
              r' \(Courant number 6\.5,', log)
check(c is not None, "the guard's message: the Courant number and the safe gas step")
if c:
    co, dt, safe = (float(x) for x in c.groups())
    check(7.5 <= co <= 9 and dt == 1e-3, 'Courant number %g (7.5-9) at deltaT %g s' % (co, dt))
    check(abs(safe - dt*6.5/co) <= 1e-5*safe, 'safe gas step %g s = deltaT x 6.5/Co (%g s)' % (safe, dt*6.5/co))
check(window == 20 and limit == 0.1 and relSwing > limit,
      'swing %s Pa = %g of the mean (window %d steps, limit %g)' % (swing, relSwing, window, limit))

# The same dp from the function object, every step up to the step before the stop
rows = [l.split() for l in open('postProcessing/pressureDrop/0/pressureDrop.dat') if not l.startswith('#')]
t = [float(r[0]) for r in rows]
dp = [float(r[4]) for r in rows]
check(abs(t[-1] + 1e-3 - tStop) < 1e-9, 'pressureDrop.dat ends one step before the stop (t = %g s)' % t[-1])
def relativeSwing(end):
    w = dp[end - window:end]
    sw = sum(abs(w[i] - 0.5*(w[i - 1] + w[i + 1])) for i in range(1, window - 1))/(window - 2)
    return sw/max(sum(abs(x) for x in w)/window, 0.5*1.225*16**2)


n = len(dp)
past = [relativeSwing(n - k) for k in range(0, window - 1)]
check(min(past) > limit*(1 - 1e-6),
      'the windows ending at each of the %d steps before the stop: swing past the limit (the smallest %.4g)'
      % (window - 1, min(past)))
check('past it at each of the last %d steps' % window in log, 'the message: past the limit at each of the last %d steps' % window)
end = n - (window - 1)
if end >= window and t[end - 1] >= start:
    check(relativeSwing(end) <= limit*(1 + 1e-6),
          'the window ending %d steps before the stop: %.4g of the mean, within the limit' % (window, relativeSwing(end)))
else:
    print('     (the window ending %d steps before the stop was before the guard\'s start: not checked)' % window)
check(float(dpMin) <= min(dp[-window + 1:]) + 1e-3 and max(dp[-window + 1:]) <= float(dpMax) + 1e-3,
      "the message's range %s..%s Pa holds the function object's dp of the window" % (dpMin, dpMax))
finish()
PYEOF
