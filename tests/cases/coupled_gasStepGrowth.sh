# label: coupled
# timeout: 300
#------------------------------------------------------------------------------
# The gas step from the Courant target grows back from a few DEM sub-steps
# (pneuBendFoam's gasTimeStep.H).  The step is a whole number of DEM
# sub-steps and grows by at most 1.2 per gas step; below 5 sub-steps 1.2
# times the step is less than one sub-step more, and the rounding held such
# a step there for good (base case A on a 1.5x denser mesh was cut to 3
# sub-steps of 4e-6 s at its start and stayed at 1.2e-5 s with a Courant
# number of 0.14 against its target 6.5).  Base case A at speed fast on the
# coarse mesh, the gas alone, started at 2 sub-steps (deltaT 8e-6 s): the
# step must grow by one sub-step per gas step up to 5 sub-steps, then by
# at most 1.2 per step, each with the Courant number below the target, and
# reach more than 50 sub-steps within 40 steps.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
copyTutorial baseCaseA growth
cd growth
sed -i "s/^speed .*/speed       fast;/" system/caseSettings
foamDictionary -entry density -set 0.5 system/bendGeometryDict > /dev/null
pneuBendMesh > log.pneuBendMesh 2>&1
# (appended: they override the speed branch's first step and the end time)
printf '\ndeltaT          8e-6;\nendTime         0.03;\n' >> system/controlDict
printf 'injectionStartTime 1;\n' > constant/cloudProperties.short
blockMesh > log.blockMesh 2>&1
pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -n 30 log.pneuBendFoam; exit 1; }
"$PNEUBEND_PYTHON" - <<'PYEOF'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish
log = open('log.pneuBendFoam').read()
steps = [int(n) for n in re.findall(r'^deltaT = \S+ \((\d+) DEM sub-steps', log, re.M)]
co = [float(c) for c in re.findall(r'^Courant Number mean: \S+ max: (\S+)', log, re.M)]
print('     sub-steps per gas step: %s ...' % steps[:14])
check(len(steps) >= 40 and steps[0] == 2, 'the first gas step: 2 sub-steps (got %s)' % steps[:1])
early = [b - a for a, b in zip(steps, steps[1:]) if a < 5]
check(early and all(d == 1 for d in early), 'below 5 sub-steps: one more per gas step (%s)' % early[:10])
later = [b/a for a, b in zip(steps, steps[1:]) if a >= 5 and b > a]
check(later and max(later) <= 1.2 + 1e-9, 'from 5 sub-steps on: at most 1.2 times per step (largest %.3f)'
      % (max(later) if later else float('nan')))
check(max(co) < 6.5, 'the Courant number below the target 6.5 (largest %.3g)' % max(co))
check(max(steps[:40]) > 50, 'more than 50 sub-steps within 40 gas steps (%d)' % max(steps[:40]))
finish()
PYEOF
