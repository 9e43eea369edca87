#!/bin/bash
# Runaway guard: a fixed time step far above the stable one stops within a
# few steps with a FatalError naming the time, the step, the quantity and the
# remedy, a non-zero exit and no non-finite value on disk; the last written
# time is intact and continues with a stable step. A run that loses most of
# its mass out of the mesh stops too (runawayGuard/maxMassLoss).
. "$(dirname "$0")/common.sh"

CD=system/controlDict
set_() { foamDictionary "$1" -entry "$2" -set "$3" > /dev/null || fail "set $2 in $1"; }

# noNonFinite <case>: every written value is finite; each VTK file belongs
# to a written (checked) time
noNonFinite()
{
    local dir="$1" t
    ! grep -r -l -i -w -E "nan|-?inf(inity)?" "$dir"/[0-9]* 2> /dev/null \
        || fail "non-finite values written in $dir"
    for f in "$dir"/VTK/sphCloud_*.vtp
    do
        t=$(basename "$f" .vtp); t=${t#sphCloud_}
        [ "$t" = 0 ] || [ -d "$dir/$t/lagrangian/sphCloud" ] \
            || fail "VTK file $f without a written time"
    done
}

# 1. deltaT about 200 times the stable step of the set-up, written every step
dir=$(newCase blowUp) || exit 1
set_ "$dir/$CD" adjustTimeStep no
set_ "$dir/$CD" deltaT 2e-7
set_ "$dir/$CD" endTime 2e-5
set_ "$dir/$CD" writeInterval 2e-7
(cd "$dir" && sphDropletFoam > log.sphDropletFoam 2>&1)
rc=$?
log="$dir/log.sphDropletFoam"
[ "$rc" -ne 0 ] || fail "the runaway ended with exit code 0"
grep -q "^End" "$log" && fail "the runaway ended with End"
msg=$(sed -n '/FOAM FATAL ERROR/,/FOAM exiting/p' "$log")
[ -n "$msg" ] || fail "no FatalError"
echo "$msg" | grep -q "Run stopped at time" || fail "the time is not named"
step=$(echo "$msg" | sed -n 's/.*Run stopped at time .* s, step \([0-9]*\):.*/\1/p')
[ -n "$step" ] || fail "the step is not named"
[ "$step" -le 10 ] || fail "stopped only at step $step"
echo "$msg" | grep -q -E "max \|u\|| max \|a\||density range|non-finite" \
    || fail "the quantity is not named"
for w in maxCo deltaT c0 controlDict
do
    echo "$msg" | grep -q "$w" || fail "the remedy does not name $w"
done
noNonFinite "$dir"
last=$(foamListTimes -case "$dir" -latestTime 2> /dev/null | tail -1)
[ -n "$last" ] || fail "no time written before the runaway"
echo "  stopped at step $step; last written time $last"

# The last written time continues with an adaptive step to the end
set_ "$dir/$CD" adjustTimeStep yes
set_ "$dir/$CD" deltaT 1e-10
set_ "$dir/$CD" endTime 4e-7
set_ "$dir/$CD" writeInterval 1e-7
set_ "$dir/$CD" startFrom latestTime
runSolver "$dir" log.continue
grep -q "Restart at step" "$dir/log.continue" || fail "no restart from $last"
noNonFinite "$dir"

# 2. Both drops fly out of the mesh at a steady, stable speed
dir=$(newCase massLoss) || exit 1
D=constant/dropletProperties
set_ "$dir/$D" drops/left/velocity "(200 0 0)"
set_ "$dir/$D" drops/right/velocity "(200 0 0)"
set_ "$dir/$CD" endTime 1e-6
(cd "$dir" && sphDropletFoam > log.sphDropletFoam 2>&1)
rc=$?
[ "$rc" -ne 0 ] || fail "the mass loss ended with exit code 0"
grep -q "maxMassLoss" "$dir/log.sphDropletFoam" || fail "maxMassLoss not named"
grep -q "has left the mesh" "$dir/log.sphDropletFoam" || fail "the loss is not named"
noNonFinite "$dir"

# The threshold is an entry: allowing the whole loss runs to the end
dir2=$(newCase massLossAllowed) || exit 1
cp "$dir/$D" "$dir2/$D"
cp "$dir/$CD" "$dir2/$CD"
foamDictionary "$dir2/constant/sphProperties" -entry runawayGuard \
    -set "{ maxMassLoss 1; }" > /dev/null || fail "set runawayGuard"
runSolver "$dir2"
grep -q "^End" "$dir2/log.sphDropletFoam" || fail "maxMassLoss 1 did not run to the end"

pass "runaways stop with the time, step, quantity and remedy; nothing non-finite written"
