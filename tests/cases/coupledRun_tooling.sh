# label: benchmark
# timeout: 540
#------------------------------------------------------------------------------
# The coupled-run benchmark tooling (benchmarks/coupledRun/run) end to end in
# its -short mode: its own tiny developed state (coarse base case A to
# t = 0.03 s), the breakdown window, the gas alone on 1 core and on 2 cores
# (decomposePar, mpirun -np 2 -parallel, a few gas steps), solids flux x2 and
# x4, three mesh densities from t = 0, the coupled run with concurrentDEM on
# and decomposed over 2 processors (scotch, scotch with concurrentDEM on,
# hierarchical, and pneuBendDecompose's cuts along the pipe axis: axis,
# axisBalanced);
# then -log on the breakdown run's log (a check of the tooling, not a result).
# Checks: every table has its rows with finite numbers (the decomposed
# coupled rows with their DEM imbalance), the
# shares sum to 100 %, more solids flux gives more particles, more density
# more cells, the PNGs exist.
#------------------------------------------------------------------------------
# (the benchmark copies $PNEUBEND_TUTORIALS/pneumaticBend/baseCaseA: give it
# the case's tracked files only, whatever was run in the tutorial before)
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
copyTutorial baseCaseA "$PWD/tutorials/pneumaticBend/baseCaseA"
export PNEUBEND_TUTORIALS=$PWD/tutorials
mkdir -p benchmarks
cp -r "$PNEUBEND_DIR/benchmarks/coupledRun" benchmarks/
rm -rf benchmarks/coupledRun/work benchmarks/coupledRun/results
cd benchmarks/coupledRun

./run -short > log.run 2>&1 || { cat log.run; exit 1; }
./run -log work/short/breakdown/log.pneuBendFoam -name shortLog > log.log 2>&1 \
    || { cat log.log; exit 1; }

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, re, sys, os
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, passed

def tables(path):
    """{section title: rows (header first)} of a markdown file"""
    out, section, current = {}, None, None
    for l in open(path).read().split('\n'):
        if l.startswith('## '):
            section = l[3:].strip()
        if l.startswith('| '):
            if current is None:
                current = out.setdefault(section, [])
            row = [c.strip() for c in l.strip().strip('|').split('|')]
            if not row[0].startswith('---'):
                current.append(row)
        else:
            current = None
    return out

def finite(cells):
    try:
        return all(math.isfinite(float(c)) for c in cells)
    except ValueError:
        return False

breakdownRows = ['gas solve', 'DEM', 'DEM: neighbour search', 'DEM: particle-particle contacts',
                 'DEM: particle-wall contacts', 'DEM: integration', 'DEM: injection',
                 'DEM: free flight (multiRate)', 'coupling', 'coupling: cell location',
                 'coupling: interpolation and drag', 'coupling: source assembly',
                 'coupling: source smoothing',
                 'analysis', 'output', 'other', 'total']

def checkBreakdown(t, what):
    rows = t.get('Breakdown', [])[1:]
    check([r[0] for r in rows] == breakdownRows, '%s: breakdown rows %s' % (what, [r[0] for r in rows]))
    check(all(finite(r[1:]) for r in rows), '%s: breakdown numbers finite' % what)
    byName = {r[0]: [float(c) for c in r[1:]] for r in rows if finite(r[1:])}
    if 'total' in byName:
        parts = ['gas solve', 'DEM', 'coupling', 'analysis', 'output', 'other']
        total = sum(byName[p][0] for p in parts)
        check(abs(total - byName['total'][0]) <= 1e-3*byName['total'][0] + 1e-6 and byName['total'][1] > 0,
              '%s: parts sum to the total %.4g s (%.4g s/s)' % (what, byName['total'][0], byName['total'][1]))
        dem = sum(byName[r][0] for r in breakdownRows if r.startswith('DEM: '))
        check(abs(dem - byName['DEM'][0]) <= 1e-3*max(dem, 1e-9) + 1e-9, '%s: DEM lines sum to DEM' % what)

t = tables('results/coupledRun_short.md')
checkBreakdown(t, '-short')

cores = t.get('Cores', [])
names = [r[0] for r in cores[1:]]
check(names[:5] == ['gas alone, 1 core', 'gas alone, 2 cores', 'coupled: gas (PIMPLE loop)',
                    'coupled: total', 'coupled, 2 cores: concurrentDEM']
      and [n.split(' (')[0] for n in names[5:]] == ['coupled, 2 processors decomposed']*5
      and [n.split(' (')[1].split(';')[0] for n in names[5:]] == ['scotch', 'scotchConcurrent', 'hierarchical', 'axis', 'axisBalanced'],
      'cores rows %s' % names)
header = cores[0] if cores else []
for r in cores[1:]:
    cells = dict(zip(header, r))
    check(finite([cells['cells'], cells['wall time per gas step [s]'], cells['per simulated second [s/s]']])
          and float(cells['per simulated second [s/s]']) > 0,
          '%-26s %s s/s' % (r[0], cells['per simulated second [s/s]']))
for method in ('scotch', 'scotchConcurrent', 'hierarchical', 'axis', 'axisBalanced'):
    logD = open('work/short/decomposed_%s/log.pneuBendFoam' % method).read()
    check(re.search(r'^nProcs\s*:\s*2', logD, re.M) is not None and 'decomposed over 2 processors' in logD
          and '\nEnd' in logD and re.search(r'\(load imbalance: slowest/mean work [0-9.]+\)', logD) is not None,
          'the decomposed coupled run (%s) ran on 2 processes with its particles to its end' % method)
    check(('concurrentDEM: the DEM and coupling lines ran on the DEM thread' in logD) == (method == 'scotchConcurrent'),
          'the decomposed coupled run (%s): %s' % (method, 'a DEM thread' if method == 'scotchConcurrent' else 'no DEM thread'))
logC = open('work/short/concurrent/log.pneuBendFoam').read()
check('concurrentDEM: the DEM and coupling lines ran on the DEM thread' in logC and '\nEnd' in logC,
      'the coupled 2-core run ran the DEM on its thread to its end')
log2 = open('work/short/gasAlone/log.gas2').read()
check(re.search(r'^nProcs\s*:\s*2', log2, re.M) is not None and '\nEnd' in log2,
      'the 2-core gas run ran on 2 processes to its end')

particles = t.get('Scaling with the particle count', [])
check([r[0] for r in particles[1:]] == ['x1', 'x2', 'x4'] and all(finite(r[1:]) for r in particles[1:]),
      'particle scaling rows x1, x2, x4 with finite numbers')
if len(particles) == 4:
    means = [float(r[2]) for r in particles[1:]]
    check(means[0] < means[1] < means[2], 'mean particle count rises with the flux: %s' % means)
cellRows = t.get('Scaling with the cell count', [])
check(len(cellRows) == 4 and all(finite(r) for r in cellRows[1:]),
      'cell scaling: three densities with finite numbers')
if len(cellRows) == 4:
    counts = [int(r[1]) for r in cellRows[1:]]
    check(counts[0] < counts[1] < counts[2], 'cells rise with the density: %s' % counts)

machine = open('results/coupledRun_short.md').read()
check('Machine: `Linux' in machine and 'nproc' in machine and 'load average' in machine,
      'the table names the machine')

# -log on the breakdown's own log: the same breakdown
tl = tables('results/coupledRun_shortLog.md')
checkBreakdown(tl, '-log')
check(tl.get('Breakdown') == t.get('Breakdown'), '-log of the breakdown run gives the same table')

for png in ('coupledRun_short_breakdown.png', 'coupledRun_short_scaling.png',
            'coupledRun_shortLog_breakdown.png'):
    data = open('results/' + png, 'rb').read()
    check(data[:8] == b'\x89PNG\r\n\x1a\n' and len(data) > 10000, '%s written (%d bytes)' % (png, len(data)))
print('PASS' if passed() else 'FAIL')
sys.exit(0 if passed() else 1)
PYEOF
