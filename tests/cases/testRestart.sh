#!/bin/bash
# startFrom latestTime continues exactly: a run interrupted at half time and
# continued equals an uninterrupted one, bit for bit.
. "$(dirname "$0")/common.sh"

full=$(newCase restartFull) || exit 1
runSolver "$full"

part=$(newCase restartPart) || exit 1
foamDictionary "$part/system/controlDict" -entry endTime -set 2e-07 > /dev/null
runSolver "$part" log.sphDropletFoam.1
[ -d "$part/2e-07/lagrangian/sphCloud" ] || fail "no cloud at 2e-07"
foamDictionary "$part/system/controlDict" -entry endTime -set 4e-07 > /dev/null
foamDictionary "$part/system/controlDict" -entry startFrom -set latestTime > /dev/null
runSolver "$part" log.sphDropletFoam.2
grep -q "Restart at step" "$part/log.sphDropletFoam.2" || fail "did not restart"

$PYTHON "$testsDir/cases/compareClouds.py" "$full/4e-07" "$part/4e-07" 0 \
    || fail "restarted run differs"
pass "restarted run equals the uninterrupted one"
