#!/bin/bash
# runMatrix --sph-settings: a file without SPH settings, or none, is refused
# before anything is written; the regimeMap's settings reach the generated
# SPH case of a quick SPH-only run, with the matrix's own particle count.
. "$(dirname "$0")/common.sh"

root="$runRoot/matrixSettings"
rm -rf "$root" && mkdir -p "$root"
cp -r "$testsDir/../tutorials/interFoam/crossCheckMatrix" "$root/" || fail "copy"
m="$root/crossCheckMatrix/runMatrix"
map="$testsDir/../tutorials/sphDropletFoam/regimeMap/collisionMapDict"

for bad in "$root/none" "$testsDir/../tutorials/sphDropletFoam/regimeMap/README.md"
do
    "$m" --sph-only --quick --sph-settings "$bad" headOnWe4.5 > "$root/log.bad" 2>&1 \
        && fail "runMatrix accepted --sph-settings $bad"
    [ -e "$root/crossCheckMatrix/runs/quick/headOnWe4.5" ] \
        && fail "runMatrix wrote a case with --sph-settings $bad"
done
"$m" --sph-only --quick --sph-settings > "$root/log.bad" 2>&1 \
    && fail "runMatrix accepted --sph-settings without a file"

(cd "$root" && "$m" --sph-only --quick --sph-settings "$map" headOnWe4.5) \
    > "$root/log.runMatrix" 2>&1 || { tail -20 "$root/log.runMatrix"; fail "runMatrix --sph-settings"; }
d="$root/crossCheckMatrix/runs/quick/headOnWe4.5"
props="$d/sph/constant/sphProperties"
[ "$(foamDictionary -entry surfaceTension/model -value "$props")" = pairwiseForce ] \
    || fail "the generated case's surface tension is not the map's pairwiseForce"
[ "$(foamDictionary -entry kernel -value "$props")" = wendlandC2 ] \
    || fail "the generated case's kernel is not the map's wendlandC2"
[ "$(foamDictionary -entry sph/particlesPerDrop -value "$d/collisionDict")" = 300 ] \
    || fail "the particle count is not the quick matrix's 300"
[ -f "$d/comparison/summary.json" ] || fail "no comparison of the run"
pass "runMatrix --sph-settings refuses bad files and gives the quick run the regimeMap's SPH settings"
