#!/bin/bash
# The outputs read back: the lagrangian cloud through ParaView's OpenFOAM
# reader (pvpython), the .vtp and .pvd through VTK readers; ascii and binary.
# The staged time folders keep controlDict's purgeWrite.
. "$(dirname "$0")/common.sh"

for fmt in ascii binary
do
    dir=$(newCase "outputs_$fmt") || exit 1
    foamDictionary "$dir/system/controlDict" -entry writeFormat -set "$fmt" \
        > /dev/null || fail "foamDictionary"
    runSolver "$dir"
    touch "$dir/case.foam"
    pvpython "$testsDir/cases/readOutputs.py" "$dir" 500 4 \
        || fail "reading the $fmt outputs back"
done

# purgeWrite 2 keeps the last two written times
dir=$(newCase outputs_purge) || exit 1
foamDictionary "$dir/system/controlDict" -entry purgeWrite -set 2 > /dev/null
runSolver "$dir"
times=$(foamListTimes -case "$dir" -withZero 2> /dev/null | tr '\n' ' ')
[ "$times" = "3e-07 4e-07 " ] || fail "purgeWrite 2 left the times: $times"

pass "outputs read back by ParaView and VTK; purgeWrite honoured"
