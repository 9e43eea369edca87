#!/bin/bash
# A particle that leaves the mesh is reported and removed, never silently
# lost: the count and mass drop by what the log reports.
. "$(dirname "$0")/common.sh"

dir=$(newCase removal) || exit 1
# The left drop flies out through the x = -60 um face at 150 m/s
foamDictionary "$dir/constant/dropletProperties" -entry drops/left/centre \
    -set "(-40e-6 0 0)" > /dev/null
foamDictionary "$dir/constant/dropletProperties" -entry drops/left/velocity \
    -set "(-150 0 0)" > /dev/null
runSolver "$dir"

grep -q "Removed .* particles .* that left the mesh" "$dir/log.sphDropletFoam" \
    || fail "no removal reported"

$PYTHON - "$dir" <<'PYEOF' || fail "removal accounting"
import re, sys, numpy as np
d = sys.argv[1]
log = open(d + "/log.sphDropletFoam").read()
removed = sum(int(n) for n in re.findall(r"Removed (\d+) particles", log))
mRemoved = sum(float(m) for m in re.findall(r"Removed \d+ particles \(mass (\S+) kg\)", log))
c = np.loadtxt(d + "/postProcessing/conservation/0/conservation.dat")
n0, n1 = int(c[0, 5]), int(c[-1, 5])
m0, m1 = c[0, 1], c[-1, 1]
print("removed %d particles (%.4g kg); count %d -> %d; mass %.6g -> %.6g" %
      (removed, mRemoved, n0, n1, m0, m1))
assert removed > 0 and n0 - n1 == removed, "count mismatch"
assert abs((m0 - m1) - mRemoved) <= 1e-6*m0, "mass mismatch"
final = re.findall(r"Particles removed: (\d+)", log)
assert final and int(final[-1]) == removed, "final summary mismatch"
PYEOF
pass "particles leaving the mesh are reported and removed"
