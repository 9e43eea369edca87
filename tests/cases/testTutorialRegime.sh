#!/bin/bash
# A tutorial of the paper's runs at reduced resolution: its regime.
#   testTutorialRegime.sh <tutorial> <particlesPerDrop> <endTime> <regime> [minSatellites]
. "$(dirname "$0")/common.sh"

tutorial="$1" nParticles="$2" endTime="$3" expected="$4" minSat="${5:-0}"
template="$testsDir/../tutorials/sphDropletFoam/$tutorial"
dir=$(newCase "regime_$tutorial" "$template") || exit 1
(
    cd "$dir" || exit 1
    foamDictionary constant/dropletProperties -entry particlesPerDrop -set "$nParticles" > /dev/null
    foamDictionary system/controlDict -entry endTime -set "$endTime" > /dev/null
    foamDictionary system/controlDict -entry writeInterval -set "$endTime" > /dev/null
    for fo in collisionOutcome laplacePressure dropShape regionVelocity
    do
        foamDictionary system/controlDict -entry functions/$fo/executeInterval -set 50 > /dev/null
    done
) || fail "set-up of $dir"
runSolver "$dir"

o="$dir/postProcessing/collisionOutcome/0/outcome"
value() { foamDictionary "$o" -entry "$1" -value; }
regime=$(value regime) nSat=$(value nSatellites) pen=$(value penetration) \
    mix=$(value mixingIndex) inMesh=$(value massInMesh)
echo "  $tutorial, $nParticles particles per drop to $endTime s: regime $regime," \
    "satellites $nSat, penetration $pen, mixing $mix, mass in mesh $inMesh"
[ "$regime" = "$expected" ] || fail "$tutorial: regime $regime, expected $expected"
# With a laminar viscosity, Oh of the liquid beside the effective one (to
# the 6 digits foamDictionary prints)
mu=$(value laminarViscosity)
if [ "$mu" != 0 ]
then
    # (Both Oh are -1, undefined, where the case has no surface tension
    # and its Laplace pressure is the round-off of zero)
    $PYTHON -c "import sys; Oh, OhL, r, m, mL, s = map(float, sys.argv[1:]);
assert abs(r - m/mL) < 2e-5*r, (r, m, mL)
assert (s == 0 and Oh == OhL == -1) or (OhL > 0 and abs(Oh/OhL - r) < 2e-5*r), (Oh, OhL, r)" \
        "$(value ohnesorgeNumber)" "$(value ohnesorgeNumberLaminar)" \
        "$(value viscosityRatio)" "$(value viscosity)" "$mu" "$(value sigma)" \
        || fail "$tutorial: ohnesorgeNumberLaminar or viscosityRatio"
    echo "  Oh $(value ohnesorgeNumber) effective, $(value ohnesorgeNumberLaminar) of the liquid (viscosity x$(value viscosityRatio))"
fi
[ "$nSat" -ge "$minSat" ] || fail "$tutorial: $nSat satellites, expected at least $minSat"
pass "$tutorial classifies as $expected"
