"""Compare two ascii sphCloud time folders field by field:
   compareClouds.py <timeDirA> <timeDirB> <relTol>"""
import sys

import numpy as np

from sphFoam.fields import readList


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
