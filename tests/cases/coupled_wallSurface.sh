# label: coupled
# timeout: 1200
#------------------------------------------------------------------------------
# The DEM's wall surface keyword (constant/cloudProperties wallSurface,
# src/dem/openfoam/coreSetup/coreSetup.H):
#   - the coarse coupled base case A (R/D = 1) with `wallSurface bendGeometry`
#     (the exact pipe of system/bendGeometryDict) to 0.12 s: the log names the
#     surface and the wall faces' largest distance from it (< 1e-3 D), no
#     particle is lost, and the wear fields on the CFD wall faces take the
#     bend's impacts (the contacts are mapped to the nearest wall face);
#   - the coarse verification case B (mitre) with `wallSurface triSurface` on
#     the STL that `pneuBendMesh -stl` writes (2 deg kinks) to 0.1 s, smoothed
#     (the default) and flat (smoothing none): the log names the STL, its
#     triangles and, smoothed, the welding's counts (the mitre's cut is a
#     feature edge, kept sharp; no non-manifold edge), no particle is lost, and
#     the wear fields take impacts;
#   - bad input stops with a message naming the dictionary, the entry and the
#     allowed values: an unknown wallSurface, a missing STL file, a smoothing
#     that is not phong or none, a featureAngle outside (0, 90], and a
#     bendGeometryDict whose pipe is not the mesh's (D 0.06 instead of 0.05).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
failures=0
pass() { echo "ok   $1"; }
fail() { echo "FAIL $1"; failures=$((failures + 1)); }

lastAccount() { grep -E "^demCloud .* lost[,;]" "$1" | tail -n 1; }
lostIn() { lastAccount "$1" | sed -E 's/.* ([0-9]+) lost[,;].*/\1/'; }

wallImpactSum()
{
    "$PNEUBEND_PYTHON" - "$1" <<'PYEOF'
import re, sys
text = open(sys.argv[1]).read()
block = text[text.index('    wall'):]
m = re.search(r'value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)', block)
print(sum(float(v) for v in m.group(2).split()) if m else 0.0)
PYEOF
}

# Runs the case here and checks it: it runs, the log names the DEM wall
# (extended regex), no particle is lost, the wall faces carry impacts.
#   runWithWall <what runs> <DEM wall log regex> <what the log names> <end time>
runWithWall()
{
    if pneuBendFoam > log.pneuBendFoam 2>&1; then
        pass "$1 runs"
    else
        fail "$1:"; tail -n 20 log.pneuBendFoam
    fi
    if grep -qE "$2" log.pneuBendFoam; then
        pass "$(grep "DEM wall:" log.pneuBendFoam | head -n 1)"
    else
        fail "the log does not name $3"
    fi
    local lost impacts
    lost=$(lostIn log.pneuBendFoam)
    if [ "$lost" = 0 ]; then pass "no particle lost: $(lastAccount log.pneuBendFoam | cut -d';' -f1)"
    else fail "lost particles: $(lastAccount log.pneuBendFoam)"; fi
    impacts=$(wallImpactSum "$4"/wallImpacts)
    if "$PNEUBEND_PYTHON" -c "import sys; sys.exit(0 if $impacts > 0 else 1)"; then
        pass "the wall faces carry the impacts (sum of wallImpacts per area $impacts 1/m^2)"
    else
        fail "no impacts on the wall faces"
    fi
}

# --- base case A, exact bend pipe ---------------------------------------------
mkdir A && cd A
coupledCase 0.12 0.06
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
foamDictionary -entry wallSurface -set bendGeometry constant/cloudProperties > /dev/null
runWithWall "base case A with wallSurface bendGeometry" "DEM wall: the exact bend pipe" "the exact bend pipe" 0.12

# --- bad input (on case A's mesh) ----------------------------------------------
expectError()
{
    local what=$1 pattern=$2
    if pneuBendFoam > log.bad 2>&1; then
        fail "$what: ran"
    elif grep -qE "$pattern" log.bad; then
        pass "$what: $(grep -E "$pattern" log.bad | head -n 1 | cut -c1-150)"
    else
        fail "$what: stopped without '$pattern':"; tail -n 8 log.bad
    fi
}
foamDictionary -entry endTime -set 0.0004 system/controlDict > /dev/null
rm -rf 0.06 0.12
cp constant/cloudProperties constant/cloudProperties.good
foamDictionary -entry wallSurface -set smooth constant/cloudProperties > /dev/null
expectError "wallSurface smooth" "Entry 'wallSurface' in .*cloudProperties.* = smooth is not one of the allowed values"
cp constant/cloudProperties.good constant/cloudProperties
foamDictionary -entry wallSurface -set triSurface constant/cloudProperties > /dev/null
foamDictionary -entry triSurfaceCoeffs -set "{ file missing.stl; }" constant/cloudProperties > /dev/null
expectError "a missing STL file" "Entry 'file' in .*triSurfaceCoeffs.*: no file .*/constant/triSurface/missing.stl"
cp constant/cloudProperties.good constant/cloudProperties
cp system/bendGeometryDict system/bendGeometryDict.good
foamDictionary -entry D -set 0.06 system/bendGeometryDict > /dev/null
expectError "bendGeometryDict D 0.06 on the D = 0.05 mesh" "wallSurface' in .* = bendGeometry: the wall patches' points lie up to"
cp system/bendGeometryDict.good system/bendGeometryDict
cd ..

# --- verification case B (mitre), STL ------------------------------------------
mkdir B && cd B
coupledCase 0.1 0.05 verificationCaseB
foamDictionary -entry writeFormat -set ascii system/controlDict > /dev/null
"$PNEUBEND_DIR/applications/utilities/pneuBendMesh/pneuBendMesh" -noWrite -stl -stlKinkAngle 2 > log.stl 2>&1 \
    || { fail "pneuBendMesh -stl"; cat log.stl; }
foamDictionary -entry wallSurface -set triSurface constant/cloudProperties > /dev/null
foamDictionary -entry triSurfaceCoeffs -set "{ file pipeWall.stl; }" constant/cloudProperties > /dev/null
cp constant/cloudProperties constant/cloudProperties.good
foamDictionary -entry triSurfaceCoeffs -set "{ file pipeWall.stl; smoothing round; }" constant/cloudProperties > /dev/null
expectError "smoothing round" "Entry 'smoothing' in .*triSurfaceCoeffs.* = round is not one of the allowed values"
foamDictionary -entry triSurfaceCoeffs -set "{ file pipeWall.stl; featureAngle 120; }" constant/cloudProperties > /dev/null
expectError "featureAngle 120" "Entry 'featureAngle' in .*triSurfaceCoeffs.* = 120 is outside the allowed range \\(0, 90\\]"
cp constant/cloudProperties.good constant/cloudProperties
runWithWall "case B with wallSurface triSurface, smoothed ($(tail -n 1 log.stl | cut -c1-80)...)" \
    "DEM wall: [0-9]+ triangles of .*pipeWall.stl.?, smoothed \(phong, feature angle 30 deg: [0-9]+ vertices, [1-9][0-9]* feature edges, [0-9]+ open edges, 0 non-manifold edges" \
    "the STL, smoothed, its cut a feature edge" 0.1
rm -rf 0.05 0.1
foamDictionary -entry triSurfaceCoeffs -set "{ file pipeWall.stl; smoothing none; }" constant/cloudProperties > /dev/null
runWithWall "case B with wallSurface triSurface, flat facets" \
    "DEM wall: [0-9]+ triangles of .*pipeWall.stl.?, flat facets" "the STL, flat" 0.1
cd ..

[ "$failures" = 0 ] || { echo "$failures failure(s)"; exit 1; }
echo PASS
