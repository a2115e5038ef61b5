# label: guard
# timeout: 300
#------------------------------------------------------------------------------
# The solver reports the numbers that decide the models: at start-up, from
# the case, the mass loading, the injected solids fraction and the Stokes
# number (checked against the same formulas evaluated here from the case's
# values, to 1e-6); during the run the peak local solids fraction, with a
# warning when it passes voidFreeSolidsFractionLimit under voidFree
# coupling (lowered here to 1e-3 so that the coarse run, peak ~0.05, trips
# it; on the base mesh one particle, 1.15e-8 m^3, fills 0.4 of the smallest
# cells, 2.9e-8 m^3, so the default 0.1 warns there, as it should).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
coupledCase 0.04 1
foamDictionary -entry checkInterval -set 50 constant/cloudProperties > /dev/null
foamDictionary -entry voidFreeSolidsFractionLimit -add 1e-3 constant/cloudProperties > /dev/null
pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -30 log.pneuBendFoam; exit 1; }

"$PNEUBEND_PYTHON" - <<'PYEOF'
import math, re, sys
log = open('log.pneuBendFoam').read()
ok = True
def check(cond, text):
    global ok
    print(('ok   ' if cond else 'FAIL ') + text)
    ok = ok and cond

# The case: air 1.225 kg/m^3, 1.8e-5 Pa s; 11.9 m/s; Gs 31.1 over the inlet
# patch area A (from the log); particles 1123 kg/m^3, radius uniform in
# [1.15, 1.65] mm, injected at 7 m/s
A = float(re.search(r'injection at patch inlet \(area (\S+) m\^2\)', log).group(1))
rhoG, muG, U, rhoP, d, v = 1.225, 1.8e-5, 11.9, 1123.0, 2.8e-3, 7.0
mdot = 31.1 * A
loading = mdot / (rhoG * U * A)
fraction = mdot / (rhoP * v * A)
Re = rhoG * d * (U - v) / muG
tau = rhoP * d**2 / (18 * muG * (1 + 0.15 * Re**0.687))
stokes = tau * U / math.sqrt(4 * A / math.pi)

reported = {
    'mass loading': float(re.search(r'mass loading \(solids/gas mass flow\) (\S+)', log).group(1)),
    'injected solids fraction': float(re.search(r'solids volume fraction of the injected stream (\S+)', log).group(1)),
    'Stokes number': float(re.search(r'Stokes number tau_p U/D = (\S+)', log).group(1)),
}
for name, expected in (('mass loading', loading), ('injected solids fraction', fraction),
                       ('Stokes number', stokes)):
    value = reported[name]
    check(abs(value - expected) < 1e-6 * expected, '%s %.6g (expected %.6g)' % (name, value, expected))

peaks = [float(p) for p in re.findall(r'regime: peak local solids fraction (\S+)', log)]
check(len(peaks) >= 2 and max(peaks) > 0, 'peak local solids fraction reported during the run (%s)'
      % ', '.join('%.3g' % p for p in peaks))
check(re.search(r"Peak local solids fraction .* > 0.001 \('voidFreeSolidsFractionLimit'", log) is not None
      and 'consider coupling voidFraction' in log, 'voidFree warns above voidFreeSolidsFractionLimit')
sys.exit(0 if ok else 1)
PYEOF
echo PASS
