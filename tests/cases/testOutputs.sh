#!/bin/bash
# The outputs read back: the lagrangian cloud through ParaView's OpenFOAM
# reader (pvpython), the .vtp and .pvd through VTK readers; ascii and binary.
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
pass "outputs read back by ParaView and VTK"
