#!/bin/bash
# collisionCase: one collisionDict gives an sphDropletFoam case and an
# interFoam case with the same physics. Read back with foamDictionary:
#  - rho, mu, sigma: sph equationOfState/rho0, viscosity/mu,
#    surfaceTension/sigma against vof transportProperties water/rho,
#    water/nu*rho, sigma;
#  - D: sph drops/*/diameter against 2 x the vof sphereToCell radii;
#  - V: the relative velocity of the drops in both, against
#    sqrt(We sigma/(rho d_small)); the centres are the same;
#  - the gas density ratio is the documented one;
# for a head-on (wedge) and an off-centre (3D, size ratio 0.8) collision.
# Bad input: a message naming the file and the entry, a non-zero exit, and
# an existing output folder left untouched (replaced only with -force).
. "$(dirname "$0")/common.sh"

gen="$testsDir/../applications/utilities/preProcessing/collisionCase/collisionCase"
tut="$testsDir/../tutorials/interFoam"
root="$runRoot/collisionCase"
rm -rf "$root" && mkdir -p "$root"

# check <dir>: read both cases back and compare with the collisionDict
check()
{
    local dir="$1" s="$1/sph" v="$1/vof"
    local q="foamDictionary -precision 12 -value -entry"
    local vals
    vals="$($q equationOfState/rho0 $s/constant/sphProperties)
$($q viscosity/mu $s/constant/sphProperties)
$($q surfaceTension/sigma $s/constant/sphProperties)
$($q water/rho $v/constant/transportProperties)
$($q water/nu $v/constant/transportProperties)
$($q sigma $v/constant/transportProperties)
$($q gas/rho $v/constant/transportProperties)
$($q drops/left/diameter $s/constant/dropletProperties)
$($q drops/right/diameter $s/constant/dropletProperties)
$($q drops/left/velocity $s/constant/dropletProperties)
$($q drops/right/velocity $s/constant/dropletProperties)
$($q drops/left/centre $s/constant/dropletProperties)
$($q drops/right/centre $s/constant/dropletProperties)
$($q regions $v/system/setFieldsDict | tr '\n' ' ')" || fail "foamDictionary could not read $dir"
    $PYTHON - "$dir/collisionDict" <<PYEOF || fail "the two cases of $dir differ"
import math, re, sys
sys.path.insert(0, "$(dirname "$gen")")
from collisionTools import Collision
c = Collision(sys.argv[1])
L = """$vals""".split("\n")
num = lambda s: float(s)
vec = lambda s: [float(x) for x in s.strip("() ").split()]
sRho, sMu, sSig, vRho, vNu, vSig, gRho = map(num, L[0:7])
sDl, sDs = num(L[7]), num(L[8])
sVl, sVs, sCl, sCs = vec(L[9]), vec(L[10]), vec(L[11]), vec(L[12])
regions = L[13]
rad = [float(x) for x in re.findall(r"radius\s+([^\s;]+)\s*;", regions)]
org = [vec(x) for x in re.findall(r"origin\s+(\([^)]*\))\s*;", regions)]
U = [vec(x) for x in re.findall(r"volVectorFieldValue\s+U\s+(\([^)]*\))", regions)]
rel = lambda a, b: abs(a - b) <= 1e-9*max(abs(a), abs(b))
ok = True
def expect(name, a, b):
    global ok
    good = rel(a, b)
    print("  %-28s sph %-14.8g vof %-14.8g %s" % (name, a, b, "" if good else "DIFFERENT"))
    ok &= good
expect("rho [kg/m^3]", sRho, vRho)
expect("mu [Pa s]", sMu, vNu*vRho)
expect("sigma [N/m]", sSig, vSig)
expect("D large [m]", sDl, 2*rad[0])
expect("D small [m]", sDs, 2*rad[1])
sV = sVl[0] - sVs[0]; vV = U[0][0] - U[1][0]
expect("relative velocity [m/s]", sV, vV)
for k in range(3):
    expect("centre left %s" % "xyz"[k], sCl[k] + 1, org[0][k] + 1)
    expect("centre right %s" % "xyz"[k], sCs[k] + 1, org[1][k] + 1)
# against the collisionDict
ok &= rel(sRho, c.rho) and rel(sMu, c.mu) and rel(sSig, c.sigma)
ok &= rel(sDl, c.D) and rel(sDs, c.sizeRatio*c.D)
V = math.sqrt(c.We*c.sigma/(c.rho*c.Ds))
ok &= rel(sV, V) and rel(c.rho*sV**2*sDs/sSig, c.We)
ok &= rel(gRho/vRho, c.densityRatio)
# centre of mass at rest, offset X = B (d_s + d_l)/2
ml, ms = sDl**3, sDs**3
ok &= abs(ml*sVl[0] + ms*sVs[0]) < 1e-9*ml*abs(sVl[0])
ok &= abs(abs(sCl[1] - sCs[1]) - c.B*(sDl + sDs)/2) < 1e-9*sDl
print("  We %.6g, V %.6g m/s, B %g, size ratio %g, gas density ratio %g"
      % (c.We, sV, c.B, c.sizeRatio, gRho/vRho))
sys.exit(0 if ok else 1)
PYEOF
}

# Head-on: the tutorial's dictionary (wedge)
"$gen" "$tut/headOnCollision/collisionDict" "$root/headOn" > "$root/log.headOn" 2>&1 \
    || { cat "$root/log.headOn"; fail "collisionCase on the head-on dictionary"; }
grep -q "type wedge" "$root/headOn/vof/system/blockMeshDict" || fail "head-on: no wedge"
check "$root/headOn"

# Off-centre, unequal drops: 3D half domain with the symmetry plane
cp "$tut/offCentreCollision/collisionDict" "$root/offCentre.dict"
foamDictionary "$root/offCentre.dict" -entry sizeRatio -set 0.8 > /dev/null
"$gen" "$root/offCentre.dict" "$root/offCentre" > "$root/log.offCentre" 2>&1 \
    || { cat "$root/log.offCentre"; fail "collisionCase on the off-centre dictionary"; }
grep -q "symmetryPlane" "$root/offCentre/vof/system/blockMeshDict" || fail "off-centre: no symmetry plane"
check "$root/offCentre"

# Bad input
nFailed=0
sum() { (cd "$1" && find . -type f | sort | xargs md5sum); }
before=$(sum "$root/headOn")
# bad <label> <expected words> -- <foamDictionary arguments>
bad()
{
    local label="$1" words="$2"; shift 3
    local d="$root/bad_$label.dict"
    cp "$tut/headOnCollision/collisionDict" "$d"
    foamDictionary "$d" "$@" > /dev/null 2>&1 || { echo "  $label: foamDictionary failed"; nFailed=$((nFailed+1)); return; }
    "$gen" "$d" "$root/out_$label" > "$root/log.$label" 2>&1
    local rc=$? ok=true
    [ $rc -ne 0 ] || { echo "  $label: exit code 0"; ok=false; }
    grep -q "bad_$label.dict" "$root/log.$label" || { echo "  $label: the file is not named"; ok=false; }
    for w in $words
    do
        grep -q -- "$w" "$root/log.$label" || { echo "  $label: '$w' not in the message"; ok=false; }
    done
    [ ! -e "$root/out_$label/sph" ] && [ ! -e "$root/out_$label/vof" ] \
        || { echo "  $label: a case was written"; ok=false; }
    if $ok; then echo "  $label: rejected: $(cat "$root/log.$label")"; else cat "$root/log.$label"; nFailed=$((nFailed+1)); fi
}
bad missingRho "liquid/rho missing" -- -entry liquid/rho -remove
bad negativeMu "liquid/mu range" -- -entry liquid/mu -set -1e-3
bad textSigma "liquid/sigma number" -- -entry liquid/sigma -set water
bad denseGas "gas/densityRatio range" -- -entry gas/densityRatio -set 0.01
bad bothWeAndV "weberNumber relativeVelocity" -- -entry relativeVelocity -set 2
bad neitherWeNorV "weberNumber relativeVelocity" -- -entry weberNumber -remove
bad misspelt "unknown weberNumbr" -- -entry weberNumbr -set 30
bad sizeRatio "sizeRatio range" -- -entry sizeRatio -set 1.5
bad resolution "vof/cellsPerRadius integer" -- -entry vof/cellsPerRadius -set 12.5

# An existing output folder is not overwritten without -force
"$gen" "$tut/headOnCollision/collisionDict" "$root/headOn" > "$root/log.again" 2>&1 \
    && { echo "  existing output: exit code 0"; nFailed=$((nFailed+1)); }
grep -q "exist" "$root/log.again" && grep -q -- "-force" "$root/log.again" \
    || { echo "  existing output: no message"; nFailed=$((nFailed+1)); }
[ "$(sum "$root/headOn")" = "$before" ] || { echo "  existing output changed"; nFailed=$((nFailed+1)); }
echo "  existing output: kept ($(cat "$root/log.again"))"
# A bad dictionary with -force still leaves it untouched
cp "$root/bad_missingRho.dict" "$root/headOn/collisionDict.bad"
"$gen" -force "$root/headOn/collisionDict.bad" "$root/headOn" > /dev/null 2>&1 \
    && { echo "  -force with a bad dictionary: exit code 0"; nFailed=$((nFailed+1)); }
rm -f "$root/headOn/collisionDict.bad"
[ "$(sum "$root/headOn")" = "$before" ] || { echo "  a bad dictionary with -force changed the output"; nFailed=$((nFailed+1)); }
# -force replaces it
foamDictionary "$root/offCentre.dict" -entry weberNumber -set 10 > /dev/null
"$gen" -force "$root/offCentre.dict" "$root/headOn" > /dev/null 2>&1 || { echo "  -force failed"; nFailed=$((nFailed+1)); }
grep -q symmetryPlane "$root/headOn/vof/system/blockMeshDict" || { echo "  -force did not replace"; nFailed=$((nFailed+1)); }

[ "$nFailed" -eq 0 ] || fail "$nFailed checks of bad input failed"
pass "collisionCase: same rho, mu, sigma, D, V in both cases; bad input rejected"
