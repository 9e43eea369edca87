#!/bin/bash
# colourVariation's forces split by kind (sphModelFields' colourForce,
# colourPressureForce, pressureForce; validation/staticDrop/checkForceSplit)
# on a lattice ball of R/dx 6 after two steps: the grid's force and the SPH
# gradient of P each sum to zero over the cloud (to 1e-9 of the sum of their
# magnitudes), and together they pull the outer shell inwards.
. "$(dirname "$0")/common.sh"
template="$testsDir/../tutorials/sphDropletFoam/validation/staticDrop"
dir=$(newCase forceSplit "$template")
p="$dir/constant/sphProperties"
foamDictionary "$dir/constant/dropletProperties" -entry spacing -set 8.333333333e-05 > /dev/null
foamDictionary "$p" -entry kernel -set wendlandC2 > /dev/null
foamDictionary "$p" -entry hByDx -set 2 > /dev/null
foamDictionary "$p" -entry surfaceTension -set "{ model colourVariation; sigma 0.0728; }" > /dev/null
foamDictionary "$p" -entry particleShifting -remove > /dev/null
for e in endTime writeInterval
do
    foamDictionary "$dir/system/controlDict" -entry $e -set 2e-06 > /dev/null
done
runSolver "$dir"
"$testsDir/../tutorials/sphDropletFoam/validation/staticDrop/checkForceSplit" "$dir" \
    > "$dir/log.checkForceSplit" 2>&1 || { cat "$dir/log.checkForceSplit"; fail "checkForceSplit"; }
cat "$dir/log.checkForceSplit"
$PYTHON - "$dir/log.checkForceSplit" <<'PYEOF' || fail "net forces or the outer shell's pull"
import re, sys
text = open(sys.argv[1]).read()
nets = [float(v) for v in re.findall(r"^net .* over the cloud: (\S+) of", text, re.M)]
outer = [l.split() for l in text.splitlines() if re.match(r"\s+0\.90-\s", l)]
ok = len(nets) == 2 and max(nets) < 1e-9 and len(outer) == 1 and float(outer[0][4]) < 0
print("net forces %s, the outer shell's grid + P %s sigma dx" % (nets, outer[0][4] if outer else None))
sys.exit(0 if ok else 1)
PYEOF
pass "the grid's force and the SPH gradient of P each conserve momentum (net < 1e-9), and pull the surface inwards"
