#!/bin/bash
# collisionCase bad input, through the collisionCase command on PATH
# (whichever implementation is installed): each bad collisionDict stops it
# with a message naming the file and the entry, a non-zero exit, and no
# output folder written.
. "$(dirname "$0")/common.sh"

command -v collisionCase > /dev/null || fail "collisionCase is not on PATH"
good="$testsDir/../tutorials/interFoam/headOnCollision/collisionDict"
root="$runRoot/collisionCaseBadInput"
rm -rf "$root" && mkdir -p "$root"

nCases=0
nFailed=0
# bad <label> <expected words...> -- <foamDictionary arguments>
# bad <label> <expected words...> -- sh <command on the file $f>
bad()
{
    local label="$1"; shift
    local words=()
    while [ "$1" != "--" ]; do words+=("$1"); shift; done
    shift
    nCases=$((nCases+1))
    local f="$root/$label.collisionDict" out="$root/out_$label"
    cp "$good" "$f"
    if [ "$1" = sh ]
    then
        f="$f" sh -c "$2" > /dev/null 2>&1 \
            || { echo "  $label: $2 failed"; nFailed=$((nFailed+1)); return; }
    else
        foamDictionary "$f" "$@" > /dev/null 2>&1 \
            || { echo "  $label: foamDictionary $* failed"; nFailed=$((nFailed+1)); return; }
    fi

    collisionCase "$f" "$out" > "$root/log.$label" 2>&1
    local rc=$? ok=true
    [ "$rc" -ne 0 ] || { echo "  $label: exit code 0"; ok=false; }
    grep -q "$label.collisionDict" "$root/log.$label" \
        || { echo "  $label: the file is not named"; ok=false; }
    for w in "${words[@]}"
    do
        grep -q -- "$w" "$root/log.$label" \
            || { echo "  $label: '$w' is not in the message"; ok=false; }
    done
    [ -e "$out" ] && { echo "  $label: $out was written"; ok=false; }
    if $ok
    then
        echo "  $label: rejected ($(tail -1 "$root/log.$label" | cut -c1-150))"
    else
        tail -5 "$root/log.$label"
        nFailed=$((nFailed+1))
    fi
}

bad missingDiameter diameter -- -entry diameter -remove
bad missingLiquid liquid -- -entry liquid -remove
bad nonNumericDiameter diameter -- -entry diameter -set large
bad nanDiameter diameter -- -entry diameter -set nan
bad infWeber weberNumber -- -entry weberNumber -set inf
bad nanSigma sigma -- -entry liquid/sigma -set nan
bad zeroDiameter diameter -- -entry diameter -set 0
bad negativeDiameter diameter -- -entry diameter -set -300e-6
bad zeroRho rho -- -entry liquid/rho -set 0
bad negativeWeber weberNumber -- -entry weberNumber -set -30
bad negativeEndTime endTime -- -entry endTime -set -1e-3
bad zeroWriteInterval writeInterval -- -entry writeInterval -set 0
bad zeroParticles particlesPerDrop -- -entry sph/particlesPerDrop -set 0
bad zeroCells cellsPerRadius -- -entry vof/cellsPerRadius -set 0
bad hugeParticles particlesPerDrop -- -entry sph/particlesPerDrop -set 1e13
bad impactAboveOne impactParameter -- -entry impactParameter -set 1.5
bad negativeGap initialGap -- -entry initialGap -set -0.1
bad vectorForScalar diameter -- -entry diameter -set "(1 2 3)"
bad scalarForDictionary liquid -- -entry liquid -set 1
bad unknownLiquidKey liquid viscosity -- -entry liquid/viscosity -set 1e-3
bad unknownGasKey gas rho -- -entry gas/rho -set 1
bad unknownVofKey vof cellsPerDiameter -- -entry vof/cellsPerDiameter -set 30
bad unknownSphKey sph particlesPerRadius -- -entry sph/particlesPerRadius -set 10
bad truncated collisionDict -- sh 'head -c $(($(wc -c < "$f")*2/3)) "$f" > "$f.x" && mv "$f.x" "$f"'
bad endBeforeWrite endTime writeInterval -- -entry writeInterval -set 1
bad sphDomainTooSmall domain "cannot hold" -- -entry sph/domain -set "(6 3.5 3.5)"
bad sphDomainScalar domain -- -entry sph/domain -set 6
bad unknownSphProperty kernal "known entries" -- -entry sph/properties -add "{ kernal wendlandC2; }"
bad sphPropertyFromLiquid viscosity/mu "give it there" -- -entry sph/properties -add "{ viscosity { mu 2e-3; } }"
bad sphPropertiesScalar properties -- -entry sph/properties -add 1

echo "$nCases bad collisionDicts"
[ "$nFailed" -eq 0 ] || fail "$nFailed of $nCases bad collisionDicts not handled"
pass "all $nCases bad collisionDicts rejected, nothing written"
