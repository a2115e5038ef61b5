# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Particle conveying through the bend: coarse base case A, 0.1 s (500 gas
# steps), two-way void-free coupling (the base case's own).  Particles
# injected at 7 m/s are accelerated
# by the 11.9 m/s gas along the 0.5 m horizontal pipe, pass the bend and
# must reach the vertical pipe (centre y > R + D/2 = 0.075 m); none lost;
# injected mass = in domain + exited to round-off; the cell tracking needs
# no global search after a failed walk.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
coupledCase 0.1 0.1
foamDictionary -entry coupling -set voidFree constant/cloudProperties > /dev/null
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
foamDictionary -entry writePrecision -set 12 system/controlDict > /dev/null
pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -30 log.pneuBendFoam; exit 1; }
sed -n '/demCloud demCloud summary/,/momentum-balance/p' log.pneuBendFoam

"$PNEUBEND_PYTHON" - <<'PYEOF'
import re, sys
import numpy as np
log = open('log.pneuBendFoam').read()
ok = True
def check(cond, text):
    global ok
    print(('ok   ' if cond else 'FAIL ') + text)
    ok = ok and cond
counts = re.findall(r'^demCloud demCloud: (\d+) in domain, (\d+) injected, (\d+) exited, (\d+) lost', log, re.M)
check(len(counts) == 500, '%d gas steps' % len(counts))
check(all(c[3] == '0' for c in counts) and 'lost at' not in log, 'no particle lost')
mass = re.findall(r'^demCloud mass: injected (\S+) kg = in domain (\S+) \+ exited (\S+) \+ lost (\S+) ', log, re.M)
err = max(abs(float(a) - float(b) - float(c) - float(d)) / max(float(a), 1e-30) for a, b, c, d in mass)
check(err < 1e-12, 'mass account: max relative error %.2e' % err)
m = re.search(r'(\d+) global searches after a failed walk', log)
check(m and m.group(1) == '0', 'no global search after a failed walk')
# positions: "(x y z) celli" per particle
text = open('0.1/lagrangian/demCloud/positions').read()
pos = np.array([[float(v) for v in t] for t in re.findall(r'^\((\S+) (\S+) (\S+)\) \d+$', text, re.M)])
n = len(pos)
check(n == int(counts[-1][0]), 'positions file holds the %d particles in the domain' % n)
R, D = 0.05, 0.05
vertical = int((pos[:, 1] > R + D / 2).sum())
print('     particles: %d in the horizontal pipe, %d in the bend, %d in the vertical pipe (max y %.3f m)'
      % ((pos[:, 0] < 0).sum(), ((pos[:, 0] >= 0) & (pos[:, 1] <= R)).sum(), (pos[:, 1] > R).sum(), pos[:, 1].max()))
check(vertical > 0, '%d particles reached the vertical pipe (y > %.3f m)' % (vertical, R + D / 2))
sys.exit(0 if ok else 1)
PYEOF
echo PASS
