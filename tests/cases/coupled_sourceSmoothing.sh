# label: coupled
# timeout: 600
#------------------------------------------------------------------------------
# The momentum source spread over a physical length (sourceSmoothing,
# cloudProperties sourceSmoothingLength L), independent of the CFD mesh.
#
# A square duct 48 x 36 x 36 mm, periodic in x (cyclic patches), no-slip
# walls, laminar gas (nu 5e-4 m^2/s) driven at 1 m/s by meanVelocityForce,
# holding one frozen sphere (d 2 mm, at rest) at (2.9, 18.4, 17.7) mm: 2.9 mm
# from the periodic plane, so the kernel wraps round it (the cyclic
# patches' coupling), and 4.2 kernel widths from the walls.  Two gas steps of
# 1e-3 s, written every step.  Runs (L = 3 mm but the control):
#   h3        cells of 3 mm (16 x 12 x 12), dragSource explicit
#   h2        cells of 2 mm (24 x 18 x 18)
#   aniso     cells of 2 x 3 x 1.5 mm (24 x 12 x 24)
#   semi      h2 with dragSource semiImplicit
#   parallel  h2 on 2 processors, cut at y = 18 mm through the kernel
#   control   h2 without smoothing (L = 0)
# Checks, on the written particleMomentumSource S of the second step:
#   - the source is conserved: sum S V dt = the step's drag impulse booked
#     in the particle's cell (particleDragImpulse, the impulse before the
#     smoothing) within 1e-12 relative (each diffusion step moves flux from
#     one cell into the next: round-off);
#   - the kernel's variance per axis about its centroid is 2 L^2 within
#     0.5 % on every mesh (theory: a conservative explicit diffusion over
#     tau = L^2 on an unbounded uniform grid of any spacing adds exactly
#     2 tau per axis; the walls, 3.9 to 4.6 standard deviations from the
#     particle's cell, take up to 0.16 % off), and the centroid is the centre
#     of the particle's cell within 1e-6 m (the kernel is symmetric; the
#     walls' unequal distances shift it by up to 0.7 um); the control's
#     variance is 0 (the source in one cell), which the check must refuse;
#   - S >= 0 along the drag everywhere (the weights are non-negative);
#   - semi: the semi-implicit exchange balances to 1e-12 at every step (the
#     log's "semiImplicit drag balance": the change of the gas velocity is
#     smoothed by the same symmetric operator as K);
#   - parallel: S equals the serial h2's within 1e-12 of its largest value;
#   - bad input: L < 0 and L above a quarter of the mesh's smallest extent
#     stop naming the entry and the allowed range.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
top=$(pwd)

smoothingCase()
{
    local dir=$1 nx=$2 ny=$3 nz=$4 length=$5 drag=${6:-explicit}
    mkdir -p "$dir/system" "$dir/constant" "$dir/0"
    cd "$dir" || return 1
    local header='FoamFile { version 2.0; format ascii; class dictionary; object'
    cat > system/blockMeshDict <<EOD
$header blockMeshDict; }
convertToMeters 0.001;
vertices ((0 0 0) (48 0 0) (48 36 0) (0 36 0) (0 0 36) (48 0 36) (48 36 36) (0 36 36));
blocks (hex (0 1 2 3 4 5 6 7) ($nx $ny $nz) simpleGrading (1 1 1));
boundary
(
    periodicIn { type cyclic; neighbourPatch periodicOut; faces ((0 4 7 3)); }
    periodicOut { type cyclic; neighbourPatch periodicIn; faces ((1 2 6 5)); }
    walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
EOD
    cat > system/controlDict <<EOD
$header controlDict; }
application pneuBendFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime 2e-3; deltaT 1e-3; writeControl timeStep; writeInterval 1;
purgeWrite 0; writeFormat ascii; writePrecision 17; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false; adjustTimeStep no;
EOD
    cat > system/decomposeParDict <<EOD
$header decomposeParDict; }
numberOfSubdomains 2; method simple; coeffs { n (1 2 1); }
EOD
    periodicDuctGas
    echo '2.9e-3 18.4e-3 17.7e-3 0 0 0 0 0 0 1e-3' > constant/fixed.particles
    cat > constant/cloudProperties <<EOD
$header cloudProperties; }
cloudName demCloud; coupling voidFree; dragModel schillerNaumann; dragSource $drag;
interpolation cell; particleMotion frozen; manualInjection "constant/fixed.particles";
sourceSmoothingLength $length;
timeStep 5e-6; injectionStartTime 0; checkInterval 1000;
contactModel { normalTangential hertzMindlin; rolling none; }
particle { density 1123; shearModulus 1e7; poissonsRatio 0.3; }
wall { shearModulus 7.93e10; poissonsRatio 0.3; }
particleParticle { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
particleWall { restitution 0.4; slidingFriction 0.3; rollingFriction 0.005; }
injection { patch periodicIn; massFlowRate 0; velocity (0 0 0); seed 1;
    sizeDistribution { type fixed; diameter 2e-3; } }
outlets ();
wallPatches (walls);
EOD
    blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; cd "$top"; return 1; }
    postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1 \
        || { tail log.writeCellCentres; cd "$top"; return 1; }
    cd "$top"
}

runCase()
{
    (cd "$1" && pneuBendFoam > log.pneuBendFoam 2>&1) || { tail -30 "$1/log.pneuBendFoam"; return 1; }
}

smoothingCase "$top/h3" 16 12 12 3e-3 && runCase "$top/h3" || exit 1
smoothingCase "$top/h2" 24 18 18 3e-3 && runCase "$top/h2" || exit 1
smoothingCase "$top/aniso" 24 12 24 3e-3 && runCase "$top/aniso" || exit 1
smoothingCase "$top/semi" 24 18 18 3e-3 semiImplicit && runCase "$top/semi" || exit 1
smoothingCase "$top/control" 24 18 18 0 && runCase "$top/control" || exit 1
smoothingCase "$top/parallel" 24 18 18 3e-3 || exit 1
(
    cd "$top/parallel" || exit 1
    decomposePar -force > log.decomposePar 2>&1 || { tail log.decomposePar; exit 1; }
    mpirun --allow-run-as-root --oversubscribe -np 2 pneuBendFoam -parallel > log.pneuBendFoam 2>&1 \
        || { tail -30 log.pneuBendFoam; exit 1; }
    reconstructPar -latestTime -fields '(particleMomentumSource)' -noLagrangian > log.reconstructPar 2>&1 \
        || { tail log.reconstructPar; exit 1; }
) || exit 1

# bad input
for bad in -0.001 0.01; do
    smoothingCase "$top/bad$bad" 16 12 12 "$bad" || exit 1
    (cd "$top/bad$bad" && pneuBendFoam > log.pneuBendFoam 2>&1) && { echo "FAIL sourceSmoothingLength $bad ran"; exit 1; }
    grep -q "Entry 'sourceSmoothingLength' in .*cloudProperties.* = $bad is outside the allowed range \[0, 0.009" \
        "$top/bad$bad/log.pneuBendFoam" \
        || { echo "FAIL sourceSmoothingLength $bad: no error naming the entry and the range"; grep -A3 "FOAM FATAL" "$top/bad$bad/log.pneuBendFoam"; exit 1; }
    echo "ok   sourceSmoothingLength $bad stops naming the entry and the range [0, 0.009]"
done

"$PNEUBEND_PYTHON" - "$top" <<'PYEOF'
import os, re, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import check, finish
top = sys.argv[1]
L, dt, box = 3e-3, 1e-3, np.array([48e-3, 36e-3, 36e-3])
particle = np.array([2.9e-3, 18.4e-3, 17.7e-3])

def field(path):
    text = open(path).read()
    body = text[text.index('internalField'):text.index('boundaryField')]
    m = re.search(r'nonuniform List<vector>\s*(\d+)', body)
    if not m:
        value = [float(v) for v in re.search(r'uniform \((\S+) (\S+) (\S+)\)', body).groups()]
        return None, np.array(value)
    n = int(m.group(1))
    rows = re.findall(r'\(([^\s()]+) ([^\s()]+) ([^\s()]+)\)', body[m.end():])[:n]
    return n, np.array(rows, dtype=float)

def load(case):
    n, C = field(os.path.join(top, case, '0', 'C'))
    V = np.prod(box) / n       # uniform blocks
    _, J = field(os.path.join(top, case, '0.002', 'particleDragImpulse'))
    J = np.broadcast_to(J, C.shape)
    path = os.path.join(top, case, '0.002', 'particleMomentumSource')
    if case == 'control':
        # unsmoothed, the source is not written: the gas takes J/(V dt)
        check(not os.path.exists(path), 'control  (L = 0): particleMomentumSource not written')
        return C, V, J / (V * dt), J
    _, S = field(path)
    return C, V, np.broadcast_to(S, C.shape), J

moments = {}
for case in ('h3', 'h2', 'aniso', 'control'):
    C, V, S, J = load(case)
    booked = J.sum(0)
    total = S.sum(0) * V * dt
    error = np.linalg.norm(total - booked) / np.linalg.norm(booked)
    check(error < 1e-12, '%-8s sum S V dt = the booked impulse %.6e N s within 1e-12 (%.1e)'
          % (case, booked[0], error))
    cell = np.argmax(np.linalg.norm(J, axis=1))
    # positions relative to the particle's cell centre, x wrapped round the periodic plane
    d = C - C[cell]
    d[:, 0] = (d[:, 0] + 0.5 * box[0]) % box[0] - 0.5 * box[0]
    w = S[:, 0] / S[:, 0].sum()
    centroid = (w[:, None] * d).sum(0)
    variance = (w[:, None] * (d - centroid) ** 2).sum(0)
    moments[case] = variance
    print('     %-8s booked in the cell at %s mm; centroid offset %s m; variance per axis / 2 L^2 = %s'
          % (case, np.round(C[cell] * 1e3, 2), np.array2string(centroid, precision=2),
             np.array2string(variance / (2 * L * L), precision=5)))
    if case == 'control':
        check(variance.max() < 1e-3 * 2 * L * L,
              'control  (L = 0): the source in the particle\'s cell (variance %.1e of 2 L^2): the'
              ' check below would refuse it' % (variance.max() / (2 * L * L)))
        continue
    check(np.abs(variance / (2 * L * L) - 1).max() < 5e-3,
          '%-8s variance per axis = 2 L^2 within 0.5 %% (%s)' % (case, np.array2string(100 * (variance / (2 * L * L) - 1), precision=3)))
    check(np.abs(centroid).max() < 1e-6, '%-8s centroid at the particle cell\'s centre within 1e-6 m (%.1e)'
          % (case, np.abs(centroid).max()))
    check(S[:, 0].min() >= -1e-12 * S[:, 0].max(), '%-8s S_x >= 0 everywhere (min/max %.1e)'
          % (case, S[:, 0].min() / S[:, 0].max()))
    near = np.linalg.norm(d, axis=1) < 1.5 * np.sqrt(2) * L
    print('     %-8s share of the source within 1.5 sqrt(2) L of the cell centre %.4f, largest cell %.3e of the total'
          % (case, w[near].sum(), w.max()))

drag = {case: load(case)[3].sum(0)[0] for case in ('h3', 'h2', 'aniso', 'control')}
print('     REPORTED: the particle\'s drag impulse of the second step [N s]: smoothed h3 %.4e, h2 %.4e,'
      ' aniso %.4e; unsmoothed h2 %.4e (its own source slows its cell\'s gas)'
      % (drag['h3'], drag['h2'], drag['aniso'], drag['control']))

log = open(os.path.join(top, 'semi', 'log.pneuBendFoam')).read()
balance = [float(x) for x in re.findall(r'semiImplicit drag balance: .*relative difference (\S+)', log)]
check(len(balance) == 2 and max(balance) < 1e-12,
      'semi     semiImplicit drag balance at every step within 1e-12 (%s)' % balance)

# The run profile books the smoothing on a line of its own (S, K and the
# semi-implicit correction's velocity change), nothing when it is off
def smoothingSeconds(case):
    text = open(os.path.join(top, case, 'log.pneuBendFoam')).read()
    block = text[text.rindex('run profile over'):]
    return float(re.search(r'^\s+coupling: source smoothing\s+(\S+) s', block, re.M).group(1))
profile = {case: smoothingSeconds(case) for case in ('semi', 'control')}
check(profile['semi'] > 0 and profile['control'] == 0,
      'profile  the source smoothing\'s line: %.3g s smoothed (semi), %.3g s without (control)'
      % (profile['semi'], profile['control']))

_, Sserial = field(os.path.join(top, 'h2', '0.002', 'particleMomentumSource'))
_, Sparallel = field(os.path.join(top, 'parallel', '0.002', 'particleMomentumSource'))
difference = np.abs(Sparallel - Sserial).max() / np.abs(Sserial).max()
check(Sparallel.shape == Sserial.shape and difference < 1e-12,
      'parallel S of 2 processors = serial within 1e-12 of its largest value (%.1e)' % difference)
finish()
PYEOF
