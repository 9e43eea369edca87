#!/bin/bash
# Bad input: a FatalIOError naming the file and the entry, a non-zero exit,
# and nothing written: no existing result overwritten or deleted, no new
# file in the case. Each case below is one bad input.
. "$(dirname "$0")/common.sh"

base=$(newCase badInputBase) || exit 1
foamDictionary "$base/system/controlDict" -entry endTime -set 1e-07 > /dev/null
runSolver "$base"
[ -d "$base/1e-07" ] || fail "no result to protect"

# Every file of the results, and the names at the top of the case (hidden
# ones too), with their contents
checksum()
{
    (cd "$1" && ls -a && find 1e-07 VTK postProcessing -type f | sort | xargs md5sum)
}

nCases=0
nFailed=0
# badCase <label> <file> <expected words...> -- <foamDictionary arguments>
# badCase <label> <file> <expected words...> -- sh <command run in the case>
badCase()
{
    local label="$1" file="$2"; shift 2
    local words=()
    while [ "$1" != "--" ]; do words+=("$1"); shift; done
    shift
    nCases=$((nCases+1))

    local dir="$runRoot/bad_$label"
    rm -rf "$dir" && cp -r "$base" "$dir"
    rm -f "$dir/log.bad"
    local before
    before=$(checksum "$dir")

    if [ "$1" = sh ]
    then
        (cd "$dir" && sh -c "$2") > /dev/null 2>&1 \
            || { echo "  $label: $2 failed"; nFailed=$((nFailed+1)); return; }
    else
        foamDictionary "$dir/$file" "$@" > /dev/null 2>&1 \
            || { echo "  $label: foamDictionary $* failed"; nFailed=$((nFailed+1)); return; }
    fi
    before="${before/log.bad$'\n'/}"

    (cd "$dir" && sphDropletFoam > ../bad_$label.log 2>&1)
    local rc=$?
    local log="$runRoot/bad_$label.log"
    local ok=true
    [ "$rc" -ne 0 ] || { echo "  $label: exit code 0"; ok=false; }
    grep -q "FOAM FATAL IO ERROR" "$log" \
        || { echo "  $label: no FatalIOError"; ok=false; }
    grep -q "$(basename "$file")" "$log" \
        || { echo "  $label: the file $(basename "$file") is not named"; ok=false; }
    for w in "${words[@]}"
    do
        grep -q -- "$w" "$log" \
            || { echo "  $label: '$w' is not in the message"; ok=false; }
    done
    [ "$(checksum "$dir")" = "$before" ] \
        || { echo "  $label: the case changed"; ok=false; }

    if $ok
    then
        echo "  $label: rejected ($(grep -m1 -A3 'FOAM FATAL IO ERROR' "$log" | tail -2 | tr -s ' \n' ' '))"
    else
        sed -n '/FOAM FATAL/,$p' "$log" | head -15
        nFailed=$((nFailed+1))
    fi
}

D=constant/dropletProperties
S=constant/sphProperties
C=system/controlDict

# Missing, misspelt and unknown entries
badCase missingEntry $D velocity -- -entry drops/left/velocity -remove
badCase misspeltEntry $S hbyDx -- -entry hbyDx -set 1.3
badCase misspeltDropEntry $D diamter -- -entry drops/left/diamter -set 30e-6
badCase unknownDropletEntry $D nParticles -- -entry nParticles -set 100
badCase missingEquationOfState $S equationOfState -- -entry equationOfState -remove

# Unknown keys inside every model's sub-dictionary
badCase unknownKeyMieGruneisen $S A4 -- -entry equationOfState/A4 -set 1e9
badCase unknownKeyTait $S B1 -- -entry equationOfState -set "{ model Tait; rho0 1000; c0 20; gamma 7; B1 1e5; }"
badCase misspeltKeyTait $S gamma -- -entry equationOfState -set "{ model Tait; rho0 1000; c0 20; gama 7; }"
badCase positivePMinTait $S pMin -- -entry equationOfState -set "{ model Tait; rho0 1000; c0 20; gamma 7; pMin 100; }"
badCase unknownKeyReinit $S intervall -- -entry densityReinitialisation/intervall -set 10
badCase unknownKeyXSPH $S eps -- -entry XSPH/eps -set 0.5
badCase unknownKeyArtificialViscosity $S gamma -- -entry artificialViscosity/gamma -set 1
badCase unknownKeyViscosityNone $S mu -- -entry viscosity -set "{ model none; mu 1e-3; }"
badCase unknownKeyViscosityArtificial $S mu -- sh "foamDictionary $S -entry artificialViscosity -remove && foamDictionary $S -entry viscosity -set '{ model artificial; alpha 0.1; mu 1e-3; }'"
badCase unknownKeyMorris $S nu -- -entry viscosity -set "{ model morris; nu 1e-6; }"
badCase unknownKeyMonaghanCleary $S xi -- -entry viscosity -set "{ model monaghanCleary; mu 1e-3; xi 10; }"
badCase unknownKeySurfaceTensionNone $S threshold -- -entry surfaceTension -set "{ model none; threshold 0.1; }"
badCase unknownKeyCsf $S sigam sigma -- -entry surfaceTension -set "{ model csf; sigam 0.07; }"
badCase unknownKeyPairwiseForce $S range -- -entry surfaceTension -set "{ model pairwiseForce; sigma 0.07; range 2; }"
badCase unknownKeyAreaEnergy $S coreRadious coreStrength -- -entry surfaceTension -set "{ model areaEnergy; sigma 0.07; coreRadious 0.5; }"
badCase unknownKeyColourVariation $S gridSpaceing gridSpacing -- -entry surfaceTension -set "{ model colourVariation; sigma 0.07; gridSpaceing 0.5; }"
badCase badGridSpacing $S gridSpacing -- -entry surfaceTension -set "{ model colourVariation; sigma 0.07; gridSpacing -1; }"
badCase badLevels $S levels -- -entry surfaceTension -set "{ model colourVariation; sigma 0.07; levels (0.4 0.9); }"
badCase unknownKeyShifting $S coeff -- -entry particleShifting -set "{ coefficient 0.5; coeff 1; }"
badCase unknownKeyGuard $S maxSpeed -- -entry runawayGuard -set "{ maxSpeed 10; }"

# Unknown model names
badCase unknownKernel $S quintic cubicBSpline wendlandC2 -- -entry kernel -set quintic
badCase unknownEOS $S stiffGas MieGruneisen Tait -- -entry equationOfState/model -set stiffGas
badCase unknownReinit $S kriging MLS -- -entry densityReinitialisation/model -set kriging
badCase unknownViscosity $S sutherland morris -- -entry viscosity -set "{ model sutherland; }"
badCase unknownSurfaceTension $S potential csf -- -entry surfaceTension -set "{ model potential; }"
badCase unknownDensityTreatment $S summationDensity continuity -- -entry densityTreatment -set summationDensity

# Non-numeric, NaN and Inf values
badCase nonNumericHByDx $S hByDx -- -entry hByDx -set large
badCase nonNumericDiameter $D diameter -- -entry drops/left/diameter -set big
badCase nonNumericMaxCo $C maxCo -- -entry maxCo -set fast
badCase nanHByDx $S hByDx -- -entry hByDx -set nan
badCase nanDiameter $D diameter -- -entry drops/left/diameter -set nan
badCase nanVelocity $D velocity -- -entry drops/left/velocity -set "(nan 0 0)"
badCase infCentre $D centre -- -entry drops/left/centre -set "(inf 0 0)"
badCase infRho0 $S rho0 -- -entry equationOfState/rho0 -set inf
badCase nanEpsilon $S epsilon -- -entry XSPH/epsilon -set nan
badCase infSigma $S sigma -- -entry surfaceTension -set "{ model csf; sigma inf; }"
badCase nanAlpha $S alpha -- -entry artificialViscosity/alpha -set nan
badCase nanMaxCo $C maxCo -- -entry maxCo -set nan
# (beyond the range of a double: foamDictionary cannot write them)
badCase overflowDiameter $D diameter -- sh "sed -i '0,/diameter .*;/s//diameter 1e400;/' $D"
badCase overflowSigma $S sigma -- sh "foamDictionary $S -entry surfaceTension -set '{ model csf; sigma 0.07; }' && sed -i 's/sigma *0.07;/sigma 1e400;/' $S"
badCase overflowMaxCo $C maxCo -- sh "sed -i 's/^maxCo .*;/maxCo 1e400;/' $C"

# Negative and zero sizes and counts
badCase negativeDiameter $D diameter positive -- -entry drops/left/diameter -set -30e-6
badCase zeroDiameter $D diameter positive -- -entry drops/left/diameter -set 0
badCase zeroSemiAxis $D semiAxes positive -- sh "foamDictionary $D -entry drops/left/diameter -remove && foamDictionary $D -entry drops/left/semiAxes -set '(15e-6 0 15e-6)'"
badCase zeroParticles $D particlesPerDrop "zero particles" -- -entry particlesPerDrop -set 0
badCase negativeParticles $D particlesPerDrop -- -entry particlesPerDrop -set -100
badCase zeroHByDx $S hByDx -- -entry hByDx -set 0
badCase negativeHByDx $S hByDx -- -entry hByDx -set -1.3
badCase zeroRho0 $S rho0 -- -entry equationOfState/rho0 -set 0
badCase negativeInterval $S interval -- -entry densityReinitialisation/interval -set -1
badCase zeroLogInterval $S logInterval -- -entry logInterval -set 0
badCase negativeMu $S mu -- -entry viscosity -set "{ model morris; mu -1e-3; }"
badCase negativeShifting $S coefficient -- -entry particleShifting -set "{ coefficient -0.5; }"
badCase zeroMaxCo $C maxCo -- -entry maxCo -set 0
badCase negativeSpacing $D spacing -- sh "foamDictionary $D -entry particlesPerDrop -remove && foamDictionary $D -entry spacing -set -1e-6"

# Absurd particle counts: refused before the particles are made
badCase hugeParticleCount $D particlesPerDrop -- -entry particlesPerDrop -set 1e13
badCase largeParticleCount $D particlesPerDrop maxParticles -- -entry particlesPerDrop -set 2000000000
badCase tinySpacing $D spacing maxParticles -- sh "foamDictionary $D -entry particlesPerDrop -remove && foamDictionary $D -entry spacing -set 1e-10"

# Wrong types
badCase vectorForScalar $S hByDx -- -entry hByDx -set "(1 2 3)"
badCase vectorForDiameter $D diameter -- -entry drops/left/diameter -set "(30e-6 30e-6 30e-6)"
badCase scalarForVector $D velocity -- -entry drops/left/velocity -set 1
badCase wordForBool $S internalEnergy -- -entry internalEnergy -set perhaps
badCase scalarForDictionary $S XSPH -- -entry XSPH -set 0.5
badCase dropNotDictionary $D left -- -entry drops/left -set 1

# Truncated dictionaries
badCase truncatedSphProperties $S sphProperties -- sh "head -c \$((\$(wc -c < $S)*3/4)) $S > x && mv x $S"
badCase truncatedDropletProperties $D dropletProperties -- sh "head -c \$((\$(wc -c < $D)*3/4)) $D > x && mv x $D"
badCase truncatedControlDict $C controlDict -- sh "head -c \$((\$(wc -c < $C)*3/4)) $C > x && mv x $C"

# Geometry and contradictory settings
badCase overlappingDrops $D overlap centre -- -entry drops/right/centre -set "(10e-6 0 0)"
badCase dropOutsideMesh $D "outside the mesh" centre -- -entry drops/left/centre -set "(-55e-6 0 0)"
badCase dropPartlyOutsideMesh $D "outside the mesh" centre -- -entry drops/left/centre -set "(-16.5e-6 35e-6 0)"
badCase diameterAndSemiAxes $D semiAxes diameter -- -entry drops/left/semiAxes -set "(15e-6 15e-6 15e-6)"
badCase spacingAndParticles $D spacing particlesPerDrop -- -entry spacing -set 1e-6
badCase artificialTwice $S artificialViscosity alpha -- -entry viscosity -set "{ model artificial; alpha 0.1; beta 0; }"
badCase outOfRange $S epsilon -- -entry XSPH/epsilon -set 3
badCase maxCoAboveOne $C maxCo -- -entry maxCo -set 2
badCase guardDensityRatio $S maxDensityRatio -- -entry runawayGuard -set "{ maxDensityRatio 0.5; }"

# Function objects
badCase unknownFunctionObject $C notAFunctionObject -- -entry functions/check -set "{ type notAFunctionObject; }"
badCase unknownFunctionObjectEntry $C thresold -- -entry functions/outcome -set "{ type collisionOutcome; libs (sphFunctionObjects); thresold 0.3; }"
badCase functionObjectWithoutType $C type -- -entry functions/outcome -set "{ libs (sphFunctionObjects); }"

echo "$nCases bad inputs"
[ "$nFailed" -eq 0 ] || fail "$nFailed of $nCases bad inputs not handled"
pass "all $nCases bad inputs rejected, nothing written"
