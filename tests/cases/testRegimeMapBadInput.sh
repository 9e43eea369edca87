#!/bin/bash
# collisionMap bad input: each bad collisionMapDict (the regimeMap
# tutorial's with one entry changed) stops it before any run with a
# message naming the file and the entry, a non-zero exit, and the output
# folder left as it was.
. "$(dirname "$0")/common.sh"

good="$testsDir/../tutorials/sphDropletFoam/regimeMap/collisionMapDict"
root="$runRoot/regimeMapBadInput"
rm -rf "$root" && mkdir -p "$root/out"
echo "an earlier map" > "$root/out/map.md"
sum() { (cd "$root/out" && find . -type f | sort | xargs md5sum); }
before=$(sum)

nCases=0
nFailed=0
# bad <label> <expected words...> -- [-quick] <foamDictionary arguments>
# bad <label> <expected words...> -- sh <commands on the file $f>
bad()
{
    local label="$1"; shift
    local words=() opt=""
    while [ "$1" != "--" ]; do words+=("$1"); shift; done
    shift
    [ "$1" = -quick ] && { opt=-quick; shift; }
    nCases=$((nCases+1))
    local f="$root/$label.collisionMapDict" log="$root/log.$label" ok=true w
    cp "$good" "$f"
    if [ "$1" = sh ]
    then
        f="$f" sh -c "$2" > /dev/null 2>&1
    else
        foamDictionary "$f" "$@" > /dev/null 2>&1
    fi || { echo "  $label: $* failed"; nFailed=$((nFailed+1)); return; }
    # (a bad dictionary taken for a good one would start the full map)
    timeout 60 collisionMap $opt "$f" "$root/out" > "$log" 2>&1 \
        && { echo "  $label: exit code 0"; ok=false; }
    grep -q "$label.collisionMapDict" "$log" || { echo "  $label: the file is not named"; ok=false; }
    for w in "${words[@]}"
    do
        grep -q -- "$w" "$log" || { echo "  $label: '$w' is not in the message"; ok=false; }
    done
    grep -q "^== " "$log" && { echo "  $label: a point was run"; ok=false; }
    [ "$(sum)" = "$before" ] || { echo "  $label: the output folder changed"; ok=false; }
    if $ok
    then
        echo "  $label: rejected ($(head -1 "$log" | cut -c1-150))"
    else
        cat "$log"; nFailed=$((nFailed+1))
    fi
}

bad missingWeberNumbers "'weberNumbers' missing" -- -entry weberNumbers -remove
bad unknownMethod "'methods'" "unknown method 'lbm'" -- -entry methods -set "(sph lbm)"
bad vofOnly "'methods'" sph -- -entry methods -set "(vof)"
bad textWeber "'weberNumbers'" numbers -- -entry weberNumbers -set "(5 ten)"
bad scalarForList "'impactParameters'" list -- -entry impactParameters -set 0.5
bad emptyList "'weberNumbers'" non-empty -- -entry weberNumbers -set "()"
bad impactAboveRange impactParameter "B 1.5" -- -entry impactParameters -set "(0 1.5)"
bad badCollision rho "range" -- -entry collision/liquid/rho -set -1
bad misspeltInCollision particlesPerDrp -- -entry collision/sph/particlesPerDrp -set 300
bad missingCollision "'collision'" -- -entry collision -remove
bad pointRepeatsGrid "'points'" "We5_B0_D1" twice -- -entry points -set "((5 0))"
bad gridWithoutB "'impactParameters' missing" -- -entry impactParameters -remove
grid='for e in weberNumbers impactParameters; do foamDictionary "$f" -entry $e -remove; done'
bad badPoint "'points'" "(We B)" -- sh "$grid && foamDictionary \"\$f\" -entry points -set '((5 0) (10))'"
bad twicePoint "'points'" "We5_B0_D1" twice -- sh "$grid && foamDictionary \"\$f\" -entry points -set '((5 0) (10 0.5) (5 0 1))'"
bad missingQuick "'quick'" -quick -- -quick -entry quick -remove
bad badQuickEntry "'endTime'" "entries of 'quick'" -- -quick -entry quick/endTime -set "(1 2)"
# A missing dictionary
collisionMap "$root/none.collisionMapDict" "$root/out" > "$root/log.none" 2>&1 \
    && { echo "  none: exit code 0"; nFailed=$((nFailed+1)); }
grep -q "none.collisionMapDict" "$root/log.none" || { echo "  none: not named"; nFailed=$((nFailed+1)); }
nCases=$((nCases+1))

echo "$nCases bad collisionMapDicts"
[ "$nFailed" -eq 0 ] || fail "$nFailed of $nCases bad collisionMapDicts not handled"
pass "all $nCases bad collisionMapDicts rejected naming the file and the entry, nothing written"
