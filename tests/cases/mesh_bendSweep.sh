#!/bin/bash
# label: mesh
# timeout: 600
# blockMesh meshes from pneuBendMesh for R/D = 0 (mitre), 1, 1.5, 3 at the
# base density, and R/D = 1 and 0 at densities 0.5 and 1.5: each must give
# checkMesh "Mesh OK.", all-hex, right patches and types, non-empty
# bendLower/bendUpper on their side of the 45 deg plane, and every wall point
# on the cylinders/torus (mitre: the two cylinders) within 1e-6 D.
set -e -o pipefail
top=${PNEUBEND_DIR:?}
tool=$top/applications/utilities/pneuBendMesh/pneuBendMesh
fail() { echo "FAIL: $*"; exit 1; }
run() {   # name, options...
    name=$1; shift
    echo "=== $name: pneuBendMesh $*"
    mkdir -p "$name/system"
    cp "$top/tutorials/pneumaticBend/baseCaseA/system/bendGeometryDict" "$name/system/"
    start=$SECONDS
    (cd "$name" && "$tool" "$@" -run -stats -check -tol 1e-6) | tee "log.$name" \
        || fail "$name: mesh checks failed"
    cells=$(sed -n 's/^  cells \([0-9]*\) (hexahedra \([0-9]*\)).*/\1 \2/p' "log.$name")
    set -- $cells
    [ -n "$1" ] && [ "$1" = "$2" ] || fail "$name: not all-hex ($cells)"
    echo "      $name: $1 hexahedra, $((SECONDS - start)) s"
}
for r in 0 1 1.5 3
do
    run "RbyD$r" -RbyD $r
done
for d in 0.5 1.5
do
    run "RbyD1_density$d" -RbyD 1 -density $d
    run "RbyD0_density$d" -RbyD 0 -density $d
done
echo "mesh_bendSweep: all checks passed"
