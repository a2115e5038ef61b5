"""wallSurfaceStl -- the exact pipe wall of a BendGeometry as a triangulated
surface (binary STL), for the DEM's `wallSurface triSurface;` option
(constant/cloudProperties, triSurfaceCoeffs { file pipeWall.stl; }).

The wall is sampled on its own parameter grid, independent of the CFD mesh:
every vertex lies on the exact surface (cylinders, torus section; the mitre's
two cylinders meet on vertices of the cut ellipse, shared by both halves, so
the surface is closed).  Around the pipe and along the bend neighbouring
facets meet at kink angles <= stlKinkAngle (degrees; the chord deviation is
r (1 - cos(a/2)), 0.24 um for the default a = 0.5 deg at D = 0.05 m); the straight pipes
have facets axialCellSizeByD*D long, graded down next to a bend (ratio 1.2) to the
bend's facet length on its centre line, so that the vertex normals a smoothed contact
wall estimates there (`smoothing phong`) are not tilted by unequal facets.  Facet normals
point out of the fluid (the fluid is the STL's solid).
"""

import math
import struct

import numpy as np

__all__ = ["wallTriangles", "writeBinaryStl"]


def _gridTriangles(points, centres):
    """Triangles of a (nAxial+1, nAround) grid of points closed around,
    oriented away from the row centres (nAxial+1, 3)."""
    n, m = points.shape[0] - 1, points.shape[1]
    tris = []
    for k in range(n):
        a = points[k]
        b = np.roll(points[k], -1, axis=0)
        c = np.roll(points[k + 1], -1, axis=0)
        d = points[k + 1]
        centre = 0.5 * (centres[k] + centres[k + 1])
        for t in (np.stack([a, b, c], axis=1), np.stack([a, c, d], axis=1)):
            normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
            outward = t.mean(axis=1) - centre
            flip = np.einsum("ij,ij->i", normal, outward) < 0.0
            t[flip] = t[flip][:, [0, 2, 1]]
            tris.append(t)
    return np.concatenate(tris) if tris else np.zeros((0, 3, 3))


def _gradedDistances(length, first, largest, ratio=1.2):
    """Distances from 0 to `length`: steps from `first` growing by `ratio` up to
    `largest` (scaled to end on `length`)."""
    steps = []
    while sum(steps) < length:
        steps.append(min(largest, first * ratio ** len(steps)))
    steps = np.array(steps) * (length / sum(steps))
    return np.concatenate([[0.0], np.cumsum(steps)])


def wallTriangles(g, kinkAngleDeg):
    """(N, 3, 3) triangles of the wall of BendGeometry g."""
    if not (0.0 < kinkAngleDeg <= 10.0):
        raise ValueError("stlKinkAngle = %g is outside the allowed range (0, 10] deg"
                         % kinkAngleDeg)
    r, R = g.r, g.R
    # The parameter grid's angular step is at most 0.99 of the angle: splitting a
    # doubly curved quad into two triangles adds a second-order kink (~0.02 step^2)
    step = 0.99 * kinkAngleDeg
    nAround = int(math.ceil(360.0 / step))
    phi = 2.0 * math.pi * np.arange(nAround) / nAround
    c, s = np.cos(phi), np.sin(phi)
    nH = max(1, int(math.ceil(g.Lh / (g.axialCellSizeByD * g.D))))
    nV = max(1, int(math.ceil(g.Lv / (g.axialCellSizeByD * g.D))))
    parts = []
    if g.mitre:
        # horizontal half: (x, r cos, r sin) from x = -Lh to the cut x = -r cos
        u = np.linspace(0.0, 1.0, nH + 1)[:, None]
        xEnd = -r * c[None, :]
        x = -g.Lh + u * (xEnd + g.Lh)
        pts = np.stack([x, np.broadcast_to(r * c, x.shape),
                        np.broadcast_to(r * s, x.shape)], axis=-1)
        centres = np.stack([x.mean(axis=1), 0 * u[:, 0], 0 * u[:, 0]], axis=-1)
        parts.append(_gridTriangles(pts, centres))
        # vertical half: (-r cos, y, r sin) from the cut y = r cos to y = Lv
        yStart = r * c[None, :]
        y = yStart + np.linspace(0.0, 1.0, nV + 1)[:, None] * (g.Lv - yStart)
        pts = np.stack([np.broadcast_to(-r * c, y.shape), y,
                        np.broadcast_to(r * s, y.shape)], axis=-1)
        zero = np.zeros(nV + 1)
        centres = np.stack([zero, y.mean(axis=1), zero], axis=-1)
        parts.append(_gridTriangles(pts, centres))
        return np.concatenate(parts)
    # horizontal pipe: x from -Lh to 0 (graded to the bend's facets next to it)
    nBend = int(math.ceil(90.0 / step))
    bendFacet = 0.5 * math.pi * R / nBend
    axialFacet = g.Lh / nH
    x = -_gradedDistances(g.Lh, min(bendFacet, axialFacet), axialFacet)[::-1]
    pts = np.stack([np.repeat(x[:, None], nAround, 1), np.tile(r * c, (len(x), 1)),
                    np.tile(r * s, (len(x), 1))], axis=-1)
    centres = np.stack([x, 0 * x, 0 * x], axis=-1)
    parts.append(_gridTriangles(pts, centres))
    # torus section: centre line (R sin t, R - R cos t, 0), inward normal (-sin t, cos t, 0)
    t = 0.5 * math.pi * np.arange(nBend + 1) / nBend
    centre = np.stack([R * np.sin(t), R - R * np.cos(t), 0 * t], axis=-1)
    inward = np.stack([-np.sin(t), np.cos(t), 0 * t], axis=-1)
    ez = np.array([0.0, 0.0, 1.0])
    pts = centre[:, None, :] + r * (c[None, :, None] * inward[:, None, :]
                                    + s[None, :, None] * ez[None, None, :])
    parts.append(_gridTriangles(pts, centre))
    # vertical pipe: y from R to R + Lv, at x = R + r (-cos) (continuing the
    # torus exit's orientation: inward (-1, 0, 0))
    y = R + _gradedDistances(g.Lv, min(bendFacet, g.Lv / nV), g.Lv / nV)
    pts = np.stack([np.tile(R - r * c, (len(y), 1)), np.repeat(y[:, None], nAround, 1),
                    np.tile(r * s, (len(y), 1))], axis=-1)
    centres = np.stack([R + 0 * y, y, 0 * y], axis=-1)
    parts.append(_gridTriangles(pts, centres))
    return np.concatenate(parts)


def writeBinaryStl(path, triangles, name="pipeWall"):
    """Binary STL of (N, 3, 3) triangles (normals from the vertex order)."""
    tri = np.asarray(triangles, dtype=np.float64)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(normal, axis=1)
    normal /= np.where(length > 0.0, length, 1.0)[:, None]
    record = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    record["n"] = normal
    record["v"] = tri
    with open(path, "wb") as f:
        header = ("pneuBend %s" % name).encode()[:80]
        f.write(header + b" " * (80 - len(header)))
        f.write(struct.pack("<I", len(tri)))
        f.write(record.tobytes())
