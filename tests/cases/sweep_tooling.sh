# label: sweep
# timeout: 900
#------------------------------------------------------------------------------
# The sweep tooling end to end: every sweep of sweepDefinitions is generated
# from base case A, run (short, coarse mesh: a check of the tooling, not a
# result) and summarised.  Checks: each sweep's summary table has one row
# per member with finite pressure drops, its figures exist, the R/D members'
# meshes and outlet heights follow the geometry (hydrostatic head
# rho g (R + Lv) within 1 %), and the collision-free members have
# particle-particle contacts switched off; the settings wallSurface,
# stlKinkAngle, density, coupling and maxCo reach the run and a wall that is
# none of the allowed ones is refused; gasFrom starts a member from another
# run's gas; the overlays of the run analysis (pneuBendPlot) are made for
# every sweep; while members run, the sweep prints their progress.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
mkdir pneumaticBend
cp "$PNEUBEND_TUTORIALS/pneumaticBend/caseFunctions" pneumaticBend/
copyTutorial baseCaseA pneumaticBend/baseCaseA
copyTutorial sweeps pneumaticBend/sweeps
cd pneumaticBend/sweeps

# (progress lines of the running members every 2 PNEUBEND_PROGRESS_INTERVAL s)
export PNEUBEND_PROGRESS_INTERVAL=1
for sweep in gasVelocity solidsFlux bendRadius bendRadiusNoCollisions; do
    ./Allrun $sweep -short -coarse -j 2 > log.$sweep 2>&1 || { cat log.$sweep; exit 1; }
    echo "sweep $sweep ran"
done
progress=$(cat log.gasVelocity log.solidsFlux log.bendRadius log.bendRadiusNoCollisions \
           | grep -cE '^  [^ ]+: t = [0-9.e-]+ of 0.02 s, ' || true)
[ "$progress" -gt 0 ] || { echo "FAIL no progress line of a running member"; cat log.gasVelocity; exit 1; }
echo "ok   $progress progress lines of running members, e.g. $(grep -hE '^  [^ ]+: t = ' log.gasVelocity | head -n 1)"

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, os, re, sys
expected = {'gasVelocity': 4, 'solidsFlux': 3, 'bendRadius': 3, 'bendRadiusNoCollisions': 3}
ok = True
for sweep, n in expected.items():
    rows = [l for l in open('runs/%s/summary.md' % sweep)
            if l.startswith('| ') and not l.startswith(('| member', '| ---'))]
    values = [float(v) for row in rows for v in row.split('|')[4:6]]
    plots = os.listdir('runs/%s/plots' % sweep)
    good = len(rows) == n and all(math.isfinite(v) and v > 0 for v in values) \
        and {'pressureDropHistory.png', 'pressureDrop.png', 'holdUp.png'} <= set(plots)
    print('%-24s %d rows (expected %d), %d figures: %s' % (sweep, len(rows), n, len(plots), 'ok' if good else 'FAIL'))
    ok &= good
# The gas-velocity members really run at their inlet velocities
for member, U in (('U10.6', 10.6), ('U16', 16.0)):
    text = open('runs/gasVelocity/%s/0/U' % member).read()
    good = re.search(r'value\s+uniform\s*\(\s*%g\s+0\s+0\s*\)' % U, text) is not None
    print('%-8s inlet velocity %g m/s in 0/U: %s' % (member, U, 'ok' if good else 'FAIL'))
    ok &= good
drops = [float(l.split('|')[4]) for l in open('runs/gasVelocity/summary.md')
         if l.startswith('| U')]
good = drops == sorted(drops) and drops[0] < drops[-1]
print('pressure drop rises with the gas velocity: %s %s' % (drops, 'ok' if good else 'FAIL'))
ok &= good
# The R/D members: hydrostatic head rho g (R + Lv) from the pressure drop file
for member, RbyD in (('RbyD1', 1.0), ('RbyD1.5', 1.5), ('RbyD3', 3.0)):
    last = [l for l in open('runs/bendRadius/%s/postProcessing/pressureDrop/0/pressureDrop.dat' % member)
            if not l.startswith('#')][-1].split()
    head, expected = float(last[5]), 1.225*9.81*(RbyD*0.05 + 1.0)
    good = abs(head - expected) < 0.01*expected
    print('%-8s hydrostatic head %.3f Pa, expected %.3f Pa: %s' % (member, head, expected, 'ok' if good else 'FAIL'))
    ok &= good
    log = open('runs/bendRadiusNoCollisions/%s/constant/cloudProperties' % member).read()
    good = re.search(r'particleParticle\s+off;', log) is not None
    print('%-8s collision-free member has particleParticle off: %s' % (member, 'ok' if good else 'FAIL'))
    ok &= good
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
PYEOF
[ $? -eq 0 ] || exit 1

# The settings of the wall and mesh comparison: the DEM's wall from the STL
# pneuBendMesh -stl writes (at a given kink angle) and a denser CFD mesh
# (after -coarse's density 0.5, the member's own density wins), the gas
# velocity at the particles from their cells (interpolation=cell); a wall or
# an interpolation that is none of the allowed ones is refused naming them
cat > resolutionRuns <<'DEFS'
resolution  stl1    wallSurface=triSurface stlKinkAngle=1
resolution  dense   density=0.75
resolution  voidage coupling=voidFraction interpolation=cell
DEFS
./Allrun resolution -definitions resolutionRuns -short -coarse -j 2 > log.resolution 2>&1 \
    || { cat log.resolution; exit 1; }
stlLog=runs/resolution/stl1/log.pneuBendFoam
grep -q '^DEM wall: .*pipeWall.stl' "$stlLog" \
    || { echo "FAIL the STL member's DEM wall is not pipeWall.stl:"; grep '^DEM wall' "$stlLog"; exit 1; }
grep -q 'kinks <= 1 deg' runs/resolution/stl1/log.pneuBendMesh \
    || { echo "FAIL the STL was not written at stlKinkAngle 1"; cat runs/resolution/stl1/log.pneuBendMesh; exit 1; }
echo "ok   wallSurface=triSurface: $(grep -h '^DEM wall' "$stlLog" | cut -c1-100)"
cellsStl=$(cd runs/resolution/stl1 && checkMesh -noFunctionObjects 2>/dev/null | awk '/^ *cells:/ {print $2; exit}')
cellsDense=$(cd runs/resolution/dense && checkMesh -noFunctionObjects 2>/dev/null | awk '/^ *cells:/ {print $2; exit}')
[ -n "$cellsStl" ] && [ -n "$cellsDense" ] && [ "$cellsDense" -gt "$((2 * cellsStl))" ] \
    || { echo "FAIL density=0.75 gave $cellsDense cells against $cellsStl at -coarse's 0.5"; exit 1; }
echo "ok   density=0.75: $cellsDense cells against $cellsStl at density 0.5"
grep -q 'Gas equations: with the gas volume fraction alphac' runs/resolution/voidage/log.pneuBendFoam \
    || { echo "FAIL coupling=voidFraction did not reach the run"; grep 'Gas equations' runs/resolution/voidage/log.pneuBendFoam; exit 1; }
echo "ok   coupling=voidFraction: $(grep -h 'Gas equations' runs/resolution/voidage/log.pneuBendFoam)"
grep -q '^demCloud demCloud: coupling voidFraction, interpolation cell every' runs/resolution/voidage/log.pneuBendFoam \
    || { echo "FAIL interpolation=cell did not reach the run:"; grep '^demCloud demCloud' runs/resolution/voidage/log.pneuBendFoam; exit 1; }
echo "ok   interpolation=cell: $(grep -h '^demCloud demCloud: coupling' runs/resolution/voidage/log.pneuBendFoam | cut -c1-80)"
# (the dense member, kept for gasFrom below: a sweep run again replaces its runs)
mkdir -p sources && cp -r runs/resolution/dense sources/dense
# refused SETTING MESSAGE: a member with SETTING stops the sweep with MESSAGE
refused()
{
    printf 'resolution  bad  %s\n' "$1" > badRuns
    if ./Allrun resolution -definitions badRuns -short -coarse > log.bad 2>&1; then
        echo "FAIL $1 was accepted"; exit 1
    fi
    grep -qF "$2" log.bad || { echo "FAIL the refusal of $1 does not say '$2':"; cat log.bad; exit 1; }
    echo "ok   $1 refused: $(grep -h 'not allowed' log.bad)"
}
refused wallSurface=stlFile "wallSurface 'stlFile' is not allowed (allowed: meshFaces, bendGeometry, triSurface)"
refused interpolation=linear "interpolation 'linear' is not allowed (allowed: cell, cellPoint)"

# speed fast's Courant target per member (maxCo=, the study's RbyD1_noPP):
# it reaches the run's gas step; out of (0, 6.5] or without the gas step
# from a Courant target (speed reference) it is refused
printf 'courant  co3  maxCo=3\n' > courantRuns
./Allrun courant -definitions courantRuns -short -coarse -speed fast -j 1 > log.courant 2>&1 \
    || { cat log.courant; exit 1; }
grep -q '^deltaT = .*Courant target 3:' runs/courant/co3/log.pneuBendFoam \
    || { echo "FAIL maxCo=3 did not reach the gas step:"; grep '^deltaT' runs/courant/co3/log.pneuBendFoam | tail -n 2; exit 1; }
echo "ok   maxCo=3: $(grep '^deltaT = ' runs/courant/co3/log.pneuBendFoam | tail -n 1)"
printf 'courant  bad  maxCo=9\n' > badRuns
if ./Allrun courant -definitions badRuns -short -coarse -speed fast > log.bad 2>&1; then
    echo "FAIL maxCo=9 was accepted"; exit 1
fi
grep -q "maxCo 9 is out of range (allowed: (0, 6.5]" log.bad || { echo "FAIL maxCo=9:"; cat log.bad; exit 1; }
printf 'courant  bad  maxCo=3\n' > badRuns
if ./Allrun courant -definitions badRuns -short -coarse > log.bad 2>&1; then
    echo "FAIL maxCo=3 at speed reference was accepted"; exit 1
fi
grep -q "maxCo needs the gas step from a Courant target" log.bad || { echo "FAIL maxCo at reference:"; cat log.bad; exit 1; }
echo "ok   maxCo=9 and maxCo at speed reference refused"

# gasFrom: a member starts from another run's gas at one of its times, mapped
# onto its mesh.  The source, the gas alone: the dense member's 0.02 s fields
# relabelled 0.01 s, without its particles.  The mapped member starts at
# 0.01 s with the source's developed flow (its first Courant number as the
# source's last, where a start from rest has about 1 % of it); a time with
# particles, one past the member's injection start and a value without a
# time are refused, each naming what is allowed; its Allrun reports the
# pressure drop of its own start's folder
src=sources/gasAlone
cp -r sources/dense "$src" && mv "$src/0.02" "$src/0.01" && rm -rf "$src/0.01/lagrangian" "$src/0.01/uniform"
printf 'mapped  fromGas  density=0.75 gasFrom=sources/gasAlone@0.01\n' > mappedRuns
./Allrun mapped -definitions mappedRuns -short -coarse -j 1 > log.mapped 2>&1 || { cat log.mapped; exit 1; }
mappedLog=runs/mapped/fromGas/log.pneuBendFoam
grep -q 'Consistently creating and mapping fields for time 0.01' runs/mapped/fromGas/log.mapFields \
    || { echo "FAIL the gas was not mapped at 0.01 s:"; tail -n 20 runs/mapped/fromGas/log.mapFields; exit 1; }
first=$(awk '/^Time = / { print $3; exit }' "$mappedLog")
awk -v t="$first" 'BEGIN { exit !(t > 0.01 && t < 0.011) }' \
    || { echo "FAIL the mapped member's first step is at t = $first s, not just after 0.01 s"; exit 1; }
coFirst=$(awk '/^Courant Number mean/ { print $4; exit }' "$mappedLog")
coSource=$(awk '/^Courant Number mean/ { c = $4 } END { print c }' sources/dense/log.pneuBendFoam)
coRest=$(awk '/^Courant Number mean/ { print $4; exit }' sources/dense/log.pneuBendFoam)
awk -v a="$coFirst" -v b="$coSource" 'BEGIN { exit !(a > 0.5 * b && a < 2 * b) }' \
    || { echo "FAIL the mapped member's first mean Courant number $coFirst is not the source's last, $coSource"; exit 1; }
echo "ok   gasFrom: starts at t = $first s, first mean Courant number $coFirst (the source's last $coSource, from rest $coRest)"
# (its Allrun reports the pressure drop of its own start's folder, at its end)
dpLine=$(grep -A1 '^Pressure drop \[Pa\]' runs/mapped/fromGas/log.Allrun | tail -n 1)
awk -v t="${dpLine%%[[:space:]]*}" 'BEGIN { exit !(t + 0 > 0.0199) }' \
    || { echo "FAIL the mapped member's Allrun reports no pressure drop at its end:"; cat runs/mapped/fromGas/log.Allrun; exit 1; }
echo "ok   gasFrom: the member's Allrun reports the pressure drop at its end: $dpLine"
for bad in "sources/dense@0.02:holds particles (allowed: a time of the gas alone" \
           "sources/gasAlone@0.6:out of range (allowed: (0, 0.5]" \
           "sources/gasAlone:expected CASE@TIME"; do
    [ "${bad%%:*}" = sources/gasAlone@0.6 ] && cp -r "$src/0.01" "$src/0.6"
    printf 'mapped  bad  gasFrom=%s\n' "${bad%%:*}" > badRuns
    if ./Allrun mapped -definitions badRuns -short -coarse > log.bad 2>&1; then
        echo "FAIL gasFrom=${bad%%:*} was accepted"; exit 1
    fi
    grep -qF "${bad#*:}" log.bad || { echo "FAIL gasFrom=${bad%%:*}:"; cat log.bad; exit 1; }
    echo "ok   gasFrom=${bad%%:*} refused: $(grep -h 'gasFrom' log.bad | head -n 1)"
done
echo PASS
