#!/usr/bin/python3
"""coupledSummary.py RUNS STUDYCSV: the coupled wall and mesh comparison.

RUNS holds the runs of `coupled` (base case A as the bend study runs it, with
one setting changed); STUDYCSV is the bend study's results/runs.csv, whose
base case A runs at three injection seeds give the reference and its noise.
For each quantity q of the bend halves (pw and pp: onset rate, mean
simultaneous contacts, normal and tangential force per contact) and of the
gas and the rope (pressure drop, exit velocity, exit position, dispersion at
y/D = 3 and 10), a run's difference from the seeds' mean m is given in units
of the noise of that difference, z = (q - m) / (s sqrt(1 + 1/n)) with s the
seeds' sample standard deviation and n their number; |z| <= 2 is "within the
noise".  The run of base case A itself (seed 12345) is first compared with the
study's run of the same seed: if they differ, the study's noise was made by
other code, and the summary says so.  Writes Markdown to standard output;
exits 1 when a run is missing or incomplete.
"""
import csv
import importlib.machinery
import importlib.util
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.join(here, '..', '..')
_loader = importlib.machinery.SourceFileLoader(
    'studyReport', os.path.join(top, 'tutorials', 'pneumaticBend', 'study', 'report'))
_spec = importlib.util.spec_from_loader('studyReport', _loader)
study = importlib.util.module_from_spec(_spec)
_loader.exec_module(study)

QUANTITIES = [('%s_%s_%s' % (half, kind, q), '%s %s %s' % (half, kind, label))
              for half in ('lower', 'upper') for kind in ('pw', 'pp')
              for q, label in (('onsetRate', 'onsets/s'), ('meanContacts', 'mean contacts'),
                               ('normalForcePerContact', 'Fn per contact [N]'),
                               ('tangentialForcePerContact', 'Ft per contact [N]'))] + [
    ('dp', 'dp [Pa]'), ('exitUM', 'exit velocity [m/s]'), ('exitXMean', 'exit x/D mean'),
    ('dispersion_y3', 'dispersion y/D 3'), ('dispersion_y10', 'dispersion y/D 10')]
WITHIN = 2.0
SAME_SEED_RTOL = 1e-6      # the csv's 8 significant digits


def studyRows(path):
    with open(path) as f:
        return {r['run']: r for r in csv.DictReader(f)}


def main(runsDir, csvPath):
    rows = studyRows(csvPath)
    seedRows = [r for n, r in sorted(rows.items()) if n.startswith(study.BASE)]
    n = len(seedRows)
    if n < 2:
        sys.exit('coupledSummary.py: %s: fewer than two base case A runs for the noise' % csvPath)
    ref = {}
    for key, _ in QUANTITIES:
        values = [float(r[key]) for r in seedRows]
        ref[key] = (study.mean(values), study.std(values))
    members = open(os.path.join(runsDir, 'members')).read().split()
    runs = {m: study.readRun(runsDir, m) for m in members}
    out = []
    add = out.append
    add('# The coupled wall and mesh comparison (base case A)\n\n')
    add('Base case A at speed fast, 3 s, statistics over 1.5-3 s, one setting changed per run (`coupledRuns`), '
        'against the bend study\'s base case A at %d seeds (%s). z = (run - seeds\' mean) / (s sqrt(1 + 1/%d)), '
        's the seeds\' sample standard deviation; |z| <= %g is within the noise.\n\n'
        % (n, ', '.join(r['seed'] for r in seedRows), n, WITHIN))
    failed = False
    for m in members:
        r = runs[m]
        add('- `%s`: %s; CPU %.0f s, wall %.0f s\n' % (m, r['status'], r['cpuTime'], r['clockTime']))
        failed |= r['status'] != 'complete'
    add('\n')
    same = runs.get(study.BASE)
    studySame = rows.get(study.BASE)
    if same and studySame and same['status'] == 'complete':
        worst = max(abs(same['scalars'].get(k, math.nan) - float(studySame[k]))
                    / max(abs(float(studySame[k])), 1e-30) for k, _ in QUANTITIES)
        if worst <= SAME_SEED_RTOL:
            add('The run `%s` reproduces the study\'s run of seed %s (largest relative difference %.1e over the '
                'quantities below): the study\'s noise is this code\'s.\n\n' % (study.BASE, studySame['seed'], worst))
        else:
            add('**The run `%s` differs from the study\'s run of seed %s** (largest relative difference %.2g): the '
                'study\'s seed noise was made by other code; the z values below compare across code versions.\n\n'
                % (study.BASE, studySame['seed'], worst))
    variants = [m for m in members if m != study.BASE]
    add('| quantity | seeds: mean ± s | ' + ' | '.join('%s (z)' % m for m in variants) + ' |\n')
    add('|---|---|' + '---|' * len(variants) + '\n')
    beyond = {m: [] for m in variants}
    for key, label in QUANTITIES:
        mu, s = ref[key]
        cells = []
        for m in variants:
            v = runs[m]['scalars'].get(key, math.nan)
            z = (v - mu)/(s*math.sqrt(1 + 1.0/n)) if s > 0 else math.nan
            if not abs(z) <= WITHIN:
                beyond[m].append('%s (z = %.1f)' % (label, z))
            cells.append('%.4g (%+.1f)' % (v, z))
        add('| %s | %.4g ± %.2g | %s |\n' % (label, mu, s, ' | '.join(cells)))
    add('\n')
    for m in variants:
        if runs[m]['status'] != 'complete':
            add('- `%s`: no results (%s).\n' % (m, runs[m]['status']))
        elif beyond[m]:
            add('- `%s`: %d of %d quantities beyond the noise: %s.\n'
                % (m, len(beyond[m]), len(QUANTITIES), ', '.join(beyond[m])))
        else:
            add('- `%s`: all %d quantities within the noise.\n' % (m, len(QUANTITIES)))
    sys.stdout.write(''.join(out))
    return 1 if failed else 0


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
