"""bendBlocks -- the block structure of the pneuBend O-grid pipe mesh and its
writers for blockMesh (system/blockMeshDict) and gmsh (bend.geo).

The mesh is a sequence of cross-section *stations* along the pipe.  Each
station carries 8 vertices: the 4 corners of the O-grid core (square with
slightly bulged sides) and the 4 wall points at the same angles
phi = -45, 45, 135, 225 deg.  Between two consecutive stations there are 5
hexahedral blocks: the core and 4 ring blocks (ring block i is centred on
phi = 90 i deg: 0 inner side of the bend, 1 +z, 2 outer side, 3 -z).

In-plane section coordinates (u, w): u along the local "inner" direction
(towards the bend's centre of curvature: +y in the horizontal pipe, -x in the
vertical pipe), w along +z.  phi is measured from u towards w.

Exactness of the wall points:
  * straight pipe blocks: circular arcs at both ends, straight axial edges;
    the interpolated wall-face points lie on the cylinder;
  * bend: one block layer per axial cell, the stations are planes through
    the torus axis whose wall edges are exact circular arcs -- every wall
    point lies on an arc edge, i.e. on the torus;
  * mitre corner region: one block layer per axial cell on tilted planes
    (a fan about the pivot line x = -Lc, y = Lc); the wall edges are ellipses
    written as polyLines whose points are the mesh nodes themselves, placed at
    equal chord lengths on the ellipse, so that blockMesh's (chord-length
    parametrised) node placement hits them exactly.
"""

import math

import numpy as np

PHI0 = [math.radians(-45.0 + 90.0 * i) for i in range(4)]


# ----------------------------------------------------------------------------
# Stations
# ----------------------------------------------------------------------------

class Station(object):
    """Maps section coordinates (u, w) to 3D points."""

    def __init__(self, kind, value, g, perpendicular=True):
        self.kind = kind
        self.value = value
        self.g = g
        self.perpendicular = perpendicular

    def pos(self, u, w):
        return np.array(self.posTuple(u, w))

    def posTuple(self, u, w):
        g = self.g
        k, v = self.kind, self.value
        if k == "hx":                       # plane x = v of the horizontal pipe
            return (v, u, w)
        if k == "bend":                     # bend angle v (rad)
            R = g.R
            return (R * math.sin(v) - u * math.sin(v),
                    R - R * math.cos(v) + u * math.cos(v), w)
        if k == "vy":                       # plane y = v of the vertical pipe
            return (g.R - u, v, w)
        if k == "mh":                       # mitre, horizontal side, t = tan(alpha)
            Lc = g.Lc
            return (-Lc + v * (Lc - u), u, w)
        if k == "mv":                       # mitre, vertical side, c = cot(alpha)
            Lc = g.Lc
            return (-u, Lc - (Lc - u) * v, w)
        raise ValueError(k)

    def centre(self):
        return self.pos(0.0, 0.0)


def stationsAndSegments(g):
    """Stations along the pipe and the segments (nCells, zone) between them."""
    dAx = g.axialCellSizeByD
    dB = g.bendCellSizeByD
    st, seg = [], []
    if not g.mitre:
        nB = g.nAxial(0.5 * math.pi * g.R, dB, minimum=2, even=True)
        st.append(Station("hx", -g.Lh, g))
        for k in range(nB + 1):
            st.append(Station("bend", 0.5 * math.pi * k / nB, g))
        st.append(Station("vy", g.R + g.Lv, g))
        seg.append((g.nAxial(g.Lh, dAx), "horizontalPipe"))
        for k in range(nB):
            seg.append((1, "bendLower" if k < nB // 2 else "bendUpper"))
        seg.append((g.nAxial(g.Lv, dAx), "verticalPipe"))
    else:
        Lc = g.Lc
        if not (g.r < Lc < min(g.Lh, g.Lv)):
            raise ValueError("mitre: need D/2 < cornerLengthByD*D < LhByD*D, "
                             "LvByD*D")
        nC = g.nAxial(Lc, dB, minimum=1)
        st.append(Station("hx", -g.Lh, g))
        for k in range(nC + 1):
            st.append(Station("mh", k / float(nC), g, perpendicular=(k == 0)))
        for k in range(1, nC + 1):
            c = 1.0 - k / float(nC)
            st.append(Station("mv", c, g, perpendicular=(k == nC)))
        st.append(Station("vy", g.Lv, g))
        seg.append((g.nAxial(g.Lh - Lc, dAx), "horizontalPipe"))
        seg += [(1, "bendLower")] * nC + [(1, "bendUpper")] * nC
        seg.append((g.nAxial(g.Lv - Lc, dAx), "verticalPipe"))
    return st, seg


# ----------------------------------------------------------------------------
# Section layout
# ----------------------------------------------------------------------------

class Section(object):
    def __init__(self, g):
        self.r = g.r
        self.rc = g.coreRatio * g.r                 # core corner radius
        self.a = self.rc / math.sqrt(2.0)           # core half side
        self.am = self.a + g.coreCurvature * (self.rc - self.a)  # mid-side
        if not (0.0 < g.coreRatio < 1.0):
            raise ValueError("coreRatio must be in (0, 1)")
        if not (0.0 <= g.coreCurvature < 1.0):
            raise ValueError("coreCurvature must be in [0, 1)")
        self.nc = g.nCoreCells
        self.nr = g.nRingCells
        self.radialGrading = self._grading(g.firstCellHeight)

    def _grading(self, h1):
        """blockMesh expansion ratio (last/first cell, core -> wall) of the
        ring's radial edges for a first-cell height h1 at the mid-side."""
        n = self.nr
        L = self.r - self.am
        if n == 1:
            return 1.0

        def total(q):
            return h1 * n if abs(q - 1.0) < 1e-12 else h1 * (q ** n - 1.0) / (q - 1.0)

        lo, hi = 1e-3, 1e3
        for _ in range(200):
            mid = math.sqrt(lo * hi)
            if total(mid) < L:
                lo = mid
            else:
                hi = mid
        q = math.sqrt(lo * hi)        # growth wall -> core
        return q ** (-(n - 1))

    def corner(self, i):
        p = PHI0[i % 4]
        return (self.rc * math.cos(p), self.rc * math.sin(p))

    def wall(self, i):
        p = PHI0[i % 4]
        return (self.r * math.cos(p), self.r * math.sin(p))

    def coreArc(self, i, n):
        """n+1 points (u, w) along core edge i -> i+1 (exact arc)."""
        a, am = self.a, self.am
        beta = PHI0[i % 4] + math.pi / 4
        if abs(am - a) < 1e-14:
            s = np.linspace(-a, a, n + 1)
            loc = [(a, x) for x in s]
        else:
            d = (2 * a * a - am * am) / (2 * (a - am))
            rho = am - d
            psi0 = math.atan2(a, a - d)
            loc = [(d + rho * math.cos(t), rho * math.sin(t))
                   for t in np.linspace(-psi0, psi0, n + 1)]
        cb, sb = math.cos(beta), math.sin(beta)
        return [(x * cb - y * sb, x * sb + y * cb) for x, y in loc]

    def coreArcCentre(self, i):
        a, am = self.a, self.am
        d = (2 * a * a - am * am) / (2 * (a - am))
        beta = PHI0[i % 4] + math.pi / 4
        return (d * math.cos(beta), d * math.sin(beta))

    def wallArc(self, i, n):
        p0 = PHI0[i % 4]
        return [(self.r * math.cos(t), self.r * math.sin(t))
                for t in np.linspace(p0, p0 + math.pi / 2, n + 1)]


def equalChordPoints(P, t0, t1, n):
    """Parameters t0 = s_0 < s_1 < ... < s_n = t1 on the curve P(t) with all
    chords |P(s_k+1) - P(s_k)| equal."""
    if n == 1:
        return [t0, t1]

    dist = math.dist

    def nextParam(t, c):
        p = P(t)
        lo, hi = t, t1
        if dist(P(hi), p) < c:
            return None
        for _ in range(52):
            mid = 0.5 * (lo + hi)
            if dist(P(mid), p) < c:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def march(c):
        ts = [t0]
        for _ in range(n - 1):
            t = nextParam(ts[-1], c)
            if t is None:
                return None
            ts.append(t)
        return ts

    clo, chi = 0.0, dist(P(t1), P(t0))
    for _ in range(52):
        c = 0.5 * (clo + chi)
        ts = march(c)
        if ts is None or dist(P(t1), P(ts[-1])) < c:
            chi = c
        else:
            clo = c
    ts = march(0.5 * (clo + chi))
    return ts + [t1]


# ----------------------------------------------------------------------------
# Block structure
# ----------------------------------------------------------------------------

class BlockStructure(object):
    """vertices, curved edges, blocks, boundary faces and zones."""

    def __init__(self, g):
        self.g = g
        self.sec = sec = Section(g)
        self.stations, self.segments = stationsAndSegments(g)
        nc, nr = sec.nc, sec.nr
        self.vertices = []
        for s in self.stations:
            for i in range(4):
                self.vertices.append(s.pos(*sec.corner(i)))
            for i in range(4):
                self.vertices.append(s.pos(*sec.wall(i)))

        # curved edges: key (va, vb) -> dict(kind, mid/centre/points, dense)
        self.edges = {}
        for k, s in enumerate(self.stations):
            for i in range(4):
                C0, C1 = self.C(k, i), self.C(k, i + 1)
                W0, W1 = self.W(k, i), self.W(k, i + 1)
                if g.coreCurvature > 0:
                    if s.perpendicular:
                        m = sec.coreArc(i, 2)[1]
                        self.edges[(C0, C1)] = dict(
                            kind="arc", mid=s.pos(*m),
                            centre=s.pos(*sec.coreArcCentre(i)))
                    else:
                        pts = [s.pos(*q) for q in sec.coreArc(i, max(16, 2 * nc))]
                        self.edges[(C0, C1)] = dict(kind="poly", points=pts[1:-1],
                                                    dense=pts[1:-1])
                if s.perpendicular:
                    m = sec.wallArc(i, 2)[1]
                    self.edges[(W0, W1)] = dict(kind="arc", mid=s.pos(*m),
                                                centre=s.centre())
                else:
                    r = sec.r

                    def P(t, s=s, r=r):
                        return s.pos(r * math.cos(t), r * math.sin(t))

                    def Pt(t, s=s, r=r):
                        return s.posTuple(r * math.cos(t), r * math.sin(t))
                    p0 = PHI0[i]
                    ts = equalChordPoints(Pt, p0, p0 + math.pi / 2, nc)
                    dense = [P(t) for t in
                             np.linspace(p0, p0 + math.pi / 2, max(33, 4 * nc + 1))]
                    self.edges[(W0, W1)] = dict(kind="poly",
                                                points=[P(t) for t in ts[1:-1]],
                                                dense=dense[1:-1])

        # blocks: (vertex list, cells, grading, zone)
        self.blocks = []
        self.patches = {"inlet": [], "outlet": [], "wall": []}
        gR = sec.radialGrading
        last = len(self.stations) - 2
        for k, (nAx, zone) in enumerate(self.segments):
            a = [self.C(k, 3), self.C(k, 0), self.C(k, 1), self.C(k, 2)]
            b = [self.C(k + 1, 3), self.C(k + 1, 0), self.C(k + 1, 1), self.C(k + 1, 2)]
            self.blocks.append((a + b, (nc, nc, nAx), (1.0, 1.0, 1.0), zone))
            for i in range(4):
                a = [self.C(k, i), self.W(k, i), self.W(k, i + 1), self.C(k, i + 1)]
                b = [self.C(k + 1, i), self.W(k + 1, i), self.W(k + 1, i + 1),
                     self.C(k + 1, i + 1)]
                self.blocks.append((a + b, (nr, nc, nAx), (gR, 1.0, 1.0), zone))
            for blk in self.blocks[-5:]:
                v = blk[0]
                if k == 0:
                    self.patches["inlet"].append([v[0], v[3], v[2], v[1]])
                if k == last:
                    self.patches["outlet"].append([v[4], v[5], v[6], v[7]])
            for blk in self.blocks[-4:]:
                v = blk[0]
                self.patches["wall"].append([v[1], v[2], v[6], v[5]])

    def C(self, k, i):
        return 8 * k + (i % 4)

    def W(self, k, i):
        return 8 * k + 4 + (i % 4)

    def nCells(self):
        return sum(c[0] * c[1] * c[2] for _, c, _, _ in self.blocks)

    # ------------------------------------------------------------------------
    def blockMeshDict(self, header=""):
        out = []
        w = out.append
        w(FOAM_HEADER % "blockMeshDict")
        w(header)
        w("scale 1;\n\nvertices\n(\n")
        for i, p in enumerate(self.vertices):
            w("    (%s)  // %d\n" % (_v(p), i))
        w(");\n\nblocks\n(\n")
        for v, c, gr, zone in self.blocks:
            w("    hex (%s) %s (%d %d %d) simpleGrading (%s)\n"
              % (" ".join(map(str, v)), zone, c[0], c[1], c[2],
                 " ".join("%.10g" % x for x in gr)))
        w(");\n\nedges\n(\n")
        for (a, b), e in sorted(self.edges.items()):
            if e["kind"] == "arc":
                w("    arc %d %d (%s)\n" % (a, b, _v(e["mid"])))
            elif e["points"]:
                w("    polyLine %d %d\n    (\n" % (a, b))
                for p in e["points"]:
                    w("        (%s)\n" % _v(p))
                w("    )\n")
        w(");\n\nboundary\n(\n")
        for name, typ in (("inlet", "patch"), ("outlet", "patch"), ("wall", "wall")):
            w("    %s\n    {\n        type %s;\n        faces\n        (\n" % (name, typ))
            for f in self.patches[name]:
                w("            (%s)\n" % " ".join(map(str, f)))
            w("        );\n    }\n")
        w(");\n\nmergePatchPairs\n(\n);\n\n" + FOAM_FOOTER)
        return "".join(out)

    # ------------------------------------------------------------------------
    def gmshGeo(self, header=""):
        """gmsh .geo (built-in kernel): the same blocks as transfinite
        hexahedral volumes."""
        out = []
        w = out.append
        w(header)
        w("// all-hex: transfinite curves/surfaces/volumes + recombine\n")
        w("Mesh.RecombineAll = 1;\nMesh.Recombine3DAll = 0;\n"
          "Mesh.MshFileVersion = 2.2;\nGeometry.Tolerance = 1e-12;\n\n")
        for i, p in enumerate(self.vertices):
            w("Point(%d) = {%s, 1};\n" % (i + 1, _v(p, ", ")))
        nextPoint = [len(self.vertices) + 1]

        def newPoint(p):
            t = nextPoint[0]
            nextPoint[0] += 1
            w("Point(%d) = {%s, 1};\n" % (t, _v(p, ", ")))
            return t

        # curves: every block edge, with its cell count and progression
        curves = {}      # (a, b) -> tag (oriented a->b)
        curveCells = {}
        curveProg = {}

        def blockEdges(v, c, gr):
            # (a, b, cells, grading along a->b)
            E = []
            for (p, q) in ((0, 1), (3, 2), (4, 5), (7, 6)):
                E.append((v[p], v[q], c[0], gr[0]))
            for (p, q) in ((0, 3), (1, 2), (4, 7), (5, 6)):
                E.append((v[p], v[q], c[1], gr[1]))
            for (p, q) in ((0, 4), (1, 5), (2, 6), (3, 7)):
                E.append((v[p], v[q], c[2], gr[2]))
            return E

        tag = [1]
        for v, c, gr, _ in self.blocks:
            for a, b, n, gg in blockEdges(v, c, gr):
                if (a, b) in curves or (b, a) in curves:
                    continue
                t = tag[0]
                tag[0] += 1
                if (b, a) in self.edges:
                    a, b, gg = b, a, 1.0 / gg
                e = self.edges.get((a, b))
                if e is None:
                    w("Line(%d) = {%d, %d};\n" % (t, a + 1, b + 1))
                elif e["kind"] == "arc":
                    ctr = newPoint(e["centre"])
                    w("Circle(%d) = {%d, %d, %d};\n" % (t, a + 1, ctr, b + 1))
                else:
                    ids = [newPoint(p) for p in e["dense"]]
                    w("Spline(%d) = {%d, %s, %d};\n"
                      % (t, a + 1, ", ".join(map(str, ids)), b + 1))
                curves[(a, b)] = t
                curveCells[t] = n
                curveProg[t] = gg ** (1.0 / (n - 1)) if n > 1 else 1.0
        w("\n")
        for t in sorted(curveCells):
            if abs(curveProg[t] - 1.0) > 1e-12:
                w("Transfinite Curve{%d} = %d Using Progression %.12g;\n"
                  % (t, curveCells[t] + 1, curveProg[t]))
            else:
                w("Transfinite Curve{%d} = %d;\n" % (t, curveCells[t] + 1))
        w("\n")

        def sc(a, b):
            if (a, b) in curves:
                return curves[(a, b)]
            return -curves[(b, a)]

        faces = {}
        surfTag = [1]

        def surface(f):
            key = tuple(sorted(f))
            if key in faces:
                return faces[key]
            t = surfTag[0]
            surfTag[0] += 1
            loop = [sc(f[j], f[(j + 1) % 4]) for j in range(4)]
            w("Curve Loop(%d) = {%s};\nSurface(%d) = {%d};\n"
              "Transfinite Surface{%d} = {%s};\nRecombine Surface{%d};\n"
              % (t, ", ".join(map(str, loop)), t, t, t,
                 ", ".join(str(x + 1) for x in f), t))
            faces[key] = t
            return t

        HEXFACES = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4),
                    (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))
        zones = {}
        for bi, (v, c, gr, zone) in enumerate(self.blocks):
            s = [surface([v[j] for j in hf]) for hf in HEXFACES]
            vt = bi + 1
            w("Surface Loop(%d) = {%s};\nVolume(%d) = {%d};\n"
              "Transfinite Volume{%d} = {%s};\n"
              % (vt, ", ".join(map(str, s)), vt, vt, vt,
                 ", ".join(str(x + 1) for x in v)))
            zones.setdefault(zone, []).append(vt)
        w("\n")
        for name in ("inlet", "outlet", "wall"):
            ids = [faces[tuple(sorted(f))] for f in self.patches[name]]
            w("Physical Surface(\"%s\") = {%s};\n" % (name, ", ".join(map(str, ids))))
        for zi, zone in enumerate(("horizontalPipe", "bendLower", "bendUpper",
                                   "verticalPipe")):
            if zone in zones:
                w("Physical Volume(\"%s\") = {%s};\n"
                  % (zone, ", ".join(map(str, zones[zone]))))
        return "".join(out)


def _v(p, sep=" "):
    return sep.join("%.12g" % (0.0 if abs(x) < 1e-15 else x) for x in p)


FOAM_HEADER = r"""/*--------------------------------*- C++ -*----------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""

FOAM_FOOTER = "// ************************************************************************* //\n"
