"""Compare two ascii sphCloud time folders field by field:
   compareClouds.py <timeDirA> <timeDirB> <relTol>"""
import sys
import numpy as np


def readList(path):
    """Entries of an OpenFOAM ascii list file (scalars, labels, vectors or
    positions records), as a 2D array."""
    with open(path) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    lines = [l.strip() for l in body.splitlines()]
    lines = [l for l in lines if l and not l.startswith("//")]
    if "{" in lines[0]:
        # uniform list: N{value}
        n, v = lines[0].rstrip(";").split("{")
        return np.full((int(n), 1), float(v.rstrip("}")))
    n = int(lines[0])
    assert lines[1] == "(", path
    rows = []
    for l in lines[2:2 + n]:
        rows.append([float(v) for v in l.replace("(", " ").replace(")", " ").split()])
    return np.array(rows)


a, b, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
ok = True
for name in ["positions", "U", "rho", "e", "mass", "dropId", "origId"]:
    fa = readList("%s/lagrangian/sphCloud/%s" % (a, name))
    fb = readList("%s/lagrangian/sphCloud/%s" % (b, name))
    if fa.shape != fb.shape:
        print("%s: shapes %s and %s differ" % (name, fa.shape, fb.shape))
        ok = False
        continue
    if name == "positions":
        fa, fb = fa[:, :3], fb[:, :3]
    scale = max(np.abs(fa).max(), 1e-300)
    diff = np.abs(fa - fb).max()/scale
    print("%-10s max relative difference %.3e" % (name, diff))
    ok = ok and diff <= tol
sys.exit(0 if ok else 1)
