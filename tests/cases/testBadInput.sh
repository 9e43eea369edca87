#!/bin/bash
# Bad input: a FatalIOError naming the file and the entry, a non-zero exit,
# and no existing result overwritten or deleted.
. "$(dirname "$0")/common.sh"

base=$(newCase badInputBase) || exit 1
foamDictionary "$base/system/controlDict" -entry endTime -set 1e-07 > /dev/null
runSolver "$base"
[ -d "$base/1e-07" ] || fail "no result to protect"

checksum() { (cd "$1" && find 1e-07 VTK postProcessing -type f | sort | xargs md5sum); }

nFailed=0
# badCase <label> <file> <expected words...> -- <foamDictionary arguments>
badCase()
{
    local label="$1" file="$2"; shift 2
    local words=()
    while [ "$1" != "--" ]; do words+=("$1"); shift; done
    shift

    local dir="$runRoot/bad_$label"
    rm -rf "$dir" && cp -r "$base" "$dir"
    local before
    before=$(checksum "$dir")

    foamDictionary "$dir/$file" "$@" > /dev/null 2>&1 \
        || { echo "  $label: foamDictionary $* failed"; nFailed=$((nFailed+1)); return; }

    (cd "$dir" && sphDropletFoam > log.bad 2>&1)
    local rc=$?
    local ok=true
    [ "$rc" -ne 0 ] || { echo "  $label: exit code 0"; ok=false; }
    grep -q "FOAM FATAL IO ERROR" "$dir/log.bad" \
        || { echo "  $label: no FatalIOError"; ok=false; }
    grep -q "$(basename "$file")" "$dir/log.bad" \
        || { echo "  $label: the file $(basename "$file") is not named"; ok=false; }
    for w in "${words[@]}"
    do
        grep -q -- "$w" "$dir/log.bad" \
            || { echo "  $label: '$w' is not in the message"; ok=false; }
    done
    [ "$(checksum "$dir")" = "$before" ] \
        || { echo "  $label: existing results changed"; ok=false; }

    if $ok
    then
        echo "  $label: rejected ($(grep -m1 -A3 'FOAM FATAL IO ERROR' "$dir/log.bad" | tail -2 | tr -s ' \n' ' '))"
    else
        sed -n '/FOAM FATAL/,$p' "$dir/log.bad" | head -15
        nFailed=$((nFailed+1))
    fi
}

D=constant/dropletProperties
S=constant/sphProperties

badCase missingEntry $D velocity -- -entry drops/left/velocity -remove
badCase misspeltEntry $S hbyDx -- -entry hbyDx -set 1.3
badCase misspeltDropEntry $D diamter -- -entry drops/left/diamter -set 30e-6
badCase negativeDiameter $D diameter positive -- -entry drops/left/diameter -set -30e-6
badCase zeroDiameter $D diameter positive -- -entry drops/left/diameter -set 0
badCase overlappingDrops $D overlap centre -- -entry drops/right/centre -set "(10e-6 0 0)"
badCase zeroParticles $D particlesPerDrop "zero particles" -- -entry particlesPerDrop -set 0
badCase dropOutsideMesh $D "outside the mesh" centre -- -entry drops/left/centre -set "(-55e-6 0 0)"
badCase unknownKernel $S quintic cubicBSpline wendlandC2 -- -entry kernel -set quintic
badCase unknownEOS $S stiffGas MieGruneisen Tait -- -entry equationOfState/model -set stiffGas
badCase unknownReinit $S kriging MLS -- -entry densityReinitialisation/model -set kriging
badCase outOfRange $S epsilon -- -entry XSPH/epsilon -set 3

[ "$nFailed" -eq 0 ] || fail "$nFailed bad inputs not handled"
pass "every bad input rejected, existing results kept"
