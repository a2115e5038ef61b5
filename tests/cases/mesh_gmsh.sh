#!/bin/bash
# label: mesh
# timeout: 600
# The gmsh route (pneuBendMesh -gmsh -run: bend.geo -> gmsh -3 -format msh2 ->
# gmshToFoam -> wall patch retyped to wall) for R/D = 1 and 0 (mitre) at the
# base density, and R/D = 1.5 and 3 at density 0.5: checkMesh "Mesh OK.",
# all-hex, patches inlet/outlet (patch) and wall (wall), cellZones
# bendLower/bendUpper non-empty and on their side of the 45 deg plane, wall
# points on the pipe surface within 1e-6 D; and the same cell count and
# min/max cell volumes as blockMesh from the same parameters (within 1e-6
# relative for R/D > 0; 1e-2 for the mitre, whose tilted core edges blockMesh
# interpolates on polyLines and gmsh on splines).
set -e -o pipefail
top=${PNEUBEND_DIR:?}
tool=$top/applications/utilities/pneuBendMesh/pneuBendMesh
fail() { echo "FAIL: $*"; exit 1; }
command -v gmsh > /dev/null || fail "gmsh not found"
stat() {  # log -> "cells minVol maxVol"
    sed -n 's/^  cells \([0-9]*\).*/\1/p' "$1"
    sed -n 's/^  min cell volume \([^ ]*\) m^3, max cell volume \([^ ]*\) m^3/\1 \2/p' "$1"
}
for opts in "-RbyD 1" "-RbyD 0" "-RbyD 1.5 -density 0.5" "-RbyD 3 -density 0.5"
do
    name=$(echo "$opts" | tr -d ' -')
    echo "=== $name: pneuBendMesh $opts -gmsh -run"
    for kind in gmsh block
    do
        mkdir -p "$name.$kind/system"
        cp "$top/tutorials/pneumaticBend/baseCaseA/system/bendGeometryDict" "$name.$kind/system/"
    done
    start=$SECONDS
    # shellcheck disable=SC2086
    (cd "$name.gmsh" && "$tool" $opts -gmsh -run -stats -check -tol 1e-6) | tee "log.$name.gmsh" \
        || fail "$name: gmsh mesh checks failed"
    echo "      gmsh chain + checks: $((SECONDS - start)) s"
    grep -q '^\$PhysicalNames' "$name.gmsh/bend.msh" || fail "$name: bend.msh has no physical names"
    # shellcheck disable=SC2086
    (cd "$name.block" && "$tool" $opts -run -stats) > "log.$name.block" \
        || fail "$name: blockMesh of the same parameters failed"
    g=$(stat "log.$name.gmsh" | tr '\n' ' ')
    b=$(stat "log.$name.block" | tr '\n' ' ')
    echo "      gmsh:      cells, min, max volume: $g"
    echo "      blockMesh: cells, min, max volume: $b"
    case "$opts" in *"RbyD 0"*) rtol=1e-2 ;; *) rtol=1e-6 ;; esac
    /usr/bin/python3 - "$g" "$b" "$rtol" <<'PY' || fail "$name: gmsh and blockMesh meshes differ"
import sys
g = [float(x) for x in sys.argv[1].split()]
b = [float(x) for x in sys.argv[2].split()]
rtol = float(sys.argv[3])
assert len(g) == 3 and len(b) == 3, (g, b)
assert g[0] == b[0], "cell counts %d vs %d" % (g[0], b[0])
for i in (1, 2):
    assert abs(g[i] - b[i]) <= rtol * b[i], "volumes %g vs %g" % (g[i], b[i])
print("ok:   gmsh and blockMesh meshes agree (cells, min/max volume within %g)"
      % rtol)
PY
done
echo "mesh_gmsh: all checks passed"
