# label: guard
# timeout: 400
#------------------------------------------------------------------------------
# coupling voidFraction in the bend, from t = 0: base case A at half its mesh
# density (5.2 mm cells, about 8 volumes of the largest particle) at the
# reference steps, particles injected from t = 0.  The gas fraction's rate
# ddt(alphac) in the continuity equation turns particle volume that appears
# within a gas step (at injection, when a centre changes cells) into volume
# sources, and the pressure drop swings by kPa from step to step (measured
# in benchmarks/speedAccuracy/results/voidFractionSwing.md; this case: -1443
# to 1688 Pa at 0.13 s).  The pressure-drop swing guard must stop it before
# t = 0.3 s with the voidFraction advice, not the Courant number's safe step
# (a smaller step makes the volume sources larger).  Checks: non-zero exit;
# the message's swing past the limit 0.1; the voidFraction paragraph; no
# "Safe gas step" line.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
copyTutorial baseCaseA voidage
cd voidage
foamDictionary -entry density -set 0.5 system/bendGeometryDict > /dev/null
pneuBendMesh > log.pneuBendMesh 2>&1
sed -i 's/^coupling .*/coupling            voidFraction;/' constant/cloudProperties
grep -q '^coupling  *voidFraction;' constant/cloudProperties || { echo "FAIL coupling not set"; exit 1; }
cat > system/controlDict.short <<'EOS'
endTime         0.3;
EOS
cat > constant/cloudProperties.short <<'EOS'
injectionStartTime 0;
analysis { windowStart 0; }
EOS
blockMesh > log.blockMesh 2>&1
status=0
pneuBendFoam > log.pneuBendFoam 2>&1 || status=$?
grep -A2 "oscillates" log.pneuBendFoam || true
STATUS=$status "$PNEUBEND_PYTHON" - <<'PYEOF'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish

log = open('log.pneuBendFoam').read()
check(int(os.environ['STATUS']) != 0, 'pneuBendFoam stopped with exit status %s' % os.environ['STATUS'])
m = re.search(r'The gas oscillates from step to step at t = (\S+) s: .* = (\S+) of the mean pressure drop'
              r' \(limit (\S+),', log)
check(m is not None, "the guard's message")
if m:
    t, rel, limit = (float(x) for x in m.groups())
    check(t < 0.3 and rel > limit, 'stopped at t = %g s, swing %g of the mean (limit %g)' % (t, rel, limit))
check('coupling voidFraction: the gas fraction\'s rate ddt(alphac)' in log, "the voidFraction advice")
check('Safe gas step' not in log, 'no safe gas step advised')
finish()
PYEOF
