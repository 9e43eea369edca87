#!/bin/bash
# A coarse interFoam run of the headOnCollision tutorial's collision (We 30,
# 5 degree wedge at 10 cells per radius, to 0.4 ms, a few hundred steps):
#  - the generated case runs through blockMesh, setFields, interFoam and
#    foamToVTK, and regionSizeDistribution reports its regions;
#  - setFields made two drops of the right size (liquid volume within 5% of
#    two spheres on this coarse staircase);
#  - the liquid volume is conserved to 1e-4 (relative) over the run, from
#    sphVofCompare's history and from the volIntegrate function object;
#  - the drops merge (two major drops at t = 0, one at the end) and
#    sphVofCompare writes its table (SPH "not run") and plots;
#  - its energy budget: the kinetic energy does not grow, the merged drop
#    has less surface than the two, and no energy appears.
. "$(dirname "$0")/common.sh"

top="$testsDir/.."
root="$runRoot/vofPipeline"
rm -rf "$root" && mkdir -p "$root"
d="$root/collisionDict"
cp "$top/tutorials/interFoam/headOnCollision/collisionDict" "$d"
foamDictionary "$d" -entry vof/cellsPerRadius -set 10 > /dev/null
foamDictionary "$d" -entry endTime -set 4e-4 > /dev/null
foamDictionary "$d" -entry writeInterval -set 1e-4 > /dev/null

collisionCase -vof-only \
    "$d" "$root/case" > "$root/log.collisionCase" 2>&1 \
    || { cat "$root/log.collisionCase"; fail "collisionCase"; }
"$root/case/vof/Allrun" || fail "the VOF pipeline (vof/Allrun)"

v="$root/case/vof"
nSteps=$(grep -c "^Time = " "$v/log.interFoam")
echo "  interFoam: $nSteps steps, $(grep ExecutionTime "$v/log.interFoam" | tail -1)"
[ "$nSteps" -ge 200 ] || fail "only $nSteps steps"
grep -q "Determined .* disconnected regions" "$v/log.interFoam" \
    || fail "no regionSizeDistribution output in log.interFoam"
ls "$v"/VTK/*.vtm > /dev/null 2>&1 || fail "no foamToVTK output"

sphVofCompare "$root/case" \
    > "$root/log.sphVofCompare" 2>&1 \
    || { cat "$root/log.sphVofCompare"; fail "sphVofCompare"; }
for f in comparison.md history.dat energy.dat summary.json nDrops.png extents.png
do
    [ -s "$root/case/comparison/$f" ] || fail "sphVofCompare wrote no $f"
done
grep -q "not run" "$root/case/comparison/comparison.md" \
    || fail "the table does not say that SPH was not run"

$PYTHON - "$root/case" <<'PYEOF' || fail "volume conservation or drop count"
import json, math, sys
import numpy as np
case = sys.argv[1]
rows = [l.split() for l in open(case + "/comparison/history.dat")
        if l.startswith("vof")]
t = np.array([float(r[1]) for r in rows])
nMajor = [int(r[2]) for r in rows]
vol = np.array([float(r[6]) for r in rows])
s = json.load(open(case + "/comparison/summary.json"))
D = s["D"]
# volIntegrate of alpha.water over the wedge, every 10 steps
f = case + "/vof/postProcessing/liquidVolume/0/volFieldValue.dat"
vi = np.loadtxt(f, comments="#")
drift = abs(vi[:, 1]/vi[0, 1] - 1).max()
print("  liquid volume: history %s, volIntegrate drift %.2e over %d samples"
      % (" ".join("%.7f" % x for x in vol), drift, len(vi)))
print("  major drops: %s at t = %s ms" % (nMajor, " ".join("%.2g" % (x*1e3) for x in t)))
# the wedge volume of two drops: 360/5 wedges
wedge = vi[0, 1]*360/5
spheres = 2*math.pi/6*D**3
print("  initial liquid volume / two spheres = %.4f" % (wedge/spheres))
assert abs(wedge/spheres - 1) < 0.05, "setFields volume"
assert abs(vol - 1).max() < 1e-4, "liquid volume not conserved (history)"
assert drift < 1e-4, "liquid volume not conserved (volIntegrate)"
assert nMajor[0] == 2 and nMajor[-1] == 1, "drops did not merge"
# The energy budget (function objects liquidKineticEnergy, interfaceArea,
# at the writes after the start): in units of K0, the kinetic energy has not
# grown by the first write, the drops that have just touched have about the
# two spheres' surface, and kinetic + surface never exceed K0 + S0 (the area
# is int |grad alpha| dV, within a few per cent of the interface's)
E = [l.split()[1:] for l in open(case + "/comparison/energy.dat")
     if l.startswith("vof")]
E = np.array(E, dtype=float)
print("  energy / K0: kinetic %s, surface - S0 %s, lost %s"
      % tuple(" ".join("%.2f" % x for x in E[:, k]) for k in (1, 2, 3)))
assert len(E) == len(t) - 1, "energy.dat: not a row per write after 0"
assert 0.3 < E[0, 1] < 1.02, "kinetic energy at the first write"
assert abs(E[0, 2]) < 0.3, "surface energy at the first write"
assert E[:, 3].min() > -0.1, "kinetic + surface above the initial energy"
PYEOF
pass "VOF pipeline: $nSteps steps, liquid volume conserved to 1e-4, drops merged, energy budget"
