# label: mesh
# timeout: 600
#------------------------------------------------------------------------------
# pneuBendMesh -stl: constant/triSurface/pipeWall.stl, the exact pipe wall for
# the DEM's `wallSurface triSurface`, for R/D = 1, 1.5, 3 and the mitre at
# stlKinkAngle 2 deg (and R/D = 1 at 1 deg):
#   - every vertex on the pipe (bendGeometry.wallDeviation) within 2e-6 D
#     (the binary STL's float32 coordinates: 6e-8 relative to ~1 m);
#   - closed: every edge shared by exactly two triangles (vertices matched to
#     1e-9 m after the float32 rounding, which is the same for equal doubles);
#   - normals out of the fluid: a point 0.1 mm along a facet's normal from
#     its centroid is outside the pipe;
#   - neighbouring facets meet at most at stlKinkAngle, plus the float32
#     rounding's bound on each edge (4 x 6e-8 x |x| / the shorter edge of the
#     two facets, ~0.01 deg), except along the mitre's cut (the mitre's own
#     dihedral angles);
#   - the straight pipes' facets next to the bend are as long as the bend's on
#     its centre line and grow by at most 1.2x per row (the smoothed wall's
#     vertex normals there, SmoothedFacets.hpp);
#   - stlKinkAngle 0 and 20 stop naming bendGeometryDict and the range.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
mesher=$PNEUBEND_DIR/applications/utilities/pneuBendMesh/pneuBendMesh
copyTutorial baseCaseA case
failures=0
for spec in "1 2" "1 1" "1.5 2" "3 2" "0 2"; do
    set -- $spec
    (cd case && "$mesher" -noWrite -stl -RbyD "$1" -stlKinkAngle "$2" > ../log.stl 2>&1) \
        || { echo "FAIL pneuBendMesh -stl -RbyD $1"; cat log.stl; failures=$((failures + 1)); continue; }
    "$PNEUBEND_PYTHON" - "$1" "$2" <<'PYEOF' || failures=$((failures + 1))
import sys, os
import numpy as np
sys.path.insert(0, os.path.join(os.environ["PNEUBEND_DIR"], "applications/utilities/pneuBendMesh"))
import bendGeometry
RbyD, kink = float(sys.argv[1]), float(sys.argv[2])
g = bendGeometry.BendGeometry.fromCase("case", {"RbyD": RbyD})
data = open("case/constant/triSurface/pipeWall.stl", "rb").read()
n = int(np.frombuffer(data[80:84], "<u4")[0])
records = np.frombuffer(data[84:], dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
ok = True
def check(condition, text):
    global ok
    print(("ok   " if condition else "FAIL ") + "R/D %g, %g deg: " % (RbyD, kink) + text)
    ok = ok and condition
check(len(records) == n and len(data) == 84 + 50 * n, "%d triangles, binary size consistent" % n)
v = records["v"].astype(float)
deviation = np.abs(g.wallDeviation(v.reshape(-1, 3))).max() / g.D
check(deviation < 2e-6, "vertices on the pipe: max |deviation| %.3g D" % deviation)
normal = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
normal /= np.linalg.norm(normal, axis=1)[:, None]
centroid = v.mean(axis=1)
outside = g.wallDeviation(centroid + 1e-4 * normal) > 0
check(outside.all(), "normals out of the fluid (%d inward)" % (~outside).sum())
keys = np.round(v.reshape(-1, 3) / 1e-9).astype(np.int64)
_, ids = np.unique(keys, axis=0, return_inverse=True)
ids = ids.reshape(-1, 3)
edges = {}
for t, (a, b, c) in enumerate(ids):
    for e in ((a, b), (b, c), (c, a)):
        edges.setdefault((min(e), max(e)), []).append(t)
open_edges = [e for e, ts in edges.items() if len(ts) != 2]
# the pipe is open at the inlet and the outlet: their rims are the only boundary
rim = [e for e in open_edges if len(edges[e]) == 1]
vertices = v.reshape(-1, 3)
uniq = np.zeros((ids.max() + 1, 3)); uniq[ids.ravel()] = vertices
atEnds = [abs(uniq[a][0] + g.Lh) < 1e-6 * g.D or abs(uniq[a][1] - (g.R + g.Lv)) < 1e-6 * g.D for a, _ in rim]
check(len(rim) == len(open_edges) and all(atEnds),
      "closed except the inlet and outlet rims (%d edges, %d not shared by two)" % (len(edges), len(open_edges)))
worst = 0.0
excess = -1.0
eps32 = 6e-8
def shortestEdge(t):
    return min(np.linalg.norm(v[t][k] - v[t][(k + 1) % 3]) for k in range(3))
for e, ts in edges.items():
    if len(ts) != 2:
        continue
    a, b = uniq[e[0]], uniq[e[1]]
    if g.mitre and abs(a[0] + a[1]) < 1e-6 * g.D and abs(b[0] + b[1]) < 1e-6 * g.D:
        continue  # the mitre's cut
    angle = np.degrees(np.arccos(np.clip(np.dot(normal[ts[0]], normal[ts[1]]), -1, 1)))
    if angle <= worst and angle <= kink:
        continue
    rounding = np.degrees(4 * eps32 * np.abs(np.concatenate([v[ts[0]], v[ts[1]]])).max()
                          / min(shortestEdge(ts[0]), shortestEdge(ts[1])))
    worst = max(worst, angle)
    excess = max(excess, angle - kink - rounding)
check(excess <= 0.0, "largest kink between neighbouring facets %.4f deg (stlKinkAngle %g; beyond it plus the "
      "float32 bound: %.2g deg)" % (worst, kink, max(excess, 0.0)))
if not g.mitre:
    # The straight pipes' facets next to the bend are graded to the bend's on its centre
    # line (the smoothed wall's vertex normals there): the rows of the horizontal pipe's
    # vertices, x, step up from the bend by at most 1.2x each (plus the scaling to the length)
    rows = np.unique(np.round(vertices[np.abs(vertices[:, 0]) < g.Lh + 1e-9][:, 0], 9))
    rows = rows[rows <= 1e-9]
    steps = np.diff(rows)[::-1]
    bendFacet = 0.5 * np.pi * g.R / np.ceil(90.0 / (0.99 * kink))
    largest = g.Lh / np.ceil(g.Lh / (g.axialCellSizeByD * g.D))
    growth = (steps[1:] / steps[:-1]).max()
    check(abs(steps[0] - min(bendFacet, largest)) <= 0.05 * bendFacet and growth <= 1.2 * 1.05
          and steps.max() <= 1.05 * largest,
          "the horizontal pipe's facets next to the bend %.3g mm (the bend's on its centre line %.3g mm), growing "
          "by at most %.3f to %.3g mm" % (1e3 * steps[0], 1e3 * bendFacet, growth, 1e3 * steps.max()))
sys.exit(0 if ok else 1)
PYEOF
done
for bad in 0 20; do
    if (cd case && "$mesher" -noWrite -stl -stlKinkAngle $bad > ../log.bad 2>&1); then
        echo "FAIL stlKinkAngle $bad: accepted"; failures=$((failures + 1))
    elif grep -qF "bendGeometryDict (option -stlKinkAngle) = $bad is outside the allowed range (0, 10]" log.bad; then
        echo "ok   stlKinkAngle $bad: $(tail -n 1 log.bad | cut -c1-120)"
    else
        echo "FAIL stlKinkAngle $bad: unexpected message"; cat log.bad; failures=$((failures + 1))
    fi
done
[ "$failures" = 0 ] || { echo "$failures failure(s)"; exit 1; }
echo PASS
