#!/bin/bash
# startFrom latestTime continues exactly: a run interrupted at half time and
# continued equals an uninterrupted one, bit for bit.
#   testRestart.sh            the small collision (MLS, artificial viscosity)
#   testRestart.sh <variant>  the same with one model switched, run for a
#                             few dozen steps: surfaceTension.{none,csf,
#                             csfCurrentNormals,pairwiseForce,areaEnergy,
#                             colourVariation}, viscosity.{artificial,morris,
#                             monaghanCleary}, densityReinitialisation.{none,
#                             summation,shepard,MLS}, particleShifting,
#                             particleShiftingPairwise
. "$(dirname "$0")/common.sh"

variant="${1:-default}"
S=constant/sphProperties
CD=system/controlDict

# setUp <case>: the variant's entries; a short run unless the default
setUp()
{
    local dir="$1" model="${variant#*.}"
    local set=(foamDictionary "$dir/$S" -entry)
    case "$variant" in
        default) return 0 ;;
        surfaceTension.none|surfaceTension.csf|surfaceTension.pairwiseForce|surfaceTension.areaEnergy|surfaceTension.colourVariation)
            "${set[@]}" surfaceTension -set "{ model $model; sigma 0.0728; }" ;;
        surfaceTension.csfCurrentNormals)
            "${set[@]}" surfaceTension -set "{ model csf; sigma 0.0728; laggedNormals false; }" ;;
        viscosity.artificial)
            foamDictionary "$dir/$S" -entry artificialViscosity -remove > /dev/null
            "${set[@]}" viscosity -set "{ model artificial; alpha 0.1; beta 0.2; }" ;;
        viscosity.morris|viscosity.monaghanCleary)
            "${set[@]}" viscosity -set "{ model $model; mu 0.01; }" ;;
        densityReinitialisation.*)
            "${set[@]}" densityReinitialisation -set "{ model $model; interval 7; }" ;;
        particleShifting)
            "${set[@]}" particleShifting -set "{ coefficient 0.5; }" ;;
        particleShiftingPairwise)
            # The shift sums its own colour, which the restart reads back
            "${set[@]}" particleShifting -set "{ coefficient 0.5; }" &&
            "${set[@]}" surfaceTension -set "{ model pairwiseForce; sigma 0.0728; }" ;;
        *) fail "unknown variant $variant" ;;
    esac > /dev/null || fail "$variant: set up $dir"
    # A few dozen steps, interrupted half-way
    foamDictionary "$dir/$CD" -entry writeInterval -set 2e-08 > /dev/null
    foamDictionary "$dir/$CD" -entry endTime -set 4e-08 > /dev/null
}

endTime=4e-07; halfTime=2e-07
[ "$variant" = default ] || { endTime=4e-08; halfTime=2e-08; }

full=$(newCase "restartFull_$variant") || exit 1
setUp "$full"
runSolver "$full"

part=$(newCase "restartPart_$variant") || exit 1
setUp "$part"
foamDictionary "$part/$CD" -entry endTime -set $halfTime > /dev/null
runSolver "$part" log.sphDropletFoam.1
[ -d "$part/$halfTime/lagrangian/sphCloud" ] || fail "no cloud at $halfTime"
foamDictionary "$part/$CD" -entry endTime -set $endTime > /dev/null
foamDictionary "$part/$CD" -entry startFrom -set latestTime > /dev/null
runSolver "$part" log.sphDropletFoam.2
grep -q "Restart at step" "$part/log.sphDropletFoam.2" || fail "did not restart"
steps=$(sed -n 's/^Restart at step \([0-9]*\).*/\1/p' "$part/log.sphDropletFoam.2")

sameCloud "$full/$endTime" "$part/$endTime" \
    || fail "$variant: the restarted run differs"
pass "$variant: the run restarted at step $steps equals the uninterrupted one"
