# label: sweep
# timeout: 900
#------------------------------------------------------------------------------
# The bend study's tooling (tutorials/pneumaticBend/study): Allrun -short
# -coarse makes every run of studyRuns (a check of the tooling, not a
# result) and the report, which goes to runs/study/report/ (the study's own
# README.md stays as tracked).  Checks: the report has its eight sections
# and figures and one runs.csv row per run; the runs' archive
# (study/archive) gives the same report without the runs' fields, particles
# and mesh; the solids fraction along the riser and the bend plane's map
# against planted particles; every sweep member is mapped to
# a run by the settings the run has in its own dictionaries (a run removed
# stops the report naming the member; a run a guard stopped is listed with
# the guard's message); and the noise arithmetic against
# planted pressure drops: three seeds at 100, 102, 104 Pa give "102.00 ±
# 2.00", and a gas-velocity sweep whose ends differ by 5 Pa (1.77 sigma of a
# difference, 2 sqrt(2) sigma = 5.66 Pa) is within the noise, by 6 Pa
# (2.12 sigma) beyond it; compareWithSeeds' z values against planted pressure
# drops (a run, its seeds' mean and --versus another setting).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
mkdir pneumaticBend
cp "$PNEUBEND_TUTORIALS/pneumaticBend/caseFunctions" pneumaticBend/
for t in baseCaseA verificationCaseB sweeps study; do
    copyTutorial $t pneumaticBend/$t
done
cd pneumaticBend/study
tracked=$(md5sum README.md 2> /dev/null || true)

export PNEUBEND_PROGRESS_INTERVAL=1
./Allrun -short -coarse -j 2 > log.study 2>&1 || { tail -n 40 log.study; exit 1; }
echo "study ran: $(grep -c '^  [^ ]* done' log.study) runs done"
[ "$(md5sum README.md 2> /dev/null || true)" = "$tracked" ] \
    || { echo "FAIL a tooling check overwrote the study's README.md"; exit 1; }
echo "ok   the study's own README.md untouched"

report=runs/study/report
"$PNEUBEND_PYTHON" - "$report" <<'PYEOF' || exit 1
import csv, os, re, sys
report = sys.argv[1]
text = open(os.path.join(report, 'README.md')).read()
ok = True
sections = re.findall(r'^## (\d)\. ', text, re.M)
good = sections == [str(i) for i in range(1, 9)]
print('sections %s: %s' % (' '.join(sections), 'ok' if good else 'FAIL'))
ok &= good
figures = re.findall(r'\]\((results/[^)]+\.png)\)', text)
missing = [f for f in figures if not os.path.exists(os.path.join(report, f))]
good = len(figures) >= 11 and not missing
print('%d figures linked, missing %s: %s' % (len(figures), missing, 'ok' if good else 'FAIL'))
ok &= good
rows = list(csv.DictReader(open(os.path.join(report, 'results', 'runs.csv'))))
members = open('runs/study/members').read().split()
good = [r['run'] for r in rows] == members and len(members) == 14
print('runs.csv: %d rows for %d runs: %s' % (len(rows), len(members), 'ok' if good else 'FAIL'))
ok &= good
# the settings read from each run's own dictionaries
byName = {r['run']: r for r in rows}
for run, key, value in (('U16', 'Uinlet', 16.0), ('Gs46.3', 'Gs', 46.3), ('RbyD3', 'RbyD', 3.0),
                        ('caseB', 'RbyD', 0.0), ('baseCaseA_seed2', 'seed', 24680.0)):
    good = float(byName[run][key]) == value
    print('%-16s %s = %s (expected %g): %s' % (run, key, byName[run][key], value, 'ok' if good else 'FAIL'))
    ok &= good
good = byName['RbyD3_noPP']['particleParticle'] == 'off' and byName['RbyD3']['particleParticle'] == 'on'
print('particle-particle contacts off in RbyD3_noPP only: %s' % ('ok' if good else 'FAIL'))
ok &= good
# the gas sampled along the riser axis (postProcess sets) at the window's written time
path = 'runs/study/baseCaseA/postProcessing/studyGasLines/0.02/riserAxis_U.xy'
rows = [l.split() for l in open(path)] if os.path.exists(path) else []
good = len(rows) == 200 and all(len(r) == 4 for r in rows) and max(float(r[1]) for r in rows) > 1
print('gas along the riser axis: %d points, largest Ux %s: %s'
      % (len(rows), max(float(r[1]) for r in rows) if rows else 'none', 'ok' if good else 'FAIL'))
ok &= good
sys.exit(0 if ok else 1)
PYEOF

# The runs' archive (study/archive, written after the report): the report
# remade from it alone (no fields, particles or mesh) is the same report
archive=runs/study/report/runs
for m in $(cat runs/study/members); do
    [ -f $archive/$m.tar.xz ] || { echo "FAIL no archive of run $m in $archive"; exit 1; }
done
largest=$(ls -S $archive/*.tar.xz | head -n 1)
size=$(stat -c %s "$largest")
[ "$size" -lt 1000000 ] || { echo "FAIL $largest: $size bytes (a run's text output, < 1 MB)"; exit 1; }
echo "ok   $(ls $archive/*.tar.xz | wc -l) runs archived, the largest $(basename "$largest") $size bytes"
"$PNEUBEND_PYTHON" archive -unpack $archive unpacked > log.unpack 2>&1 || { cat log.unpack; exit 1; }
find unpacked \( -name polyMesh -o -name lagrangian -o -name p_rgh \) -not -path '*/0/*' | grep -q . \
    && { echo "FAIL the archive holds a mesh, particles or fields:"; find unpacked -name polyMesh | head; exit 1; }
grep -q "^packed by study/archive from .*/runs/study/baseCaseA" unpacked/baseCaseA/archived \
    || { echo "FAIL unpacked/baseCaseA/archived:"; cat unpacked/baseCaseA/archived; exit 1; }
"$PNEUBEND_PYTHON" report unpacked > log.reportArchived 2>&1 || { cat log.reportArchived; exit 1; }
cmp runs/study/report/results/runs.csv unpacked/report/results/runs.csv \
    || { echo "FAIL runs.csv from the archive differs:"; diff runs/study/report/results/runs.csv \
         unpacked/report/results/runs.csv | head; exit 1; }
sed "s|$(pwd)/runs/study|RUNS|g" $report/README.md > README.fromRuns
sed "s|$(pwd)/unpacked|RUNS|g" unpacked/report/README.md > README.fromArchive
cmp README.fromRuns README.fromArchive \
    || { echo "FAIL the report from the archive differs:"; diff README.fromRuns README.fromArchive | head; exit 1; }
grep -q "^Base case A's gas |U| " README.fromArchive \
    || { echo "FAIL no gas lines in the report from the archive"; exit 1; }
for f in $(cd $report/results && ls *.png); do
    cmp -s $report/results/$f unpacked/report/results/$f || { echo "FAIL figure $f from the archive differs"; exit 1; }
done
echo "ok   the report from the archive: runs.csv, README.md and $(ls $report/results/*.png | wc -l) figures the same"

# The solids along the riser and on the bend's plane against planted
# particles (the report's reader of OpenFOAM's lagrangian files, ascii and
# binary): in base case A's geometry (D = 0.05 m, R = 0.05 m), two times; at
# each a particle of d = 4 mm at (R, R + 3.5 D, 0), in the band 3-4 D, and one
# in the horizontal pipe (the only one on the bend plane's map); at the second time one more of d = 2 mm in the band
# 10-11 D.  Band volume pi/4 D^2 D: the fractions 3-4 D = V(4 mm)/Vband, 10-11
# D = V(2 mm)/(2 Vband) (present at one of two times)
"$PNEUBEND_PYTHON" - "$PWD" <<'PYEOF' || exit 1
import importlib.machinery, importlib.util, math, os, shutil, struct, sys
here = sys.argv[1]
loader = importlib.machinery.SourceFileLoader('report', os.path.join(here, 'report'))
spec = importlib.util.spec_from_loader('report', loader)
report = importlib.util.module_from_spec(spec)
loader.exec_module(report)
case = os.path.join(here, 'planted')
shutil.rmtree(case, ignore_errors=True)
shutil.copytree(os.path.join(here, '..', 'baseCaseA', 'system'), os.path.join(case, 'system'))
g = report.bendGeometry.BendGeometry.fromCase(case)
D, R = g.D, g.R
head = ('FoamFile\n{\n    version 2.0;\n    format %s;\n    class %s;\n    arch "LSB;label=32;scalar=64";\n'
        '    object %s;\n}\n\n')
def write(t, particles, binary):
    folder = os.path.join(case, t, 'lagrangian', 'demCloud')
    os.makedirs(folder)
    os.makedirs(os.path.join(case, t, 'uniform'))
    fmt = 'binary' if binary else 'ascii'
    with open(os.path.join(folder, 'positions'), 'wb') as f:
        f.write((head % (fmt, 'Cloud<passiveParticle>', 'positions')).encode())
        f.write(b'%d\n(\n' % len(particles))
        for x, y, z, d in particles:
            f.write(b'(' + struct.pack('<dddi', x, y, z, 7) + b')\n' if binary
                    else ('(%.17g %.17g %.17g) 7\n' % (x, y, z)).encode())
        f.write(b')\n')
    with open(os.path.join(folder, 'd'), 'wb') as f:
        f.write((head % (fmt, 'scalarField', 'd')).encode())
        f.write(b'%d\n(' % len(particles))
        f.write(b''.join(struct.pack('<d', p[3]) for p in particles) if binary
                else ('\n' + '\n'.join('%.17g' % p[3] for p in particles) + '\n').encode())
        f.write(b')\n')
inRiser = (R, R + 3.5*D, 0.0, 4e-3)
horizontal = (-0.1, 0.0, 0.0, 3e-3)
write('0.5', [inRiser, horizontal], binary=True)
write('0.6', [inRiser, horizontal, (R + 0.01, R + 10.2*D, 0.005, 2e-3)], binary=False)
run = {'case': case, 'geometry': g, 'window': (0.5, 0.6)}
dist = report.particleDistribution(run)
band = math.pi/4*D*D*D
expected = {3.5: math.pi/6*4e-3**3/band, 10.5: 0.5*math.pi/6*2e-3**3/band}
ok = True
rows = {r[0]: r for r in dist['riser']}
for y, f in sorted(expected.items()):
    good = abs(rows[y][1] - f) <= 1e-6*f
    print('band %g D: %.6g (planted %.6g): %s' % (y, rows[y][1], f, 'ok' if good else 'FAIL'))
    ok &= good
others = sum(r[1] for y, r in rows.items() if y not in expected)
print('the other bands: %g (0 planted): %s' % (others, 'ok' if others == 0 else 'FAIL'))
ok &= others == 0
total = sum(map(sum, dist['plane']))
x0, y0, cell = dist['origin']
print('bend plane: %.6g particle centres per time (planted: 1 in its extent, the horizontal pipe\'s; the riser\'s '
      'are above it; (x0, y0) = (%.3g, %.3g) m, cell %.3g m): %s'
      % (total, x0, y0, cell, 'ok' if abs(total - 1) < 1e-9 else 'FAIL'))
ok &= abs(total - 1) < 1e-9
sys.exit(0 if ok else 1)
PYEOF
echo "ok   the riser's solids fraction against planted particles"

# A sweep member without its run stops the report, naming it
cp runs/study/members members.all
grep -v '^U13.5$' members.all > runs/study/members
if "$PNEUBEND_PYTHON" report runs/study > log.reportMissing 2>&1; then
    echo "FAIL the report ran without the run of gasVelocity U13.5"; exit 1
fi
grep -q "gasVelocity U13.5" log.reportMissing \
    || { echo "FAIL the report's error does not name the member:"; cat log.reportMissing; exit 1; }
echo "ok   missing run refused: $(tail -n 1 log.reportMissing)"
cp members.all runs/study/members

# A run its guard stopped is reported as such, and the report still ends
mv runs/study/RbyD3/log.Allrun runs/study/RbyD3/log.Allrun.done
printf '\n--> FOAM FATAL ERROR: \nThe gas oscillates from step to step at t = 0.01 s: planted\n' \
    >> runs/study/RbyD3/log.pneuBendFoam
"$PNEUBEND_PYTHON" report runs/study > log.reportStopped 2>&1 || { cat log.reportStopped; exit 1; }
grep -q "^- RbyD3: stopped: The gas oscillates from step to step at t = 0.01 s: planted" $report/README.md \
    || { echo "FAIL the stopped run is not reported:"; grep -A4 "Runs without" $report/README.md; exit 1; }
echo "ok   a stopped run reported: $(grep '^- RbyD3: stopped' $report/README.md)"
mv runs/study/RbyD3/log.Allrun.done runs/study/RbyD3/log.Allrun

# Planted pressure drops: constant dp over the window in the seeds and the
# gas-velocity sweep's ends
plantDp()
{
    local run=$1 dp=$2 f
    f=$(ls runs/study/$run/postProcessing/pressureDrop/*/pressureDrop.dat | head -n 1)
    awk -v dp="$dp" '/^#/ { print; next } { $4 = dp; $5 = dp - 12.6; print }' "$f" > "$f.planted" \
        && mv "$f.planted" "$f"
}
plantDp baseCaseA 100
plantDp baseCaseA_seed2 102
plantDp baseCaseA_seed3 104
checkTrend()
{
    local last=$1 expected=$2 line
    plantDp U10.6 100
    plantDp U16 "$last"
    "$PNEUBEND_PYTHON" report runs/study > log.reportPlanted 2>&1 || { cat log.reportPlanted; exit 1; }
    grep -q "Seed noise at 11.9 m/s: dp 102.00 ± 2.00 Pa" $report/README.md \
        || { echo "FAIL seed noise of dp (expected 102.00 ± 2.00):"; grep "Seed noise at" $report/README.md; exit 1; }
    line=$(grep "^- The pressure drop: .* from U " $report/README.md)
    case "$line" in
        *"$expected"*) echo "ok   U16 at $last Pa: $line" ;;
        *) echo "FAIL U16 at $last Pa, expected '$expected': $line"; exit 1 ;;
    esac
}
checkTrend 105 "within the noise (1.8 sigma"
checkTrend 106 "beyond the noise (2.1 sigma"

# compareWithSeeds (a setting against the study's seed noise, and --versus
# another setting) on the planted pressure drops: the seeds at 100, 102,
# 104 Pa (mean 102, s 2, n 3), U16 at 106 Pa with a second "seed" (the run
# U10.6 at 100 Pa) and U10.6 alone as the compared setting.  Expected z:
# U16 (106 - 102)/(2 sqrt(1 + 1/3)) = +1.7, its second seed -0.9, their mean
# (103 - 102)/(2 sqrt(1/2 + 1/3)) = +0.5; against U10.6 (103 - 100)/
# (2 sqrt(1/2 + 1)) = +1.2; with U16 at 107 Pa: +2.2, beyond the noise.  The
# base case's own run reproduces the study's row; planted otherwise, the
# summary must say that the noise was made by other code.
mkdir -p cmp/one cmp/two
for m in baseCaseA U16; do ln -sfn "$PWD/runs/study/$m" cmp/one/$m; done
ln -sfn "$PWD/runs/study/U10.6" cmp/one/U16_seed9
ln -sfn "$PWD/runs/study/U10.6" cmp/two/U10.6
printf 'baseCaseA\nU16\nU16_seed9\n' > cmp/one/members
printf 'U10.6\n' > cmp/two/members
compareDp()
{
    "$PNEUBEND_PYTHON" compareWithSeeds cmp/one $report/results/runs.csv "planted" --versus cmp/two U10.6 \
        > cmp/result.md 2> cmp/log || { cat cmp/log; exit 1; }
}
expectLine()
{
    grep -qF -- "$1" cmp/result.md && echo "ok   compareWithSeeds: $2" \
        || { echo "FAIL compareWithSeeds: $2: no line with '$1' in"; cat cmp/result.md; exit 1; }
}
compareDp
expectLine "| dp [Pa] | 102 ± 2 | 106 (+1.7) | 100 (-0.9) | 103 (+0.5) |" \
    "dp z of the run, the second seed and their mean against the seeds"
expectLine "| dp [Pa] | 100 | 103, +3.00 % (+1.2) |" "dp against the compared setting"
expectLine "The run \`baseCaseA\` reproduces the study's run of seed" "the base case's run reproduces the study's row"
# (U16's bend statistics differ from the base case's: only its dp is looked at)
grep "^- \`U16\`: " cmp/result.md | grep -qF "dp [Pa] (z =" \
    && { echo "FAIL compareWithSeeds: U16 at 106 Pa listed beyond the noise"; cat cmp/result.md; exit 1; }
echo "ok   compareWithSeeds: U16 at 106 Pa not listed beyond the noise in dp"
plantDp U16 107
compareDp
grep "^- \`U16\`: " cmp/result.md | grep -qF "dp [Pa] (z = 2.2)" \
    && echo "ok   compareWithSeeds: U16 at 107 Pa beyond the noise (z = 2.2)" \
    || { echo "FAIL compareWithSeeds: U16 at 107 Pa not beyond the noise at z = 2.2"; cat cmp/result.md; exit 1; }
plantDp baseCaseA 101
compareDp
expectLine "**The run \`baseCaseA\` differs from the study's run of seed" "a base case run of other code is named"
echo PASS
