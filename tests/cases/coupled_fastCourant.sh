# label: coupled
# timeout: 400
#------------------------------------------------------------------------------
# speed fast's gas step from its Courant target (pneuBendFoam's
# gasTimeStep.H; system/controlDict adjustTimeStep yes, maxCo 6.5, maxDeltaT
# 1e-3 s) where the fixed 1e-3 s oscillated: base case A at 16 m/s (the
# sweeps' top gas velocity), the tutorial's speed fast otherwise unchanged,
# particles injected from t = 0, to t = 0.3 s.  The counterpart of
# tests/cases/guard_pressureDropSwing.sh (the same case at the fixed step,
# which must trip the guard); this one must not.  Checks and tolerances:
#   - the run ends, without the guard's message, particles injected, mass
#     balanced (to 1e-12 kg: round-off);
#   - every gas step a whole number of DEM sub-steps of 4e-6 s (to 1e-6 of
#     a sub-step: the check demCloud makes), none above maxDeltaT, and the
#     Courant target at work: steps below 1e-3 s;
#   - from t = 0.05 s (the impulsive start settled) the logged Courant
#     number at most 6.5 x 1.02 (the step is cut to the target from the
#     last step's flux; one step's change of the flow moves it by less than
#     1 % in the longer run, 6.466 of 6.5);
#   - the write times hit exactly: time folders 0.1 and 0.2, their
#     uniform/time value within 1e-12 s of it;
#   - the steps towards a write time spread evenly: within a run of steps
#     of the same Courant limit (logged, in whole DEM steps) towards the
#     same write time, at most two lengths k and k - 1, none above it;
#   - a restart from the write time 0.2 s continues exactly (the exact start
#     time and 17-digit time folders, exactStartTime.H): the same gas steps
#     and pressure drop (pressureDrop.dat, every column) as the straight run
#     to 0.3 s, and its time folder 0.3 (gas fields, particles, DEM state)
#     the straight run's byte for byte;
#   - the pressure drop steady from step to step: from the guard's start
#     (one flow-through time), its step-to-step swing over every 20-step
#     window below 0.01 of the mean (pressureDrop.dat, every step; the
#     longer run: 0.001 with particles, the fixed 1e-3 s step: 0.17-1.5; the
#     guard's limit 0.1).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
copyTutorial baseCaseA fast16
cd fast16
sed -i "s/^speed .*/speed       fast;/" system/caseSettings
sed -i "s/^Uinlet .*/Uinlet          (16 0 0);/" 0/U
sed -i 's/writeInterval   10;/writeInterval   1;/' system/controlDict
cat > system/controlDict.short <<'EOF'
endTime         0.3;
EOF
cat > constant/cloudProperties.short <<'EOF'
injectionStartTime 0;
analysis { windowStart 0; }
EOF
blockMesh > log.blockMesh 2>&1
pneuBendFoam > log.pneuBendFoam 2>&1 || true
# The restart from the write time 0.2 s (startFrom latestTime), to the end
rm -rf ../restart
mkdir ../restart
cp -r 0 0.2 constant system ../restart/
(cd ../restart && pneuBendFoam > log.pneuBendFoam 2>&1) || true
"$PNEUBEND_PYTHON" - <<'PYEOF'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish

log = open('log.pneuBendFoam').read()
check(re.search(r'^End$', log, re.M) is not None, 'ran to the end')
check('oscillates from step to step' not in log, "no pressure-drop swing guard message")
mass = re.findall(r'demCloud mass: injected (\S+) kg .*\(difference (\S+) kg\)', log)
check(mass and float(mass[-1][0]) > 0 and abs(float(mass[-1][1])) < 1e-12,
      'particles injected (%s kg), mass balanced (%s kg)' % (mass[-1] if mass else ('?', '?')))

demStep = 4e-6
steps = [(int(k), float(dt), float(limit)) for dt, k, limit in
         re.findall(r'^deltaT = (\S+) \((\d+) DEM sub-steps; Courant target 6\.5: (\S+) s\)', log, re.M)]
check(len(steps) > 200, '%d gas steps logged with their DEM sub-steps' % len(steps))
check(all(abs(dt/demStep - k) < 1e-6 for k, dt, _ in steps) and all(dt <= 1e-3*(1 + 1e-12) for _, dt, _ in steps),
      'every gas step a whole number of DEM sub-steps, at most 1e-3 s')
check(min(dt for _, dt, _ in steps) < 1e-3, 'the Courant target cut the step: %g ... %g s'
      % (min(dt for _, dt, _ in steps), max(dt for _, dt, _ in steps)))
times = [float(x) for x in re.findall(r'^Time = (\S+)$', log, re.M)]
cos = [float(x) for x in re.findall(r'^Courant Number mean: \S+ max: (\S+)', log, re.M)]
# (one Courant number before the loop, then one before each step from the
# last step's flux and step: the one of the step to times[i] is cos[i + 2])
late = [co for t, co in zip(times, cos[2:]) if t >= 0.05]
check(late and max(late) <= 6.5*1.02, 'Courant number from t = 0.05 s at most %.4g (6.5 x 1.02)' % max(late))
for w in ('0.1', '0.2'):
    text = open(os.path.join(w, 'uniform', 'time')).read() if os.path.isfile(os.path.join(w, 'uniform', 'time')) else ''
    v = re.search(r'^value\s+(\S+);', text, re.M)
    check(v is not None and abs(float(v.group(1)) - float(w)) < 1e-12,
          'write time %s hit: value %s' % (w, v.group(1) if v else 'missing'))
# Towards one write time, while the Courant limit's whole DEM steps stay the
# same, at most two lengths (the first logged step is setInitial's, which the
# loop's first step sets again: the step to times[i] is steps[i + 1])
runs, current, ok = [], [], True
for (k, dt, limit), t in zip(steps[1:], times):
    m, interval = int(limit/demStep*(1 + 1e-9)), int((t - 1e-9)/0.1)
    if current and (m, interval) != current[0][:2]:
        runs.append(current)
        current = []
    current.append((m, interval, k))
runs.append(current)
for r in runs:
    ks = set(k for _, _, k in r)
    ok = ok and max(ks) <= r[0][0] and max(ks) - min(ks) <= 1
check(ok, 'within each of %d runs of one Courant limit towards one write time the steps differ by at most one DEM'
      ' step, none above the limit' % len(runs))

start = float(re.search(r'Pressure-drop swing guard: .* from t = (\S+) s', log).group(1))
rows = [l.split() for l in open('postProcessing/pressureDrop/0/pressureDrop.dat') if not l.startswith('#')]
t = [float(r[0]) for r in rows]
dp = [float(r[4]) for r in rows]
worst = 0
for j in range(20, len(dp) + 1):
    if t[j - 1] < start:
        continue
    w = dp[j - 20:j]
    s = sum(abs(w[i] - 0.5*(w[i - 1] + w[i + 1])) for i in range(1, 19))/18
    worst = max(worst, s/max(sum(abs(x) for x in w)/20, 0.5*1.225*16**2))
check(0 < worst < 0.01, 'pressure drop from t = %g s: largest step-to-step swing %.3g of the mean (< 0.01)'
      % (start, worst))
print('     dp at the end %.1f Pa, %d gas steps, %d DEM sub-steps at the last' % (dp[-1], len(steps), steps[-1][0]))

# The restart starts at the written run's exact time (uniform/time's value,
# not the folder name's 0.2), and continues exactly: the same gas steps
# (time names), every column of pressureDrop.dat, and the final time folder
# byte for byte
restartLog = open('../restart/log.pneuBendFoam').read()
stored = re.search(r'^value\s+(\S+);', open('0.2/uniform/time').read(), re.M)
started = re.search(r'^Start time 0\.2: the written run\'s exact time (\S+) s', restartLog, re.M)
check(stored is not None and float(stored.group(1)) != 0.2
      and started is not None and float(started.group(1)) == float(stored.group(1)),
      'the restart starts at the written exact time %s s, not at 0.2' % (stored.group(1) if stored else '?'))
straight = {r[0]: r for r in rows if float(r[0]) > 0.2}
restart = [l.split() for l in open('../restart/postProcessing/pressureDrop/0.2/pressureDrop.dat')
           if not l.startswith('#')] if os.path.isfile('../restart/postProcessing/pressureDrop/0.2/pressureDrop.dat') else []
check(restart and len(restart) == len(straight) and all(straight.get(r[0]) == r for r in restart),
      'the restart from 0.2 s: %d gas steps, each the straight run\'s time and pressure drop (%d after 0.2 s)'
      % (len(restart), len(straight)))
import filecmp
names = ['U', 'p_rgh', 'phi', 'k', 'epsilon', 'nut', 'uniform/demState', 'uniform/time',
         'lagrangian/demCloud/U', 'lagrangian/demCloud/positions']
same = [n for n in names if os.path.isfile(os.path.join('0.3', n)) and os.path.isfile(os.path.join('../restart/0.3', n))
        and filecmp.cmp(os.path.join('0.3', n), os.path.join('../restart/0.3', n), shallow=False)]
check(len(same) == len(names), 'the restart\'s time folder 0.3 is the straight run\'s byte for byte: %d of %d files (%s)'
      % (len(same), len(names), ', '.join(n for n in names if n not in same) or 'all'))
finish()
PYEOF
