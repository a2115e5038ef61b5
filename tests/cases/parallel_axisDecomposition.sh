# label: coupled
# timeout: 600
#------------------------------------------------------------------------------
# pneuBendDecompose: the decomposition along the pipe axis, balanced in the
# cells and in the particles.  Coarse base case A (3840 cells), particles
# injected from t = 0, run to 0.06 s: the particles fill the horizontal
# pipe only, the worst case for a cell-balanced cut (its cut lies in the
# vertical pipe).
#   - -np 2: equal cells (within two cross-sections' cells), processor 0
#     from the inlet, the processor boundary one whole pipe cross-section
#     (its faces those of the inlet); with the particles of 0.02-0.06 s it
#     reports their imbalance.
#   - -np 2 -slabsPerProcessor 8 with the same particles: cells equal to
#     10 %, every processor boundary a whole cross-section, and
#     the particles balanced: the imbalance computed here independently
#     (each particle of the DEM states to the processor of the cell whose
#     centre is nearest) at most 1.25 where the plain cut's is above 1.6,
#     and the utility's own figure within 0.05 of it.
#   - decomposePar (method manual) -time 0.06 and pneuBendDEMState
#     -decompose, then 5 gas steps on 2 processors: the run's own report
#     of particles per processor is balanced within 1.25.
#   - -slabsPerProcessor 2 without particles stops naming the option.
#------------------------------------------------------------------------------
set -o pipefail
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }

coupledCase 0.06 0.02 || exit 1
foamDictionary -entry multiRate -set off constant/cloudProperties > /dev/null
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -30 log.pneuBendFoam; fail "the serial run"; }
postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1 || { tail log.writeCellCentres; fail "writeCellCentres"; }

if pneuBendDecompose -np 2 -slabsPerProcessor 2 > log.noParticles 2>&1; then
    fail "-slabsPerProcessor 2 without particles ran"
fi
grep -q "slabsPerProcessor" log.noParticles || { tail log.noParticles; fail "the stop does not name -slabsPerProcessor"; }
echo "-slabsPerProcessor 2 without particles: stopped naming the option"

pneuBendDecompose -np 2 -time '0.02:0.06' > log.plain 2>&1 || { tail -20 log.plain; fail "pneuBendDecompose -np 2"; }
cp constant/cellDecomposition cellDecomposition.plain
pneuBendDecompose -np 2 -slabsPerProcessor 8 -time '0.02:0.06' > log.balanced 2>&1 \
    || { tail -20 log.balanced; fail "pneuBendDecompose -np 2 -slabsPerProcessor 8"; }
cp constant/cellDecomposition cellDecomposition.balanced
sed -n '/^pneuBendDecompose:/,/^Wrote/p' log.plain log.balanced

"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, stateParticles
import numpy as np

def labels(path):
    text = open(path).read()
    body = text[text.index('}') + 1:] if 'FoamFile' in text else text
    m = re.search(r'(\d+)\s*\(([^)]*)\)', body)
    return np.array(m.group(2).split(), dtype=int)

text = open('0/C').read()
body = text[text.index('internalField'):]
n = int(re.search(r'nonuniform List<vector>\s*(\d+)', body).group(1))
centres = np.array(re.findall(r'\(([-+.\deE]+) ([-+.\deE]+) ([-+.\deE]+)\)', body)[:n], dtype=float)
boundary = open('constant/polyMesh/boundary').read()
inletFaces = int(re.search(r'inlet\s*\{[^}]*nFaces\s+(\d+)', boundary).group(1))

def imbalance(procs, times):
    # each particle to the processor of the nearest cell centre
    counts = np.zeros(2)
    for t in times:
        x = stateParticles(['%s/uniform/demState' % t])[:, 3:6]
        for p in x:
            counts[procs[np.argmin(((centres - p)**2).sum(axis=1))]] += 1
    return counts.max()/counts.mean(), counts

plain = labels('cellDecomposition.plain')
balanced = labels('cellDecomposition.balanced')
# (each cut moved to the nearest gap between two layers of cells: the
# processor boundaries are whole cross-sections, the cells equal to within
# a cross-section's per cut)
for name, procs, log, spread in (('plain', plain, 'log.plain', 2*inletFaces),
                                 ('balanced', balanced, 'log.balanced', 0.1*n/2)):
    cells = np.bincount(procs, minlength=2)
    check(len(procs) == n and abs(cells[0] - cells[1]) <= spread,
          '%s: cells per processor %s (differing by at most %d)' % (name, list(cells), spread))
    faces = int(re.search(r'(\d+) processor faces', open(log).read()).group(1))
    check(faces > 0 and faces % inletFaces == 0,
          '%s: %d processor faces, whole cross-sections of %d' % (name, faces, inletFaces))
# the plain cut: processor 0 from the inlet, one cross-section between them
inlet = centres[:, 0].argmin()
check(plain[inlet] == 0, 'plain: the cell at the inlet on processor 0')
faces = int(re.search(r'(\d+) processor faces', open('log.plain').read()).group(1))
check(faces == inletFaces, 'plain: %d processor faces, one cross-section (%d)' % (faces, inletFaces))
times = ["0.02", "0.04", "0.06"]
ratioPlain, countsPlain = imbalance(plain, times)
ratioBalanced, countsBalanced = imbalance(balanced, times)
reported = float(re.search(r'DEM load imbalance \(most particles / mean\) ([0-9.eE+-]+)', open('log.balanced').read()).group(1))
print('particles per processor (nearest cell centre): plain %s, balanced %s; reported balanced %.3f'
      % (countsPlain, countsBalanced, reported))
check(ratioPlain > 1.6, 'plain: particle imbalance %.3f (> 1.6: the particles fill the inlet end)' % ratioPlain)
check(ratioBalanced <= 1.25, 'balanced: particle imbalance %.3f (<= 1.25)' % ratioBalanced)
check(abs(reported - ratioBalanced) < 0.05, 'balanced: the utility reports %.3f, computed here %.3f' % (reported, ratioBalanced))
finish()
PY

# The balanced decomposition runs from the developed state
cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          manual;
manualCoeffs    { dataFile "cellDecomposition"; }
DICT
foamDictionary -entry endTime -set 0.061 system/controlDict > /dev/null
decomposePar -time 0.06 > log.decomposePar 2>&1 || { tail log.decomposePar; fail "decomposePar (manual)"; }
pneuBendDEMState -decompose -time 0.06 > log.pneuBendDEMState 2>&1 || { tail log.pneuBendDEMState; fail "pneuBendDEMState -decompose"; }
mpirun --allow-run-as-root --oversubscribe -np 2 pneuBendFoam -parallel > log.parallel 2>&1 < /dev/null \
    || { tail -30 log.parallel; fail "the run on the balanced decomposition"; }
"$PNEUBEND_PYTHON" - <<'PY' || exit 1
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish
log = open('log.parallel').read()
# (OpenFOAM writes a list of equal entries as 2{n})
last = re.findall(r'particles per processor 2(\((\d+) (\d+)\)|\{(\d+)\})', log)[-1]
counts = [int(last[1]), int(last[2])] if last[1] else [int(last[3])]*2
ratio = max(counts)/(sum(counts)/2)
check(ratio <= 1.25, 'the decomposed run: particles per processor %s (most/mean %.3f <= 1.25)' % (counts, ratio))
finish()
PY
echo PASS
