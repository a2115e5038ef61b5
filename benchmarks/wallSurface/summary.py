"""Summary of benchmarks/wallSurface/run: per surface and bend half, the mean over the
seeds and the seed spread (standard deviation of the mean, s/sqrt(n)) of each quantity,
and each surface's difference from the exact pipe in units of the combined spread."""
import glob
import math
import os
import sys

folder = sys.argv[1]
names = ["pwOnsets/s", "ppOnsets/s", "meanPwContacts", "meanPpContacts", "meanPwFn[N]", "meanPpFn[N]"]
data = {}
lost = {}
for path in sorted(glob.glob(os.path.join(folder, "*.dat"))):
    surface, seed = os.path.basename(path).rsplit(".", 2)[:2]
    for line in open(path):
        if line.startswith("# wall"):
            lost[surface] = lost.get(surface, 0) + int(line.split("lost")[1])
        if line.startswith("#") or not line.strip():
            continue
        words = line.split()
        data.setdefault((surface, words[0]), []).append([float(w) for w in words[1:]])


def stats(values):
    n = len(values)
    mean = [sum(v[k] for v in values) / n for k in range(len(names))]
    if n < 2:
        return mean, [float("nan")] * len(names)
    spread = [math.sqrt(sum((v[k] - mean[k]) ** 2 for v in values) / (n - 1) / n) for k in range(len(names))]
    return mean, spread


order = ["exact", "stl1", "stl05", "stl2s", "stl1s", "stl05s", "mesh1", "mesh2"]
surfaces = [s for s in order if any(k[0] == s for k in data)]
for half in ("lower", "upper"):
    print("\nbend half %s: mean +- seed spread of the mean (difference from exact / combined spread)" % half)
    print("%-7s" % "surface" + "".join("%26s" % n for n in names))
    reference = stats(data[("exact", half)]) if ("exact", half) in data else None
    for s in surfaces:
        mean, spread = stats(data[(s, half)])
        cells = []
        for k in range(len(names)):
            z = ""
            if reference and s != "exact":
                combined = math.hypot(spread[k], reference[1][k])
                z = " (%+.1f)" % ((mean[k] - reference[0][k]) / combined) if combined > 0 else ""
            cells.append("%12.4g +- %-7.2g%s" % (mean[k], spread[k], z))
        print("%-7s" % s + "".join("%26s" % c for c in cells))
print("\nlost particles: " + ", ".join("%s %d" % (s, lost.get(s, 0)) for s in surfaces))
