#!/bin/bash
# The collision-analysis function objects on a reduced flocculation case
# (250 particles per drop, the first 0.5 ms): the outcome summary has every
# entry and foamDictionary reads it, the drops are one attached body without
# penetration (flocculation) at that time, and the histories are written.
. "$(dirname "$0")/common.sh"

tutorial="$testsDir/../tutorials/sphDropletFoam/flocculation"
dir=$(newCase outcomeFlocculation "$tutorial") || exit 1
foamDictionary "$dir/constant/dropletProperties" -entry particlesPerDrop -set 250 > /dev/null
foamDictionary "$dir/system/controlDict" -entry endTime -set 5e-04 > /dev/null
foamDictionary "$dir/system/controlDict" -entry writeInterval -set 2.5e-04 > /dev/null
for fo in collisionOutcome laplacePressure dropShape regionVelocity
do
    foamDictionary "$dir/system/controlDict" -entry functions/$fo/executeInterval -set 50 > /dev/null
done
runSolver "$dir"

o="$dir/postProcessing/collisionOutcome/0/outcome"
[ -f "$o" ] || fail "no outcome summary"
for e in regime nDrops nSatellites weberNumber reynoldsNumber ohnesorgeNumber \
    impactParameter sizeRatio sigmaLaplace pCentre mixingIndex
do
    v=$(foamDictionary "$o" -entry $e -value 2>/dev/null) || fail "entry $e unreadable"
    echo "  $e = $v"
done
[ "$(foamDictionary "$o" -entry regime -value)" = flocculation ] || fail "regime"
[ "$(foamDictionary "$o" -entry nDrops -value)" = 1 ] || fail "nDrops"
[ "$(foamDictionary "$o" -entry impactParameter -value)" = 0 ] || fail "B"
[ "$(foamDictionary "$o" -entry sizeRatio -value)" = 1 ] || fail "size ratio"

for f in collisionOutcome/0/outcome.dat laplacePressure/0/laplacePressure.dat \
    dropShape/0/shape.dat regionVelocity/0/regionVelocity.dat
do
    n=$(grep -vc '^#' "$dir/postProcessing/$f")
    [ "$n" -ge 10 ] || fail "$f has $n rows"
done

# The drops stay one doublet, twice as long as wide (a > 1.6 c)
$PYTHON - "$dir/postProcessing/dropShape/0/shape.dat" <<'PYEOF' || fail "shape"
import sys, numpy as np
s = np.loadtxt(sys.argv[1])
a, c = s[-1, 1], s[-1, 3]
print("  final semi-axes a = %.3g m, c = %.3g m, mass fraction %.3f" % (a, c, s[-1, 7]))
assert a > 1.6*c and abs(s[-1, 7] - 1) < 1e-12
PYEOF
pass "collision analysis: flocculation, summary and histories"
