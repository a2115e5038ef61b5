# label: coupled
# timeout: 300
#------------------------------------------------------------------------------
# Two-way coupling (voidFree) through the gas solution: the gas momentum
# balance of a periodic duct holding fixed particles.
#
# A square duct 40 x 20 x 20 mm (8 x 6 x 6 cells), periodic in x (cyclic
# patches), no-slip walls, laminar gas (rho 1.2 kg/m^3, nu 5e-4 m^2/s:
# Re_H = 40 at the mean velocity 1 m/s, the slowest viscous mode decays in
# H^2/(2 pi^2 nu) = 0.04 s), driven by OpenFOAM's meanVelocityForce fvOption
# that holds the mean velocity at Ubar = (1 0 0) m/s and reports the
# pressure gradient G [m/s^2] it applies.  80 spheres of d = 1 mm at random
# fixed positions (particleMotion frozen, at rest; seed 7; >= 3 mm from the
# walls, so their Re is in (0.5, 1000), the Schiller-Naumann branch),
# interpolation cell, dragSource explicit; 0.4 s = 10 decay times (200
# gas steps of 2e-3 s).  Run with and without the particles.
#
# At steady state the gas's whole-domain momentum balance in x is
#     rho G V = F_wall + sum f_drag,
# F_wall the wall shear force from the solution (wallShearStress function
# object, integrated over the walls by surfaceFieldValue areaIntegrate),
# sum f_drag the drag of the particles, evaluated in this script by the
# Schiller-Naumann law from the gas velocity the run wrote in the particle's
# cell (not from the source the gas got).  Checks:
#   - the flow is steady: G changed by < 1e-8 relative over the last 20
#     steps (measured 0 to the log's 12 digits);
#   - without particles: rho G0 V = F_wall0 within 1e-6 relative;
#   - with particles: (rho G V - F_wall)/sum f_drag = 1 within 1e-6 (the
#     added pressure gradient is the particles' drag per unit volume,
#     sum f_drag/V; issue 13 asked for 1 %).
#   Tolerance 1e-6: at steady state the discrete balance is exact (periodic
#   x: the convection and pressure sums cancel over the domain; on this
#   orthogonal mesh the wall shear of the function object, nu snGrad(U), is
#   the momentum equation's own wall flux), the solvers converge to 1e-12,
#   and the drag evaluated here from the written U equals the run's (the
#   gas velocity at the step's start) once steady; measured ~1e-12.  A
#   source missing from the gas (coupling oneWay) gives 0, a source scaled
#   wrongly by the cell volume anything but 1.
#   - reported: rho (G - G0) V / sum f_drag (not 1: the particles also
#     change the velocity profile and so the wall shear).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
top=$(pwd)

ductCase()
{
    local dir=$1 particles=$2
    mkdir -p "$dir/system" "$dir/constant" "$dir/0"
    cd "$dir" || return 1
    local header='FoamFile { version 2.0; format ascii; class dictionary; object'
    cat > system/blockMeshDict <<EOF
$header blockMeshDict; }
convertToMeters 0.001;
vertices ((0 0 0) (40 0 0) (40 20 0) (0 20 0) (0 0 20) (40 0 20) (40 20 20) (0 20 20));
blocks (hex (0 1 2 3 4 5 6 7) (8 6 6) simpleGrading (1 1 1));
boundary
(
    periodicIn { type cyclic; neighbourPatch periodicOut; faces ((0 4 7 3)); }
    periodicOut { type cyclic; neighbourPatch periodicIn; faces ((1 2 6 5)); }
    walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
EOF
    cat > system/controlDict <<EOF
$header controlDict; }
application pneuBendFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime 0.4; deltaT 2e-3; writeControl timeStep; writeInterval 200;
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false; adjustTimeStep no;
functions
{
    wallShearStress { type wallShearStress; libs ("libfieldFunctionObjects.so");
        patches (walls); writeControl writeTime; log false; }
    wallShearForce { type surfaceFieldValue; libs ("libfieldFunctionObjects.so");
        writeControl timeStep; writeInterval 1; log false; writeFields false;
        regionType patch; name walls; operation areaIntegrate; fields (wallShearStress); }
}
EOF
    periodicDuctGas
    if [ "$particles" = yes ]; then
        "$PNEUBEND_PYTHON" - > constant/fixed.particles <<'EOF'
import numpy as np
# 80 spheres of radius 0.5 mm, at rest, >= 3 mm from the walls, >= 2 mm apart,
# >= 0.1 mm from every cell face (the test finds each one's cell by the grid)
rng = np.random.default_rng(7)
h = np.array([5e-3, 20e-3 / 6, 20e-3 / 6])
P = []
while len(P) < 80:
    x = rng.uniform([0, 3e-3, 3e-3], [40e-3, 17e-3, 17e-3])
    f = x / h - np.floor(x / h)
    if (np.minimum(f, 1 - f) * h < 1e-4).any():
        continue
    if all(np.linalg.norm(x - p) >= 2e-3 for p in P):
        P.append(x)
print('# x y z vx vy vz wx wy wz radius: fixed spheres (tests/cases/coupled_periodicDrag.sh)')
for p in P:
    print('%.17g %.17g %.17g 0 0 0 0 0 0 5e-4' % tuple(p))
EOF
        cat > constant/cloudProperties <<EOF
$header cloudProperties; }
cloudName demCloud; coupling voidFree; dragModel schillerNaumann; dragSource explicit;
interpolation cell; particleMotion frozen; manualInjection "constant/fixed.particles";
timeStep 2e-6; injectionStartTime 0; checkInterval 1000;
contactModel { normalTangential hertzMindlin; rolling none; }
particle { density 1123; shearModulus 1e7; poissonsRatio 0.3; }
wall { shearModulus 7.93e10; poissonsRatio 0.3; }
particleParticle { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
particleWall { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
injection { patch periodicIn; massFlowRate 0; velocity (0 0 0); seed 1;
    sizeDistribution { type fixed; diameter 1e-3; } }
outlets ();
wallPatches (walls);
EOF
    fi
    blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; return 1; }
    pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -30 log.pneuBendFoam; cd "$top"; return 1; }
    cd "$top"
}

ductCase "$top/gas" no || exit 1
ductCase "$top/particles" yes || exit 1
grep -q "demCloud demCloud: 80 particles from" "$top/particles/log.pneuBendFoam" \
    || { echo "FAIL the 80 particles were not read"; exit 1; }

"$PNEUBEND_PYTHON" - "$top" <<'PYEOF'
import os, re, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish, vectors
top = sys.argv[1]
rho, nu = 1.2, 5e-4
mu = rho * nu
L, H = 40e-3, 20e-3
V = L * H * H
n = np.array([8, 6, 6])
h = np.array([L, H, H]) / n

def gradients(case):
    log = open(os.path.join(case, 'log.pneuBendFoam')).read()
    return np.array([float(g) for g in re.findall(r'pressure gradient = (\S+)', log)])

def wallForce(case):
    rows = [l for l in open(os.path.join(case, 'postProcessing', 'wallShearForce', '0',
                                          'surfaceFieldValue.dat')) if not l.startswith('#')]
    t, fx = rows[-1].split()[0], float(rows[-1].split()[1].strip('('))
    return float(t), -rho * fx          # the stress on the gas is -wallShearStress

def cellU(case):
    t = max((d for d in os.listdir(case) if re.match(r'^[0-9.e+-]+$', d)), key=float)
    txt = open(os.path.join(case, t, 'U')).read()
    body = txt[txt.index('internalField'):txt.index('boundaryField')]
    return np.array(vectors_from(body))

def vectors_from(text):
    return [tuple(float(v) for v in m) for m in re.findall(r'\(([^\s()]+) ([^\s()]+) ([^\s()]+)\)', text)]

G0, G = gradients(top + '/gas'), gradients(top + '/particles')
check(len(G0) >= 200 and len(G) >= 200, 'meanVelocityForce reported its gradient every step (%d, %d)' % (len(G0), len(G)))
for name, g in (('without particles', G0), ('with particles', G)):
    drift = abs(g[-1] - g[-21]) / abs(g[-1])
    check(drift < 1e-8, '%s: steady, G changed by %.1e relative over the last 20 steps' % (name, drift))
t0, Fw0 = wallForce(top + '/gas')
t1, Fw = wallForce(top + '/particles')
check(abs(t0 - 0.4) < 1e-9 and abs(t1 - 0.4) < 1e-9, 'wall shear force of the last step (t = %g s)' % t1)
b0 = rho * G0[-1] * V / Fw0 - 1
print('     without particles: rho G0 V = %.6e N, wall shear force %.6e N' % (rho * G0[-1] * V, Fw0))
check(abs(b0) < 1e-6, 'without particles: rho G0 V = wall shear force within 1e-6 (%+.1e relative)' % b0)
# laminar square duct (Shah & London: f Re = 56.91, Darcy, D_h = H): reported
fRe = 2 * G0[-1] * H * H / (nu * 1.0)
print('     REPORTED: f Re = 2 G0 D_h^2/(nu Ubar) = %.2f (fully developed laminar square duct 56.91;'
      ' 6 x 6 cells across)' % fRe)

# the drag of each fixed particle from the written gas velocity in its cell
U = cellU(top + '/particles')
P = np.loadtxt(top + '/particles/constant/fixed.particles')
cells = np.floor(P[:, :3] / h).astype(int)
index = cells[:, 0] + n[0] * (cells[:, 1] + n[1] * cells[:, 2])
d = 2 * P[:, 9]
ur = U[index] - P[:, 3:6]
Re = rho * np.linalg.norm(ur, axis=1) * d / mu
check(Re.min() > 0.5 and Re.max() < 1000, 'particle Re %.2f .. %.2f (the Schiller-Naumann branch)' % (Re.min(), Re.max()))
f = (3 * np.pi * mu * d * (1 + 0.15 * Re ** 0.687))[:, None] * ur
F = f.sum(0)
print('     sum f_drag = (%.6e %.6e %.6e) N (Schiller-Naumann from the written U); wall %.6e N, rho G V %.6e N'
      % (F[0], F[1], F[2], Fw, rho * G[-1] * V))
ratio = (rho * G[-1] * V - Fw) / F[0]
check(abs(ratio - 1) < 1e-6, 'with particles: (rho G V - F_wall)/sum f_drag = 1 %+.1e (1 within 1e-6)' % (ratio - 1))
print('     REPORTED: rho (G - G0) V/sum f_drag = %.4f (the wall shear changes with the particles: %+.2f %%)'
      % (rho * (G[-1] - G0[-1]) * V / F[0], 100 * (Fw / Fw0 - 1)))
finish()
PYEOF
echo PASS
