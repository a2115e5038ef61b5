"""foamPolyMesh -- minimal reader of an ASCII OpenFOAM constant/polyMesh
(points, faces, boundary, cellZones), enough to check the pneuBend meshes."""

import os
import re

import numpy as np


class _Raw(object):
    """An OpenFOAM file as bytes: header fields and a cursor over the data
    that follow it (ascii or binary lists)."""

    def __init__(self, path):
        with open(path, "rb") as f:
            self.data = f.read()
        self.path = path
        m = re.search(rb"FoamFile\s*\{(.*?)\}", self.data, re.S)
        self.header = {}
        self.pos = 0
        if m:
            for k, v in re.findall(rb"(\w+)\s+([^;]+);", m.group(1)):
                self.header[k.decode()] = v.decode().strip().strip('"')
            self.pos = m.end()
        self.binary = self.header.get("format", "ascii") == "binary"
        arch = self.header.get("arch", "label=32;scalar=64")
        self.label = np.int64 if "label=64" in arch else np.int32
        self.scalar = np.float32 if "scalar=32" in arch else np.float64

    def _skip(self):
        d = self.data
        while True:
            m = re.compile(rb"\s*(//[^\n]*\n|/\*.*?\*/)?", re.S).match(d, self.pos)
            if m.end() == self.pos:
                return
            self.pos = m.end()

    def seek(self, pattern):
        m = re.compile(pattern, re.S).search(self.data, self.pos)
        if not m:
            return None
        self.pos = m.end()
        return m

    def list(self, dtype, width=1):
        """Read 'N ( ... )' (ascii or binary) at the cursor."""
        self._skip()
        m = re.compile(rb"(\d+)\s*([({])").match(self.data, self.pos)
        if not m:
            raise RuntimeError("%s: cannot read list at byte %d" % (self.path, self.pos))
        n = int(m.group(1))
        self.pos = m.end()
        np_t = self.label if dtype == "label" else self.scalar
        if m.group(2) == b"{":                  # uniform list N{value}
            e = self.data.index(b"}", self.pos)
            v = np.array(self.data[self.pos:e].replace(b"(", b" ")
                         .replace(b")", b" ").split(), dtype=np_t)
            self.pos = e + 1
            return np.tile(v, (n, 1)) if width > 1 else np.full(n, v[0])
        if self.binary:
            nbytes = n * width * np.dtype(np_t).itemsize
            a = np.frombuffer(self.data[self.pos:self.pos + nbytes], dtype=np_t)
            self.pos += nbytes
            self.pos = self.data.index(b")", self.pos) + 1
        else:
            if width == 1:
                e = self.data.index(b")", self.pos)
                a = np.array(self.data[self.pos:e].split(), dtype=np_t)
            else:                               # ( (x y z) ... )
                e = self.pos
                for _ in range(n):
                    e = self.data.index(b")", e) + 1
                e = self.data.index(b")", e)
                a = np.array(self.data[self.pos:e].replace(b"(", b" ")
                             .replace(b")", b" ").split(), dtype=np_t)
            self.pos = e + 1
        return a.reshape(n, width) if width > 1 else a


def _body(path):
    raw = _Raw(path)
    text = raw.data[raw.pos:].decode(errors="replace")
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return text


def readPoints(meshDir):
    return _Raw(os.path.join(meshDir, "points")).list("scalar", 3).astype(float)


def readFaces(meshDir):
    raw = _Raw(os.path.join(meshDir, "faces"))
    if raw.header.get("class") == "faceCompactList":
        offs = raw.list("label").astype(np.int64)
        lab = raw.list("label").astype(np.int64)
        return [lab[offs[i]:offs[i + 1]] for i in range(len(offs) - 1)]
    if raw.binary:
        raise RuntimeError("%s: binary faceList not supported" % raw.path)
    t = _body(raw.path)
    a = np.array(t.replace("(", " ").replace(")", " ").split(), dtype=np.int64)
    n = int(a[0])
    faces = []
    i = 1
    for _ in range(n):
        k = int(a[i])
        faces.append(a[i + 1:i + 1 + k])
        i += 1 + k
    return faces


def readBoundary(meshDir):
    t = _body(os.path.join(meshDir, "boundary"))
    out = {}
    for m in re.finditer(r"(\w+)\s*\{([^{}]*)\}", t):
        ent = dict(re.findall(r"(\w+)\s+([^;\s]+)\s*;", m.group(2)))
        out[m.group(1)] = dict(type=ent.get("type"),
                               nFaces=int(ent.get("nFaces", 0)),
                               startFace=int(ent.get("startFace", 0)))
    return out


def readCellZoneSizes(meshDir):
    return {k: len(v) for k, v in readCellZones(meshDir).items()}


def patchPoints(meshDir, patch, points=None, faces=None, boundary=None):
    if points is None:
        points = readPoints(meshDir)
    if faces is None:
        faces = readFaces(meshDir)
    if boundary is None:
        boundary = readBoundary(meshDir)
    b = boundary[patch]
    ids = np.unique(np.concatenate(
        faces[b["startFace"]:b["startFace"] + b["nFaces"]]))
    return points[ids]


def readLabelList(meshDir, name):
    return _Raw(os.path.join(meshDir, name)).list("label").astype(np.int64)


def readCellZones(meshDir):
    """{name: cell labels}"""
    p = os.path.join(meshDir, "cellZones")
    if not os.path.exists(p):
        return {}
    raw = _Raw(p)
    out = {}
    while True:
        m = raw.seek(rb"(\w+)\s*\{\s*type\s+cellZone\s*;\s*cellLabels\s+List<label>")
        if not m:
            return out
        out[m.group(1).decode()] = raw.list("label").astype(np.int64)


def cellCentres(meshDir, points=None, faces=None):
    """Approximate cell centres: mean of the cell's face centres."""
    if points is None:
        points = readPoints(meshDir)
    if faces is None:
        faces = readFaces(meshDir)
    own = readLabelList(meshDir, "owner")
    nei = readLabelList(meshDir, "neighbour")
    nCells = int(max(own.max(), nei.max() if len(nei) else 0)) + 1
    fc = np.array([points[f].mean(axis=0) for f in faces])
    s = np.zeros((nCells, 3))
    cnt = np.zeros(nCells)
    np.add.at(s, own, fc[:len(own)])
    np.add.at(cnt, own, 1)
    np.add.at(s, nei, fc[:len(nei)])
    np.add.at(cnt, nei, 1)
    return s / cnt[:, None]
