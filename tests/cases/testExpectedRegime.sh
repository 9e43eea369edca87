#!/bin/bash
# For every point of the SPH-VOF cross-check matrix (runMatrix --list), the
# expected regime of Ashgriz & Poo as collisionCase writes it
# (collisionParameters), as the solver's collisionOutcome reports it from
# its own reading of the generated case, and as sphVofCompare prints it,
# is the same, and is the one the matrix was designed to span.
. "$(dirname "$0")/common.sh"

tut="$testsDir/../tutorials/interFoam"
root="$runRoot/expectedRegime"
rm -rf "$root" && mkdir -p "$root"

# The regimes the matrix spans: Weber numbers on either side of the
# reflexive (B = 0) and the stretching boundary (B = 0.5)
declare -A designed=(
    [headOnWe4.5]=coalescence [headOnWe10]=coalescence
    [headOnWe30]=reflexiveSeparation [headOnWe60]=reflexiveSeparation
    [offCentreWe10]=coalescence [offCentreWe60]=stretchingSeparation
)

n=0
while read -r name base We endTime domain
do
    d="$root/$name"
    mkdir -p "$d"
    cp "$tut/$base/collisionDict" "$d/collisionDict.in"
    foamDictionary "$d/collisionDict.in" -entry weberNumber -set "$We" > /dev/null
    # A few hundred steps: enough for collisionOutcome to write its summary
    foamDictionary "$d/collisionDict.in" -entry sph/particlesPerDrop -set 100 > /dev/null
    foamDictionary "$d/collisionDict.in" -entry endTime -set 2e-6 > /dev/null
    foamDictionary "$d/collisionDict.in" -entry writeInterval -set 2e-6 > /dev/null
    collisionCase -sph-only "$d/collisionDict.in" "$d" > "$d/log.collisionCase" 2>&1 \
        || { cat "$d/log.collisionCase"; fail "$name: collisionCase"; }
    "$d/sph/Allrun" || fail "$name: the SPH run"
    sphVofCompare "$d" > "$d/log.sphVofCompare" 2>&1 \
        || { cat "$d/log.sphVofCompare"; fail "$name: sphVofCompare"; }

    fromCase=$(foamDictionary -entry expectedRegime -value "$d/collisionParameters")
    fromSolver=$(foamDictionary -entry expectedRegime -value \
        "$d/sph/postProcessing/collisionOutcome/0/outcome")
    fromCompare=$($PYTHON -c "import json, sys; print(json.load(open(sys.argv[1]))['expected'])" \
        "$d/comparison/summary.json")
    echo "  $name (We $We): collisionCase $fromCase, collisionOutcome $fromSolver," \
        "sphVofCompare $fromCompare"
    [ "$fromCase" = "${designed[$name]}" ] \
        || fail "$name: collisionCase expects $fromCase, the matrix ${designed[$name]}"
    [ "$fromSolver" = "$fromCase" ] && [ "$fromCompare" = "$fromCase" ] \
        || fail "$name: the expected regimes differ"
    grep -q "expected \*\*$fromCase\*\*" "$d/comparison/comparison.md" \
        || fail "$name: comparison.md does not state the expected regime"
    n=$((n+1))
done < <(bash "$tut/crossCheckMatrix/runMatrix" --list)

[ "$n" -eq "${#designed[@]}" ] || fail "$n matrix points, expected ${#designed[@]}"
pass "the same expected regime from collisionCase, collisionOutcome and sphVofCompare at all $n matrix points"
