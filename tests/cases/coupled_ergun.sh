# label: coupled
# timeout: 300
#------------------------------------------------------------------------------
# coupling voidFraction validated by a fixed packed bed against Ergun.
#
# A straight square duct 84 x 24 x 24 mm (14 x 4 x 4 cells of 6 mm, slip
# walls, laminar gas: air rho 1.2 kg/m^3, mu 1.8e-5 Pa s) holds a bed of
# 4320 spheres of d = 2 mm on a simple cubic lattice of spacing 2 mm
# (27 per cell, particle volume fraction pi/6 exactly: eps = 0.476, the
# voidFraction distribution centre: each volume in its centre's cell) in the
# cells 2..11 along x, read by manualInjection and held fixed
# (particleMotion frozen).  The gas enters at the superficial velocity U.
# The pressure gradient is the slope of the cross-section mean of p_rgh
# over the interior bed cells 3..10 (the first and last bed cell excluded),
# after 60 gas steps (steady: the gas is incompressible and the walls slip,
# so the flow in the bed is plug flow from the first step on; the pressure
# gradient changes by < 1e-3 over the last 20 steps).
#
# Ergun: dp/L = 150 mu (1-eps)^2 U/(eps^3 d^2) + 1.75 rho (1-eps) U^2/(eps^3 d)
# with eps the mean alphac of the bed cells from the run.
#
# Tolerance 35 %: the drag is Di Felice (1994), not Ergun; for eps = 0.476
# the two correlations differ analytically (uniform plug flow: dp/L =
# n f/eps, model-A momentum) by -25.5 % at Re_p = 6.7, -23.5 % at 40 and
# -27.1 % at 133 (computed in this script from the formulas and printed;
# the run gives the same to 0.1 %), so 35 % leaves ~8 % margin; the
# simulation must reproduce THAT ratio to 2 % (the coarse mesh with 27
# particles per cell and a uniform bed has no other error source than the
# linear pressure interpolation) and lie within 35 % of Ergun.
# U = 0.05, 0.3 and 1 m/s (Re_p = rho U d/mu = 6.7, 40, 133), dragSource
# semiImplicit.  At U = 1 m/s and dt = 1e-3 s K dt/rho is 0.94
# (K dt/(rho eps) = 2, coupling number N = 2.9 with the slip stiffness):
# the explicit drag source must be refused there (the guard's limit N = 2)
# while semiImplicit is stable; explicit at dt = 2.5e-4 s (240 steps, N =
# 0.73) must give the semi-implicit pressure gradient to 0.5 % (the two forms
# are the same force in steady plug flow; found -0.23 %: the Rhie-Chow flux
# of the explicit form differs from the semi-implicit one's only by the
# weight 1/A vs 1/(A + K/rho) of the pressure interpolation, the discrete
# steady states by O(K dt/rho) of the pressure curvature; before the drag
# coefficient K weighted the flux's ddtCorr, pEqn.H, they differed by
# -3.4 %).  The semi-implicit interphase momentum balances to round-off at
# every step (1e-12; the particles take their share of K (u^(n+1) - u^n),
# frozen ones unmoved).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
top=$(pwd)

bedCase()
{
    local dir=$1 U=$2 drag=$3 dt=$4 nSteps=${5:-60}
    mkdir -p "$dir/system" "$dir/constant" "$dir/0"
    cd "$dir" || return 1
    local header='FoamFile { version 2.0; format ascii; class dictionary; object'
    cat > system/blockMeshDict <<EOF
$header blockMeshDict; }
convertToMeters 0.001;
vertices ((0 0 0) (84 0 0) (84 24 0) (0 24 0) (0 0 24) (84 0 24) (84 24 24) (0 24 24));
blocks (hex (0 1 2 3 4 5 6 7) (14 4 4) simpleGrading (1 1 1));
boundary
(
    inlet { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
EOF
    cat > system/controlDict <<EOF
$header controlDict; }
application pneuBendFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $(python3 -c "print($nSteps*$dt)"); deltaT $dt; writeControl timeStep; writeInterval $nSteps;
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false; adjustTimeStep no;
EOF
    cat > system/fvSchemes <<EOF
$header fvSchemes; }
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(alphaPhi,U) Gauss linearUpwind grad(U);
    div(((alphac*nuEff)*dev2(T(grad(U))))) Gauss linear;
    div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOF
    laminarDuctGas $U 1e-10
    python3 - > constant/bed.particles <<'EOF'
print('# x y z vx vy vz wx wy wz radius: simple cubic lattice, spacing 2 mm, d = 2 mm')
for i in range(30):
    for j in range(12):
        for k in range(12):
            print('%.6g %.6g %.6g 0 0 0 0 0 0 1e-3' % (1e-3*(13 + 2*i), 1e-3*(1 + 2*j), 1e-3*(1 + 2*k)))
EOF
    cat > constant/cloudProperties <<EOF
$header cloudProperties; }
cloudName demCloud; coupling voidFraction; dragSource $drag; interpolation cell;
voidFractionCoeffs { distribution centre; }  // a fixed lattice bed: exact per cell
particleMotion frozen; manualInjection "constant/bed.particles";
timeStep $(python3 -c "print($dt/1000)"); injectionStartTime 0; checkInterval 1000;
contactModel { normalTangential hertzMindlin; rolling none; }
particle { density 1123; shearModulus 1e7; poissonsRatio 0.3; }
wall { shearModulus 7.93e10; poissonsRatio 0.3; }
particleParticle { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
particleWall { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
injection { patch inlet; massFlowRate 0; velocity (0 0 0); seed 1;
    sizeDistribution { type fixed; diameter 2e-3; } }
outlets (outlet);
EOF
    blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; return 1; }
    pneuBendFoam > log.pneuBendFoam 2>&1 || { cd "$top"; return 1; }
    cd "$top"
}

fail() { tail -30 "$1/log.pneuBendFoam"; exit 1; }
bedCase "$top/U0.05" 0.05 semiImplicit 2e-3 || fail "$top/U0.05"
bedCase "$top/U0.3" 0.3 semiImplicit 2e-3 || fail "$top/U0.3"
bedCase "$top/U1" 1 semiImplicit 1e-3 || fail "$top/U1"
# explicit at the step of U1 (K dt/(rho eps) = 2; with the Di Felice law's
# slip stiffness s = 1.5 the coupling number N = s K dt/(rho eps) is 2.9,
# past the analytic limit 2 of the explicit source): the solver must refuse
# it with its diagnosis at the first step (before, it diverged after 25 steps)
if bedCase "$top/U1explicitStiff" 1 explicit 1e-3; then
    echo "FAIL explicit drag source at K dt/(rho eps) = 2 was not stopped"; exit 1
fi
if grep -q "Explicit drag source unstable" "$top/U1explicitStiff/log.pneuBendFoam"; then
    echo "ok   explicit drag source at K dt/(rho eps) = 2 refused: $(grep -m1 -o 'coupling number [0-9.]* > [0-9.]*' "$top/U1explicitStiff/log.pneuBendFoam") (semiImplicit at the same step is stable)"
else
    echo "FAIL explicit drag source at K dt/(rho eps) = 2 stopped without the coupling guard's diagnosis:"
    grep -A3 "FATAL" "$top/U1explicitStiff/log.pneuBendFoam" | head -5
    exit 1
fi
# explicit at a quarter of the step (K dt/(rho eps) = 0.5): stable, same result
bedCase "$top/U1explicit" 1 explicit 2.5e-4 240 || fail "$top/U1explicit"

"$PNEUBEND_PYTHON" - "$top" <<'PYEOF'
import os, re, sys
import numpy as np
top = sys.argv[1]
rho, mu, d = 1.2, 1.8e-5, 2e-3
nx, ny, nz, h = 14, 4, 4, 6e-3
ok = True
def check(cond, text):
    global ok
    print(('ok   ' if cond else 'FAIL ') + text)
    ok = ok and cond

def field(case, name):
    times = [t for t in os.listdir(case) if re.match(r'^[0-9.e+-]+$', t) and float(t) > 0]
    t = max(times, key=float)
    txt = open(os.path.join(case, t, name)).read()
    m = re.search(r'internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\(([^)]*)\)', txt)
    return np.array(m.group(1).split(), float).reshape(nz, ny, nx)

def diFelice(eps, U):
    # plug flow in the bed: slip w = U/eps, dp/L = n f/eps (model-A momentum)
    w = U / eps
    Re = eps * rho * d * w / mu
    CDRe = 24.0 if Re <= 0.5 else (24 * (1 + 0.15 * Re**0.687) if Re <= 1000 else 0.44 * Re)
    chi = 3.7 - 0.65 * np.exp(-0.5 * (1.5 - np.log10(Re))**2)
    beta = 0.25 * CDRe * np.pi * mu * 0.5 * d * eps**(1 - chi)
    n = (1 - eps) / (np.pi * d**3 / 6)
    return n * beta * w / eps

def result(case, U):
    p = field(case, 'p_rgh').mean(axis=(0, 1)) * rho
    a = field(case, 'alphac').mean(axis=(0, 1))
    x = (np.arange(nx) + 0.5) * h
    bed = slice(3, 11)
    dpdx = -np.polyfit(x[bed], p[bed], 1)[0]
    eps = a[2:12].mean()
    ergun = 150 * mu * (1 - eps)**2 * U / (eps**3 * d**2) + 1.75 * rho * (1 - eps) * U**2 / (eps**3 * d)
    return dpdx, eps, ergun, a

print('  U [m/s]  Re_p   eps     dp/L sim [Pa/m]  Ergun [Pa/m]  sim/Ergun  DiFelice(analytic)/Ergun  sim/analytic')
res = {}
for name, U in (('U0.05', 0.05), ('U0.3', 0.3), ('U1', 1.0), ('U1explicit', 1.0)):
    case = os.path.join(top, name)
    dpdx, eps, ergun, a = result(case, U)
    ana = diFelice(eps, U)
    res[name] = dpdx
    print('  %-10s %6.1f %.4f %14.2f %13.2f %10.3f %16.3f %18.4f'
          % (name, rho * U * d / mu, eps, dpdx, ergun, dpdx / ergun, ana / ergun, dpdx / ana))
    check(abs(eps - (1 - np.pi / 6)) < 1e-9, '%s: bed voidage %.6f = 1 - pi/6' % (name, eps))
    check(abs(a[0] - 1) < 1e-12 and abs(a[-1] - 1) < 1e-12, '%s: alphac = 1 outside the bed' % name)
    if name == 'U1explicit':
        continue
    check(abs(dpdx / ana - 1) < 0.02, '%s: pressure gradient = Di Felice plug-flow value within 2 %% (%.2f %%)' % (name, 100 * (dpdx / ana - 1)))
    check(abs(dpdx / ergun - 1) < 0.35, '%s: within 35 %% of Ergun (%.1f %%)' % (name, 100 * (dpdx / ergun - 1)))
    log = open(os.path.join(case, 'log.pneuBendFoam')).read()
    cn = [float(c) for c in re.findall(r'coupling number (\S+)', log)]
    print('     coupling number N = dt s K/(rho alphac) (last step) %.3g' % cn[-1])
    if name != 'U1explicit':
        b = [float(x) for x in re.findall(r'^semiImplicit drag balance: .* relative difference (\S+)', log, re.M)]
        print('     semi-implicit interphase balance (gas source with u^(n+1) vs particle impulse): last step %.2e, max %.2e' % (b[-1], max(b)))
        check(len(b) == 60 and max(b) < 1e-12, '%s: gas source with the new velocity = particle impulse with its implicit part, every step (max %.1e < 1e-12)' % (name, max(b)))
# The explicit form at a quarter of the step against the semi-implicit one:
# the same force in steady plug flow (see the header)
diff = res['U1explicit'] / res['U1'] - 1
check(abs(diff) <= 0.005, 'explicit (dt 2.5e-4 s) = semiImplicit (dt 1e-3 s) at U = 1 m/s within 0.5 %% (%+.2f %%)' % (100 * diff))
sys.exit(0 if ok else 1)
PYEOF
