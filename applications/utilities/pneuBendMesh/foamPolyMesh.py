"""foamPolyMesh -- minimal reader of an ASCII OpenFOAM constant/polyMesh
(points, faces, boundary, cellZones), enough to check the pneuBend meshes."""

import os
import re

import numpy as np


def _body(path):
    with open(path) as f:
        text = f.read()
    m = re.search(r"FoamFile\s*\{(.*?)\}", text, re.S)
    if m:
        if re.search(r"format\s+binary", m.group(1)):
            raise RuntimeError("%s is binary: pneuBendMesh needs an ascii mesh "
                               "(writeFormat ascii, or foamFormatConvert)" % path)
        text = text[m.end():]
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return text


def readPoints(meshDir):
    t = _body(os.path.join(meshDir, "points"))
    a = np.array(t.replace("(", " ").replace(")", " ").split(), dtype=float)
    n = int(a[0])
    return a[1:1 + 3 * n].reshape(n, 3)


def readFaces(meshDir):
    t = _body(os.path.join(meshDir, "faces"))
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
    p = os.path.join(meshDir, "cellZones")
    if not os.path.exists(p):
        return {}
    t = _body(p)
    out = {}
    for m in re.finditer(r"(\w+)\s*\{\s*type\s+cellZone\s*;\s*cellLabels\s+"
                         r"List<label>\s*(\d+)", t):
        out[m.group(1)] = int(m.group(2))
    return out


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
    t = _body(os.path.join(meshDir, name))
    a = np.array(t.replace("(", " ").replace(")", " ").split(), dtype=np.int64)
    return a[1:1 + int(a[0])]


def readCellZones(meshDir):
    """{name: cell labels}"""
    p = os.path.join(meshDir, "cellZones")
    if not os.path.exists(p):
        return {}
    t = _body(p)
    out = {}
    for m in re.finditer(r"(\w+)\s*\{\s*type\s+cellZone\s*;\s*cellLabels\s+"
                         r"List<label>\s*(\d+)\s*\(([^()]*)\)", t):
        n = int(m.group(2))
        lab = np.array(m.group(3).split(), dtype=np.int64)
        if len(lab) != n:
            raise RuntimeError("cellZones: cannot parse zone %s" % m.group(1))
        out[m.group(1)] = lab
    return out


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
