#!/bin/bash
# label: mesh
# timeout: 600
# The committed system/blockMeshDict of every pneumaticBend tutorial case is
# current (pneuBendMesh regenerates it byte-identically from the case's
# system/bendGeometryDict) and blockMesh turns it into a valid mesh:
# checkMesh "Mesh OK.", patches inlet/outlet (patch) and wall (wall), cellZones
# bendLower/bendUpper non-empty and on their side of the 45 deg plane, every
# wall point on the pipe's cylinders/torus within 1e-6 D; the base case
# (R/D = 1, full density) has about 30,000 cells (27,000..33,000).
set -e -o pipefail
top=${PNEUBEND_DIR:?}
tool=$top/applications/utilities/pneuBendMesh/pneuBendMesh
fail() { echo "FAIL: $*"; exit 1; }
for c in baseCaseA verificationCaseB
do
    src=$top/tutorials/pneumaticBend/$c
    echo "=== $c"
    [ -f "$src/system/bendGeometryDict" ] || fail "$c: no system/bendGeometryDict"
    [ -f "$src/system/blockMeshDict" ] || fail "$c: no system/blockMeshDict"
    mkdir -p "$c/system" "$c.regen/system"
    cp "$src/system/bendGeometryDict" "$src/system/blockMeshDict" "$c/system/"
    cp "$src/system/bendGeometryDict" "$c.regen/system/"
    (cd "$c.regen" && "$tool" > /dev/null)
    cmp -s "$c/system/blockMeshDict" "$c.regen/system/blockMeshDict" \
        || fail "$c: committed system/blockMeshDict differs from pneuBendMesh output (rerun pneuBendMesh in the case)"
    echo "ok:   committed blockMeshDict is current"
    start=$SECONDS
    (cd "$c" && "$tool" -noWrite -run -stats -check -tol 1e-6) | tee "log.$c" \
        || fail "$c: mesh checks failed"
    echo "      blockMesh + checks: $((SECONDS - start)) s"
    cells=$(sed -n 's/^  cells \([0-9]*\).*/\1/p' "log.$c")
    echo "      cells: $cells"
    if [ "$c" = baseCaseA ]
    then
        [ "$cells" -ge 27000 ] && [ "$cells" -le 33000 ] \
            || fail "base case has $cells cells, want about 30,000"
        echo "ok:   base case has about 30,000 cells"
    fi
done
echo "mesh_tutorialCases: all checks passed"
