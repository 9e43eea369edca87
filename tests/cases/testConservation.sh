#!/bin/bash
# Reduced tutorial: mass exact, linear momentum conserved to 1e-10 relative,
# particle count unchanged, total energy drift small.
. "$(dirname "$0")/common.sh"

dir=$(newCase conservation) || exit 1
runSolver "$dir"

$PYTHON - "$dir" <<'PYEOF' || fail "conservation"
import sys, numpy as np
d = sys.argv[1]
c = np.loadtxt(d + "/postProcessing/conservation/0/conservation.dat")
e = np.loadtxt(d + "/postProcessing/energy/0/energy.dat")
assert len(c) > 10, "too few history rows: %d" % len(c)
mass, mom, n = c[:, 1], c[:, 2:5], c[:, 5]
# Reference momentum scale: sum m |v| = M * 1 m/s at the start
scale = mass[0]*1.0
dmom = np.abs(mom - mom[0]).max()/scale
print("rows %d, mass %.17g .. %.17g, max |dP|/(M V) = %.3e, n %d .. %d"
      % (len(c), mass.min(), mass.max(), dmom, n.min(), n.max()))
assert np.all(mass == mass[0]), "mass changed"
assert np.all(n == n[0]) and n[0] == 500, "particle count changed"
assert dmom < 1e-10, "momentum not conserved: %g" % dmom
drift = abs(e[-1, 3] - e[0, 3])/e[0, 3]
print("total energy drift %.3e; kinetic %.4g -> %.4g J" % (drift, e[0, 1], e[-1, 1]))
assert drift < 1e-3, "energy drift %g" % drift
assert e[-1, 1] < e[0, 1], "the drops should have started to collide"
PYEOF
pass "mass, momentum, particle count and energy conserved"
