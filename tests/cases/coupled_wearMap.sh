# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Wall wear map: the coarse coupled base case A writes, per wall face and
# per unit face area, the particle-wall impacts, impact energy (1/2 m vn^2 at
# onset) and normal and tangential work as boundary fields (wallImpacts,
# wallImpactEnergy, wallNormalWork, wallTangentialWork) that ParaView shows
# on the wall.  Checks: the fields exist on the wall patch at every write
# time, are non-negative, grow monotonically face by face (they are
# accumulated over the run), keep accumulating across a restart (run to
# 0.08 s, then continued to 0.12 s), and the bend takes impacts: the
# particles injected at 7 m/s reach it at about 0.07 s.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
coupledCase 0.08 0.04
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
pneuBendFoam > log.pneuBendFoam.1 2>&1 || { tail -30 log.pneuBendFoam.1; exit 1; }
foamDictionary -entry endTime -set 0.12 system/controlDict > /dev/null
pneuBendFoam > log.pneuBendFoam.2 2>&1 || { tail -30 log.pneuBendFoam.2; exit 1; }
postProcess -func writeCellCentres -time 0.12 > log.writeCellCentres 2>&1

"$PNEUBEND_PYTHON" - <<'PYEOF'
import re, sys
import numpy as np
sys.path.insert(0, '%s/applications/utilities/pneuBendMesh' % __import__('os').environ['PNEUBEND_DIR'])
import bendGeometry
geometry = bendGeometry.BendGeometry.fromCase('.')

def wallValues(time, field):
    text = open('%s/%s' % (time, field)).read()
    block = text[text.index('    wall'):]
    m = re.search(r'value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)', block)
    if m:
        return np.array([float(v) for v in m.group(2).split()])
    m = re.search(r'value\s+uniform\s+(\S+);', block)
    return float(m.group(1))

ok = True
def check(cond, text):
    global ok
    print(('ok   ' if cond else 'FAIL ') + text)
    ok = ok and cond

fields = ['wallImpacts', 'wallImpactEnergy', 'wallNormalWork', 'wallTangentialWork']
times = ['0.04', '0.08', '0.12']
values = {(t, f): wallValues(t, f) for t in times for f in fields}
for f in fields:
    series = [np.broadcast_to(values[(t, f)], np.shape(values[('0.12', f)])) for t in times]
    check(all(np.all(s >= 0) for s in series), '%s >= 0 on every wall face' % f)
    check(np.all(series[1] >= series[0]) and np.all(series[2] >= series[1]),
          '%s grows face by face 0.04 -> 0.08 -> 0.12 s (0.12: after the restart)' % f)
    check(np.sum(series[2]) > np.sum(series[1]), '%s still accumulates after the restart' % f)

# Wall face centres (the wall values of the cell-centre field), by region
text = open('0.12/C').read()
block = text[text.index('    wall'):]
m = re.search(r'value\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\n\)', block, re.S)
centres = np.array([[float(v) for v in t] for t in re.findall(r'\((\S+) (\S+) (\S+)\)', m.group(2))])
impacts = values[('0.12', 'wallImpacts')]
region = geometry.region(centres)
for r, name in enumerate(('horizontal pipe', 'bend', 'vertical pipe')):
    print('     %-15s %4d faces, %4d hit, max impacts per area %.3g 1/m^2'
          % (name, (region == r).sum(), ((region == r) & (impacts > 0)).sum(),
             impacts[region == r].max() if (region == r).any() else 0))
check(impacts.size == len(centres), 'one value per wall face (%d)' % impacts.size)
check(impacts[region == 1].max() > 0, 'the bend takes impacts')
check(impacts.max() > 0, 'particles hit the wall')
sys.exit(0 if ok else 1)
PYEOF
echo PASS
