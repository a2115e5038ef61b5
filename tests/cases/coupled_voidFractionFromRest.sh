# label: coupled
# timeout: 400
#------------------------------------------------------------------------------
# coupling voidFraction in the bend, from t = 0: base case A at half its mesh
# density (5.2 mm cells, about 8 volumes of the largest particle) at the
# reference steps, the particles injected from t = 0, to 0.14 s, and the same
# case void-free.  With each particle's volume in the cell of its centre the
# gas fraction's rate ddt(alphac) turned injection and cell changes into
# volume sources and this run's pressure drop swung between -1443 and
# 1688 Pa until the swing guard stopped it at 0.13 s
# (benchmarks/speedAccuracy/results/voidFractionSwing.md); with the
# particles' volume spread over the fraction's kernel and the inlet fixing
# the mixture's volume flux (couplingModels::voidFraction, pneuBendFoam's
# mixtureInlet.H) it must hold.  Checks:
#  - the run ends, no guard stopped it; the mass balances;
#  - the pressure drop's mean step-to-step swing over 0.11-0.13 s is below
#    1 % of its mean (void-free: 0.02 %; the kernel at 1.1 times the cells'
#    reach instead of 2: 12 %);
#  - the mean pressure drop over that window is within 3 % of the void-free
#    run's (the solids fraction is about 0.1 %, the drag laws differ:
#    diFelice against Schiller-Naumann; measured 0.4 %);
#  - the particle volume the gas fraction holds, sum((1 - alphac) V) at
#    t = 0.1 s, equals the particles' own volume sum(pi d^3/6) from the
#    cloud's output within 0.5 % (the kernel keeps every particle's volume
#    in the gas domain; the particles still entering count in part: one
#    or two of some 450 here, measured -0.31 %);
#  - the log names the kernel radius (at least twice the cells' reach) and
#    the mixture's volume flux at the inlet, 11.9 m/s times the inlet's
#    area (within the polygon's 5 % inside the circle).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
makeCase()
{
    copyTutorial baseCaseA "$1"
    (
        cd "$1" || exit 1
        foamDictionary -entry density -set 0.5 system/bendGeometryDict > /dev/null
        pneuBendMesh > log.pneuBendMesh 2>&1 || exit 1
        sed -i "s/^coupling .*/coupling            $2;/" constant/cloudProperties
        grep -q "^coupling  *$2;" constant/cloudProperties || { echo "FAIL coupling $2 not set"; exit 1; }
        printf 'endTime         0.14;\nwriteFormat     ascii;\n' > system/controlDict.short
        printf 'injectionStartTime 0;\nanalysis { windowStart 0; }\n' > constant/cloudProperties.short
        foamDictionary -entry functions/pressureDrop/writeInterval -set 1 system/controlDict > /dev/null
        blockMesh > log.blockMesh 2>&1 || exit 1
        pneuBendFoam > log.pneuBendFoam 2>&1
        echo "$1: pneuBendFoam exit status $?"
        postProcess -func writeCellVolumes -time 0.1 > log.writeCellVolumes 2>&1
    )
}
makeCase voidage voidFraction
makeCase voidFree voidFree

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, os, re, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, checkCloudBalances, finish


def window(case, t0=0.11, t1=0.1326):
    rows = [[float(v) for v in l.split()] for l in open(case + '/postProcessing/pressureDrop/0/pressureDrop.dat')
            if not l.startswith('#')]
    dp = [r[4] for r in rows if t0 < r[0] <= t1 + 1e-9]
    swing = sum(abs(b - a) for a, b in zip(dp, dp[1:]))/max(len(dp) - 1, 1)
    return sum(dp)/len(dp), swing, len(dp)


def scalars(path):
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(', text)
    n = int(m.group(1))
    return [float(v) for v in text[m.end():].split(None, n)[:n]]


log = open('voidage/log.pneuBendFoam').read()
check('End' in log.split('\n')[-10:] or '\nEnd\n' in log, 'voidFraction from rest ran to 0.14 s')
check('FOAM FATAL' not in log, 'no guard stopped it')
dpV, swingV, n = window('voidage')
dpF, swingF, _ = window('voidFree')
print('     dp over 0.11-0.13 s (%d steps): voidFraction %.2f Pa, swing %.3f Pa; void-free %.2f Pa, swing %.3f Pa'
      % (n, dpV, swingV, dpF, swingF))
check(n > 200 and swingV < 0.01*dpV, 'mean step-to-step swing %.3f Pa below 1 %% of dp (%.2f Pa)' % (swingV, 0.01*dpV))
check(abs(dpV/dpF - 1) < 0.03, 'dp %.2f Pa within 3 %% of void-free %.2f Pa (%+.2f %%)' % (dpV, dpF, 100*(dpV/dpF - 1)))
alphac = scalars('voidage/0.1/alphac')
V = scalars('voidage/0.1/V')
held = sum((1 - a)*v for a, v in zip(alphac, V))
text = open('voidage/0.1/lagrangian/demCloud/d').read()
m = re.search(r'(\d+)\s*\(', text)
d = [float(x) for x in text[m.end():].split(None, int(m.group(1)))[:int(m.group(1))]]
own = sum(math.pi*x**3/6 for x in d)
checkCloudBalances('voidage', log, len(d))
check(len(d) > 100 and abs(held/own - 1) < 0.005,
      'particle volume in alphac %.5g m^3 = the %d particles\' own %.5g m^3 (%+.3f %%)'
      % (held, len(d), own, 100*(held/own - 1)))
m = re.search(r'kernel of radius (\S+) m .* cells reach (\S+) m from', log)
check(m is not None and float(m.group(1)) >= 2*float(m.group(2)) - 1e-12,
      'kernel radius %s m, at least twice the cells\' reach %s m' % m.groups() if m else 'kernel radius logged')
m = re.search(r'fixes the mixture\'s volume flux (\S+) m\^3/s', log)
circle = 11.9*math.pi*0.025**2
check(m is not None and 0.95 < float(m.group(1))/circle <= 1,
      'the inlet fixes the mixture\'s volume flux %s m^3/s: 11.9 m/s times the inlet, within the 5 %% the'
      ' polygonal inlet of the coarse mesh lies inside the circle (%.5g m^3/s)' % (m.group(1) if m else '?', circle))
finish()
PYEOF
