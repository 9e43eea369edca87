#!/bin/bash
# collisionCase writes, for the tutorials' collisionDicts, the same cases as
# the reference in collisionCase/reference (written by the utility's first,
# Python version; the SPH box since sized by collisionSetup::sphBound, the
# SPH models since the energy-consistent set of the template): every
# dictionary compared as foamDictionary -expand reads
# it, every Allrun line by line (comments aside); collisionParameters and
# vof/system/liquidRegions are the C++ version's additions. Then:
#  - a collisionDict written with #include, $variables, #eval and units
#    gives the same cases, and so does one without gas;
#  - bad input stops it with a FatalIOError naming the file and the entry,
#    a non-zero exit and no case written;
#  - an existing output folder is left untouched (replaced only with -force).
. "$(dirname "$0")/common.sh"

tut="$testsDir/../tutorials/interFoam"
ref="$testsDir/cases/collisionCase/reference"
root="$runRoot/collisionCase"
rm -rf "$root" && mkdir -p "$root"

# The dictionary as its reader sees it, from FoamFile on, without comments
expanded()
{
    foamDictionary -expand -precision 8 "$1" 2>&1 | sed -n '/^FoamFile/,$p' \
        | grep -v '^//'
}

# sameCase <reference> <generated>: the same files with the same contents
sameCase()
{
    local r="$1" g="$2" f n=0
    diff <(cd "$r" && find . -type f | sort) \
        <(cd "$g" && find . -type f ! -name collisionParameters \
            ! -name liquidRegions | sort) \
        || { echo "  $g: not the reference's files"; n=$((n+1)); }
    for f in $(cd "$r" && find . -type f | sort)
    do
        if [ "${f##*/}" = Allrun ]
        then
            diff <(grep -v '^#' "$r/$f") <(grep -v '^#' "$g/$f") \
                || { echo "  $f differs"; n=$((n+1)); }
        else
            diff <(expanded "$r/$f") <(expanded "$g/$f") \
                || { echo "  $f differs"; n=$((n+1)); }
        fi
    done
    [ "$n" -eq 0 ] || fail "$g differs from $r in $n files"
    echo "  $(basename "$g"): $(cd "$r" && find . -type f | wc -l) files as the reference"
}

generate()
{
    collisionCase "$1" "$2" > "$2.log" 2>&1 || { cat "$2.log"; fail "collisionCase $1"; }
}

generate "$tut/headOnCollision/collisionDict" "$root/headOnCollision"
sameCase "$ref/headOnCollision" "$root/headOnCollision"
generate "$tut/offCentreCollision/collisionDict" "$root/offCentreCollision"
sameCase "$ref/offCentreCollision" "$root/offCentreCollision"
cp "$tut/offCentreCollision/collisionDict" "$root/offCentre0.8.dict"
foamDictionary "$root/offCentre0.8.dict" -entry sizeRatio -set 0.8 > /dev/null
generate "$root/offCentre0.8.dict" "$root/offCentreSizeRatio0.8"
sameCase "$ref/offCentreSizeRatio0.8" "$root/offCentreSizeRatio0.8"
[ "$(foamDictionary -entry expectedRegime -value "$root/headOnCollision/collisionParameters")" \
    = reflexiveSeparation ] || fail "collisionParameters: not the expected regime"

# The head-on collision written as an OpenFOAM user may write it
mkdir -p "$root/include"
cat > "$root/include/water" <<'DICT'
liquid
{
    rho             [kg/m^3] 998;
    mu              [Pa s] 1e-3;
    sigma           [N/m] 0.0728;
}
DICT
cat > "$root/include/collisionDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object collisionDict; }
variables { D 300e-6; T 2e-3; }
#include "water"
gas { densityRatio 1e-3; viscosityRatio 0.018; }
diameter            [mm] 0.3;
weberNumber         30;
endTime             $variables.T;
writeInterval       #eval "$variables.T/40";
vof { cellsPerRadius 15; wedgeAngle 5; maxCo 0.3; }
sph { particlesPerDrop 2000; soundSpeedFactor 10; alpha 0; maxCo 0.1; }
DICT
generate "$root/include/collisionDict" "$root/include/case"
rm "$root/include/case/collisionDict"
cp "$ref/headOnCollision/collisionDict" "$root/include/case/"
sameCase "$ref/headOnCollision" "$root/include/case"

# Without gas (interFoam's stand-in for vacuum): air's ratios, the tutorial's
cp "$tut/headOnCollision/collisionDict" "$root/noGas.dict"
foamDictionary "$root/noGas.dict" -remove gas > /dev/null
generate "$root/noGas.dict" "$root/noGas"
rm "$root/noGas/collisionDict"
cp "$ref/headOnCollision/collisionDict" "$root/noGas/"
sameCase "$ref/headOnCollision" "$root/noGas"

# sph/surfaceTension selects the solver's model; its other entries stay
cp "$tut/headOnCollision/collisionDict" "$root/pairwise.dict"
foamDictionary "$root/pairwise.dict" -entry sph/surfaceTension -set pairwiseForce > /dev/null
generate "$root/pairwise.dict" "$root/pairwise"
diff <(expanded "$ref/headOnCollision/sph/constant/sphProperties" | sed 's/model *colourVariation;/model pairwiseForce;/') \
    <(expanded "$root/pairwise/sph/constant/sphProperties" | sed 's/model *pairwiseForce;/model pairwiseForce;/') \
    || fail "sph/surfaceTension pairwiseForce: not the reference's sphProperties with that model"
echo "  pairwise: the reference's sphProperties with model pairwiseForce"

# sph/properties: merged into the generated sphProperties, the rest kept
cp "$tut/headOnCollision/collisionDict" "$root/props.dict"
foamDictionary "$root/props.dict" -entry sph/properties \
    -add "{ kernel cubicBSpline; XSPH { epsilon 0.5; } equationOfState { pMin 0; } }" > /dev/null
generate "$root/props.dict" "$root/props"
diff <(expanded "$ref/headOnCollision/sph/constant/sphProperties" \
        | sed 's/^kernel .*/kernel cubicBSpline;/; s/epsilon .*/epsilon 0.5;/; s/^\( *gamma .*\)/\1\n    pMin 0;/; s/  */ /g') \
    <(expanded "$root/props/sph/constant/sphProperties" | sed 's/  */ /g') \
    || fail "sph/properties: not the reference's sphProperties with the three entries merged"
echo "  properties: the reference's sphProperties with kernel, XSPH/epsilon and equationOfState/pMin merged"

# Bad input
nFailed=0
sum() { (cd "$1" && find . -type f | sort | xargs md5sum); }
before=$(sum "$root/headOnCollision")
# bad <label> <expected words> -- <foamDictionary arguments>
bad()
{
    local label="$1" words="$2"; shift 3
    local d="$root/bad_$label.dict" log="$root/log.$label" ok=true w
    cp "$tut/headOnCollision/collisionDict" "$d"
    foamDictionary "$d" "$@" > /dev/null 2>&1 \
        || { echo "  $label: foamDictionary failed"; nFailed=$((nFailed+1)); return; }
    collisionCase "$d" "$root/out_$label" > "$log" 2>&1 \
        && { echo "  $label: exit code 0"; ok=false; }
    grep -q "FOAM FATAL IO ERROR" "$log" || { echo "  $label: not a FatalIOError"; ok=false; }
    grep -q "bad_$label.dict" "$log" || { echo "  $label: the file is not named"; ok=false; }
    for w in $words
    do
        grep -q -- "$w" "$log" || { echo "  $label: '$w' not in the message"; ok=false; }
    done
    [ ! -e "$root/out_$label/sph" ] && [ ! -e "$root/out_$label/vof" ] \
        || { echo "  $label: a case was written"; ok=false; }
    if $ok
    then
        echo "  $label: rejected: $(grep -m1 -A1 "FATAL IO ERROR" "$log" | tail -1)"
    else
        cat "$log"; nFailed=$((nFailed+1))
    fi
}
bad missingRho "'rho' missing" -- -entry liquid/rho -remove
bad negativeMu "'mu' range" -- -entry liquid/mu -set -1e-3
bad textSigma "'sigma' number" -- -entry liquid/sigma -set water
bad wrongUnits "'sigma' units" -- -entry liquid/sigma -set "[kg/m^3] 0.07"
bad denseGas "'densityRatio' range" -- -entry gas/densityRatio -set 0.01
bad bothWeAndV "weberNumber relativeVelocity" -- -entry relativeVelocity -set 2
bad neitherWeNorV "weberNumber relativeVelocity" -- -entry weberNumber -remove
bad misspelt "unknown weberNumbr" -- -entry weberNumbr -set 30
bad sizeRatio "'sizeRatio' range" -- -entry sizeRatio -set 1.5
bad resolution "'cellsPerRadius' integer" -- -entry vof/cellsPerRadius -set 12.5
bad smallDomain "'domain' 1.5" -- -entry vof/domain -set "(6 1 1)"
bad surfaceForce "'surfaceTension' pairwiseForse pairwiseForce" -- -entry sph/surfaceTension -set pairwiseForse

# An existing output folder is not overwritten without -force
collisionCase "$tut/headOnCollision/collisionDict" "$root/headOnCollision" \
    > "$root/log.again" 2>&1 && { echo "  existing output: exit code 0"; nFailed=$((nFailed+1)); }
grep -q "exist" "$root/log.again" && grep -q -- "-force" "$root/log.again" \
    || { echo "  existing output: no message"; nFailed=$((nFailed+1)); }
[ "$(sum "$root/headOnCollision")" = "$before" ] \
    || { echo "  existing output changed"; nFailed=$((nFailed+1)); }
# A bad dictionary with -force still leaves it untouched
collisionCase -force "$root/bad_missingRho.dict" "$root/headOnCollision" > /dev/null 2>&1 \
    && { echo "  -force with a bad dictionary: exit code 0"; nFailed=$((nFailed+1)); }
[ "$(sum "$root/headOnCollision")" = "$before" ] \
    || { echo "  a bad dictionary with -force changed the output"; nFailed=$((nFailed+1)); }
[ -z "$(find "$root/headOnCollision" -maxdepth 1 -name '.collisionCase.*')" ] \
    || { echo "  a temporary folder was left"; nFailed=$((nFailed+1)); }
# -force replaces it
collisionCase -force "$root/offCentre0.8.dict" "$root/headOnCollision" > /dev/null 2>&1 \
    || { echo "  -force failed"; nFailed=$((nFailed+1)); }
[ "$(foamDictionary -entry boundaryField/symmetry/type -value \
    "$root/headOnCollision/vof/0/U" 2>/dev/null)" = symmetryPlane ] \
    || { echo "  -force did not replace"; nFailed=$((nFailed+1)); }

[ "$nFailed" -eq 0 ] || fail "$nFailed checks of bad input failed"
pass "collisionCase: the reference cases for the tutorials' dictionaries, also with #include, variables and units; bad input rejected"
