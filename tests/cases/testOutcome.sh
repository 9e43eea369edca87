#!/bin/bash
# The collision-analysis function objects on the reduced headOnCoalescence
# case in the paper's formulation (250 particles per drop, the paper's
# Mie-Grueneisen EOS, alpha 0.1, no surface force, to 10 us):
#  - the kinetic energy split into resolved flow and fluctuation;
#  - the outcome summary has every entry and foamDictionary reads it;
#  - mirror symmetry: two equal drops on mirror-image lattices, head-on,
#    keep every particle on its own side of the contact plane (mixing index
#    exactly 0), so they form one attached body (flocculation);
#  - the Laplace pressure at the centre is positive and gives sigma and We;
#  - the histories are written and the doublet is twice as long as wide;
#  - carried out of the mesh after they attach, the drops keep the regime
#    of the last time with 95% of the mass in the mesh (regimeTime).
. "$(dirname "$0")/common.sh"

tutorial="$testsDir/../tutorials/sphDropletFoam/headOnCoalescence"
dir=$(newCase outcomeHeadOn "$tutorial") || exit 1
foamDictionary "$dir/constant/dropletProperties" -entry particlesPerDrop -set 250 > /dev/null
foamDictionary "$dir/system/controlDict" -entry writeInterval -set 5e-06 > /dev/null
foamDictionary "$dir/system/controlDict" -entry endTime -set 1e-05 > /dev/null
# The paper's formulation: no surface force, sigma is measured
p="$dir/constant/sphProperties"
foamDictionary "$p" -entry surfaceTension -remove > /dev/null
foamDictionary "$p" -entry viscosity -remove > /dev/null
foamDictionary "$p" -entry artificialViscosity/alpha -set 0.1 > /dev/null
foamDictionary "$p" -entry equationOfState/model -set MieGruneisen > /dev/null
foamDictionary "$p" -entry equationOfState/c0 -remove > /dev/null
foamDictionary "$p" -entry equationOfState/gamma -remove > /dev/null
for kv in A1=2.2e9 A2=9.54e9 A3=1.46e10 C1=2.2e9 C2=0
do
    foamDictionary "$p" -entry equationOfState/${kv%=*} -add ${kv#*=} > /dev/null
done
for fo in collisionOutcome laplacePressure dropShape regionVelocity kineticEnergy
do
    foamDictionary "$dir/system/controlDict" -entry functions/$fo/executeInterval -set 50 > /dev/null
done
runSolver "$dir"

o="$dir/postProcessing/collisionOutcome/0/outcome"
[ -f "$o" ] || fail "no outcome summary"
for e in regime nDrops nSatellites weberNumber reynoldsNumber ohnesorgeNumber \
    impactParameter sizeRatio sigmaLaplace pCentre mixingIndex
do
    v=$(foamDictionary "$o" -entry $e -value 2>/dev/null) || fail "entry $e unreadable"
    echo "  $e = $v"
done
value() { foamDictionary "$o" -entry "$1" -value; }
[ "$(value regime)" = flocculation ] || fail "regime"
[ "$(value nDrops)" = 1 ] || fail "nDrops"
[ "$(value nSatellites)" = 0 ] || fail "nSatellites"
[ "$(value mixingIndex)" = 0 ] || fail "mirror symmetry broken: mixing $(value mixingIndex)"
[ "$(value impactParameter)" = 0 ] || fail "B"
[ "$(value sizeRatio)" = 1 ] || fail "size ratio"
[ "$(value relativeVelocity)" = 2 ] || fail "relative velocity"

$PYTHON - "$o" "$dir/postProcessing" <<'PYEOF' || fail "Laplace pressure or shape"
import sys, numpy as np
from sphFoam import foamDict
pc, R, sigma, sigmaP, We, WeP = (foamDict.scalar(sys.argv[1], k) for k in
    ("pCentre", "dropRadius", "sigmaLaplace", "sigmaPaper", "weberNumber",
     "weberNumberPaper"))
print("  pCentre %.4g Pa, R %.4g m, sigma %.4g (eq. 21: %.4g) N/m, We %.4g (eq. 21: %.4g)"
      % (pc, R, sigma, sigmaP, We, WeP))
assert pc > 0 and abs(sigma - pc*R/2) < 1e-6*sigma and abs(sigmaP - 2*sigma) < 1e-6*sigmaP
assert abs(We - 1000*2**2*30e-6/sigma) < 1e-5*We and abs(WeP - We/2) < 1e-5*We
for f in ["collisionOutcome/0/outcome.dat", "laplacePressure/0/laplacePressure.dat",
          "dropShape/0/shape.dat", "regionVelocity/0/regionVelocity.dat",
          "kineticEnergy/0/kineticEnergy.dat"]:
    n = sum(1 for l in open(sys.argv[2] + "/" + f) if not l.startswith("#"))
    assert n >= 10, "%s has %d rows" % (f, n)
s = np.loadtxt(sys.argv[2] + "/dropShape/0/shape.dat")
print("  final semi-axes a = %.3g m, c = %.3g m" % (s[-1, 1], s[-1, 3]))
assert s[-1, 1] > 1.6*s[-1, 3] and abs(s[-1, 7] - 1) < 1e-12
# The kinetic energy split: drops of one velocity each start resolved, and
# the impact scatters some into the particles
k = np.loadtxt(sys.argv[2] + "/kineticEnergy/0/kineticEnergy.dat")
print("  kinetic energy %.4g -> %.4g J, fluctuation %.3g -> %.3g of it"
      % (k[0, 1], k[-1, 1], k[0, 4], k[-1, 4]))
assert (k[:, 1] > 0).all() and (k[:, 3] >= 0).all() and (k[:, 3] < k[:, 1]).all()
assert (abs(k[:, 4] - k[:, 3]/k[:, 1]) < 1e-5*k[:, 4] + 1e-30).all()
assert k[0, 4] < 0.05 and k[-1, 4] > k[0, 4]
# Executed as often as dropShape (the same executeInterval): without
# writeControl writeTime, OpenFOAM's time control would execute it at
# every step
assert len(k) == len(s), "kineticEnergy %d rows, shape %d" % (len(k), len(s))
PYEOF

# The same drops carried at +5 m/s: the attached body leaves the mesh after
# it forms, and the summary keeps the regime of the last time with 95% of
# the mass in the mesh, says when, and that the rest left
dir=$(newCase outcomeLeaves "$dir") || exit 1
c="$dir/constant/dropletProperties"
foamDictionary "$c" -entry drops/left/velocity -set "(6 0 0)" > /dev/null
foamDictionary "$c" -entry drops/right/velocity -set "(4 0 0)" > /dev/null
foamDictionary "$dir/system/controlDict" -entry endTime -set 1.5e-05 > /dev/null
# The loss is expected here: the runaway guard lets all of it go
foamDictionary "$dir/constant/sphProperties" -entry runawayGuard -set "{ maxMassLoss 1; }" > /dev/null
runSolver "$dir" log.leaves
value() { foamDictionary "$dir/postProcessing/collisionOutcome/0/outcome" -entry "$1" -value; }
echo "  regime $(value regime) at $(value regimeTime) s (mass $(value massInMeshAtRegime));" \
     "final $(value finalRegime) at $(value time) s, mass in mesh $(value massInMesh)"
case "$(value regime)" in flocculation|coalescence) ;; *) fail "regime $(value regime)";; esac
$PYTHON -c "import sys; t, T, m, mR = map(float, sys.argv[1:]); sys.exit(not (t < T and m < 0.95 <= mR))" \
    "$(value regimeTime)" "$(value time)" "$(value massInMesh)" "$(value massInMeshAtRegime)" \
    || fail "regimeTime, time, massInMesh or massInMeshAtRegime"
grep -q "of the mass is in the mesh at t" "$dir/log.leaves" || fail "no message about the mass that left"
pass "collision analysis: summary, symmetry, Laplace pressure, histories; the regime before the mass left the mesh"
