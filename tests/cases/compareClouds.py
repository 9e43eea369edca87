"""Compare two ascii sphCloud time folders field by field, particle by
particle (matched by origId, so that a reconstructed parallel cloud compares
with the serial one):
   compareClouds.py <timeDirA> <timeDirB> <relTol>
A time folder may be a pattern such as case/processor*/4e-07: the clouds of
the processors' folders together (at the solver's full precision, which
reconstructPar's writePrecision would round)."""
import glob
import os
import sys

import numpy as np

from sphFoam.fields import cloudField


a, b, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
def field(d, name):
    parts = [cloudField(os.path.dirname(p), name, os.path.basename(p))
             for p in sorted(glob.glob(d))]
    if not parts:
        sys.exit("compareClouds: no time folder %s" % d)
    return np.concatenate(parts)


# the particles in the order of their origId
oa, ob = (np.argsort(field(d, "origId"), kind="stable") for d in (a, b))
ok = True
for name in ["positions", "U", "rho", "e", "mass", "dropId", "origId"]:
    fa, fb = field(a, name), field(b, name)
    if fa.shape != fb.shape:
        print("%s: shapes %s and %s differ" % (name, fa.shape, fb.shape))
        ok = False
        continue
    fa, fb = fa[oa], fb[ob]
    scale = max(np.abs(fa).max(), 1e-300)
    diff = np.abs(fa - fb).max()/scale
    print("%-10s max relative difference %.3e" % (name, diff))
    ok = ok and diff <= tol
sys.exit(0 if ok else 1)
