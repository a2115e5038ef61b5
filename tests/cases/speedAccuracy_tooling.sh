# label: benchmark
# timeout: 300
#------------------------------------------------------------------------------
# The speed-accuracy tooling (benchmarks/speedAccuracy/run) end to end in its
# -short mode: its own tiny reference (coarse base case A, 2 D horizontal
# pipe, to t = 0.06 s), the short variants generated from that state and run
# over 0.01 s, twice each (-repeat 2, the default), the metrics, the table and
# the chart (a check of the tooling, not a result).  Checks: every run has its
# 2 timing files with a CPU time (user + system) above 0 and at most 1.1 x the
# wall time x the processes; the table has one row per short variant with a
# finite CPU time per simulated second, its spread, the repeats, speed-up,
# the secondary times, worst error and the per-group errors, and the repeats'
# metrics agree; the groups' noise table; the PNG has its 6 panels (named in
# the table, the image's size); the variants really differ where they should
# (the reseeded injector changes the particles, the doubled gas step halves
# the gas steps in the window, the DEM step is doubled in the case); -resume
# keeps every run and rewrites the table; -resume -seeds 4 -repeat 3
# -calibrate -only gasStep2x adds a seed and a repeat (7 runs), each run
# with the kernel benchmark's figure before it (or n/a if it is not built).
#------------------------------------------------------------------------------
# (the benchmark copies $PNEUBEND_TUTORIALS/pneumaticBend/baseCaseA: give it
# the case's tracked files only, whatever was run in the tutorial before)
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
copyTutorial baseCaseA "$PWD/tutorials/pneumaticBend/baseCaseA"
export PNEUBEND_TUTORIALS=$PWD/tutorials
mkdir -p benchmarks
cp -r "$PNEUBEND_DIR/benchmarks/speedAccuracy" benchmarks/
rm -rf benchmarks/speedAccuracy/work benchmarks/speedAccuracy/results
cd benchmarks/speedAccuracy

./run -short -j 1 > log.run 2>&1 || { cat log.run; exit 1; }
echo "run -short: $(grep -c ' done (' log.run) runs done"
./run -short -resume > log.resume 2>&1 || { cat log.resume; exit 1; }
cp results/speedAccuracy_short.md results/first.md
cp results/speedAccuracy_short.png results/first.png
./run -short -resume -seeds 4 -repeat 3 -calibrate -only gasStep2x > log.more 2>&1 || { cat log.more; exit 1; }
echo "run -short -resume -seeds 4 -repeat 3 -calibrate -only gasStep2x: $(grep -c ' done (' log.more) runs done"

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, os, re, struct, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, passed


def tables(path):
    """The markdown tables of a file, each a list of rows of cells."""
    found, current = [], None
    for l in open(path).read().split('\n'):
        if l.startswith('| '):
            if current is None:
                current = []
                found.append(current)
            current.append([c.strip() for c in l.strip().strip('|').split('|')])
        else:
            current = None
    return found


def table(tabs, first):
    """The table whose header starts with FIRST: (header, rows)."""
    for t in tabs:
        if t[0][:len(first)] == first:
            return t[0], [r for r in t[1:] if not r[0].startswith('---')]
    return [], []


def timing(folder):
    """A run folder's timing file as a dict of word lists (None if missing)."""
    path = 'work/short/%s/timing' % folder
    if not os.path.exists(path):
        return None
    return dict((l.split()[0], l.split()[1:]) for l in open(path) if l.strip())


variants = [l.split()[0] for l in open('variants')
            if l.strip() and not l.startswith('#') and l.split()[1] == 'yes']
runs = ['reference.seed%d' % i for i in (1, 2, 3)] + variants[1:]

# The repeats: 2 timing files per run, CPU within (0, 1.1 x wall x processes]
for run in runs:
    ok, text = True, []
    for folder in (run, run + '.repeat2'):
        t = timing(folder)
        if t is None:
            ok = False
            text.append('%s: no timing' % folder)
            continue
        cpu, wall, n = float(t['cpu'][0]), float(t['wall'][0]), int(t['processes'][0])
        user, system = float(t['user'][0]), float(t['system'][0])
        ok = ok and 0 < cpu <= 1.1*wall*n and abs(cpu - user - system) < 0.011 \
            and float(t['executionTime'][0]) > 0 and len(t['load']) == 4
        text.append('%s CPU %.2f s, wall %.2f s x %d' % (folder, cpu, wall, n))
    check(ok, 'repeats: ' + '; '.join(text))

md = 'results/first.md'
tabs = tables(md)
text = open(md).read()
header, summary = table(tabs, ['#', 'variant'])
names = [r[1] for r in summary]
check(names == variants, 'summary rows %s = the short variants %s' % (names, variants))
columns = ['CPU per simulated second [s/s]', 'CPU spread min-max [s/s]', 'repeats', 'speed-up',
           'load-normalised time [s]', 'wall time [s]', 'worst error', 'metrics beyond noise',
           'dp error', 'exit velocity error', 'bend contacts error', 'bend forces error', 'rope error',
           'repeats\' metrics']
check(all(c in header for c in columns), 'summary columns: %s' % ', '.join(columns))
for r in summary:
    cells = dict(zip(header, r))
    try:
        cpu = float(cells['CPU per simulated second [s/s]'])
        lo, hi = (float(x) for x in cells['CPU spread min-max [s/s]'].split('-'))
        values = [float(cells[k]) for k in ('speed-up', 'load-normalised time [s]', 'wall time [s]',
                                             'worst error')]
        groups = [float(cells[k].split()[0]) for k in columns[8:13]]
    except (KeyError, ValueError):
        cpu, lo, hi, values, groups = 0, 1, 0, [], []
    check(cpu > 0 and lo <= cpu <= hi and all(math.isfinite(v) and v >= 0 for v in values + groups)
          and len(values) == 4 and len(groups) == 5
          and cells.get('repeats') == ('3 x 2' if r[1] == 'reference' else '2')
          and cells.get('repeats\' metrics', '').startswith('the same'),
          '%-10s CPU %s (%s) s/s over %s repeats, speed-up %s, worst error %s (%s); repeats: %s'
          % (r[1], cells.get('CPU per simulated second [s/s]'), cells.get('CPU spread min-max [s/s]'),
             cells.get('repeats'), cells.get('speed-up'), cells.get('worst error'),
             cells.get('worst metric'), cells.get('repeats\' metrics')))
_, resolution = table(tabs, ['group'])
check(len(resolution) == 5 and all(re.match(r'noise 2s = \S+; variants beyond it: \d+ of 4$', r[2])
                                   for r in resolution),
      'noise per group: %s' % '; '.join('%s: %s' % (r[0].split(' (')[0], r[2]) for r in resolution))
_, errors = table(tabs, ['variant', 'dp [Pa]'])
check([r[0] for r in errors] == variants and len(errors[0]) == 18,
      'error table: one row per variant, %d metrics' % (len(errors[0]) - 1 if errors else 0))
numbers = [c.split()[0] for r in errors for c in r[1:]]
check(all(math.isfinite(float(c)) for c in numbers), 'error table: every metric finite (%d values)' % len(numbers))
_, runTable = table(tabs, ['run', 'repeat'])
check(len(runTable) == 2*len(runs), 'runs table: %d runs (%d x 2)' % (len(runTable), len(runs)))
check(re.search(r'nproc \d+;', text) and 'Load average (1 min) at the runs\' starts: ' in text
      and 'Calibration: n/a (-noCalibrate)' in text, 'machine: nproc, load averages, no calibration in -short')
png = open('results/first.png', 'rb').read()
width, height = struct.unpack('>II', png[16:24])
panels = re.search(r'^Chart: `speedAccuracy_short.png`, (\d+) panels: (.*)\.$', text, re.M)
check(png[:8] == b'\x89PNG\r\n\x1a\n' and width >= 1200 and height >= 1200 and panels
      and panels.group(1) == '6', 'chart PNG %d x %d px, %s panels (%s)'
      % (width, height, panels.group(1) if panels else '?', panels.group(2) if panels else ''))

w = 'work/short/'
check(open(w + 'reference.seed1/0.07/lagrangian/demCloud/positions', 'rb').read()
      != open(w + 'reference.seed2/0.07/lagrangian/demCloud/positions', 'rb').read(),
      'the reseeded reference run has other particles than seed 1')
steps = {v: len(re.findall(r'^Time = ', open(w + v + '/log.pneuBendFoam').read(), re.M))
         for v in ('reference.seed1', 'gasStep2x')}
check(steps['gasStep2x'] * 2 == steps['reference.seed1'] == 50,
      'gas steps in the window: reference %(reference.seed1)d, gasStep2x %(gasStep2x)d' % steps)
cloud = open(w + 'demStep2x/constant/cloudProperties').read()
check(re.search(r'^timeStep\s+4e-06;', cloud, re.M) is not None, 'demStep2x runs with timeStep 4e-06')
resume = open('log.resume').read()
check(resume.count(' was done') == 2*len(runs) and ' done (' not in resume,
      '-resume: every run kept (%d), table rewritten' % resume.count(' was done'))

# -resume -seeds 4 -repeat 3 -calibrate -only gasStep2x: 7 new runs, calibrated
more = open('log.more').read()
new = ['reference.seed%d.repeat3' % i for i in (1, 2, 3, 4)] + ['reference.seed4', 'reference.seed4.repeat2',
                                                               'gasStep2x.repeat3']
kernel = os.path.join(os.environ['PNEUBEND_DIR'], 'build', 'demKernel', 'benchmarkBend')
calibrations = [(timing(f) or {}).get('calibration', ['missing']) for f in new]


def figure(c):
    try:
        return float(c[0]) if len(c) == 1 else 0.0
    except ValueError:
        return 0.0


if os.access(kernel, os.X_OK):
    ok = all(figure(c) > 0 for c in calibrations)
else:
    ok = all(c[0] == 'n/a' for c in calibrations)
check(more.count(' done (') == 7 and more.count(' was done') == 2*(3 + 1) and ok,
      '-resume -seeds 4 -repeat 3 -calibrate: %d runs done, %d kept; calibrations %s'
      % (more.count(' done ('), more.count(' was done'), ', '.join(' '.join(c) for c in calibrations)))
header, summary = table(tables('results/speedAccuracy_short.md'), ['#', 'variant'])
repeats = [dict(zip(header, r)).get('repeats') for r in summary]
check([r[1] for r in summary] == ['reference', 'gasStep2x'] and repeats == ['4 x 3', '3'],
      'after it: rows %s, repeats %s' % ([r[1] for r in summary], repeats))
print('PASS' if passed() else 'FAIL')
sys.exit(0 if passed() else 1)
PYEOF
