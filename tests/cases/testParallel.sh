#!/bin/bash
# decomposePar, mpirun -np N sphDropletFoam -parallel, reconstructPar: the
# parallel run equals the serial run bit for bit (each particle sums its
# neighbours in the same order on any processor), for a simple and a random
# (cell by cell) decomposition; a parallel restart equals the uninterrupted
# parallel run; a parallel continuation of a serial time that decomposePar
# split (barycentric coordinates) equals the serial run to round-off (its
# positions pass through barycentric coordinates); the
# energy history is the serial one; a model that runs in serial only is
# refused with its entry named.
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
export OMPI_MCA_rmaps_base_oversubscribe=1

# decomposition <dir> <n> <method>: system/decomposeParDict and the scheme
# dictionaries reconstructPar reads
decomposition()
{
    local tut="$testsDir/../tutorials/sphDropletFoam/headOnCoalescence/system"
    cp "$tut/fvSchemes" "$tut/fvSolution" "$tut/decomposeParDict" "$1/system/"
    foamDictionary "$1/system/decomposeParDict" -entry numberOfSubdomains \
        -set "$2" > /dev/null || fail "decomposeParDict"
    foamDictionary "$1/system/decomposeParDict" -entry method -set "$3" \
        > /dev/null || fail "decomposeParDict"
}

# runParallel <dir> <n> [decomposePar options]: decompose, run, reconstruct
runParallel()
{
    local dir="$1" n="$2"
    shift 2
    (
        cd "$dir" \
     && decomposePar -force "$@" > log.decomposePar 2>&1 \
     && mpirun -np "$n" sphDropletFoam -parallel > log.sphDropletFoam 2>&1 \
     && reconstructPar > log.reconstructPar 2>&1
    ) || { tail -20 "$dir"/log.*; fail "parallel run in $dir"; }
}

serial=$(newCase parallelSerial) || exit 1
runSolver "$serial"

# The collision with the validation cases' models (csf with its passes,
# particle shifting), whose halo is the widest
models=$(newCase parallelModelsSerial) || exit 1
foamDictionary "$models/constant/sphProperties" -entry surfaceTension \
    -set "{ model csf; sigma 0.0728; depthCorrection true; }" > /dev/null
foamDictionary "$models/constant/sphProperties" -entry particleShifting \
    -set "{ coefficient 0.02; }" > /dev/null
runSolver "$models"

plain=$serial
for spec in "2 simple" "3 random" "2 simple models"
do
    read -r n method variant <<< "$spec"
    par=$(newCase "parallel$n$method$variant") || exit 1
    if [ -n "$variant" ]
    then
        cp "$models/constant/sphProperties" "$par/constant/"
        serial=$models
    fi
    decomposition "$par" "$n" "$method"
    runParallel "$par" "$n"
    grep -q "^Particles per processor:\( [0-9]*\)\{$n\} (largest/mean" "$par/log.sphDropletFoam" \
        || fail "no particles per processor in the log ($method)"
    $PYTHON "$testsDir/cases/compareClouds.py" "$serial/4e-07" "$par/processor*/4e-07" 0 \
        || fail "the $method parallel run on $n processors differs from the serial one"
    $PYTHON "$testsDir/cases/compareClouds.py" "$serial/4e-07" "$par/4e-07" 1e-9 \
        || fail "reconstructPar's cloud differs from the serial one"
    cmp -s "$serial/postProcessing/energy/0/energy.dat" \
        "$par/postProcessing/energy/0/energy.dat" \
        || fail "energy history of the $method run differs"
    [ -f "$par/VTK/sphCloud_4e-07.vtp" ] && [ ! -d "$par/processor0/VTK" ] \
        || fail "the master does not write the VTK of all processors"
    pass "$method decomposition on $n processors equals the serial run${variant:+ (csf, shifting)}"
done
serial=$plain

# Restart in parallel from the decomposed time 2e-07
restart=$(newCase parallelRestart) || exit 1
decomposition "$restart" 2 simple
foamDictionary "$restart/system/controlDict" -entry endTime -set 2e-07 > /dev/null
runParallel "$restart" 2
foamDictionary "$restart/system/controlDict" -entry endTime -set 4e-07 > /dev/null
foamDictionary "$restart/system/controlDict" -entry startFrom -set latestTime > /dev/null
(cd "$restart" && rm -rf 2e-07 \
  && mpirun -np 2 sphDropletFoam -parallel > log.restart 2>&1 \
  && reconstructPar -latestTime > log.reconstructPar2 2>&1) \
    || fail "parallel restart"
grep -q "Restart at step" "$restart/log.restart" || fail "no restart"
$PYTHON "$testsDir/cases/compareClouds.py" "$serial/4e-07" "$restart/processor*/4e-07" 0 \
    || fail "the parallel restart differs from the uninterrupted run"
pass "parallel restart equals the uninterrupted run"

# A serial time split by decomposePar (coordinates), continued in parallel
cont=$(newCase parallelFromSerial) || exit 1
decomposition "$cont" 2 simple
cp -r "$serial/2e-07" "$cont/"
foamDictionary "$cont/system/controlDict" -entry startFrom -set latestTime > /dev/null
# (decomposePar writes the fields at writePrecision)
foamDictionary "$cont/system/controlDict" -entry writePrecision -set 17 > /dev/null
runParallel "$cont" 2 -latestTime
ls "$cont/processor0/2e-07/lagrangian/sphCloud/coordinates" > /dev/null \
    || fail "decomposePar wrote no coordinates"
$PYTHON "$testsDir/cases/compareClouds.py" "$serial/4e-07" "$cont/processor*/4e-07" 1e-10 \
    || fail "the parallel continuation of a serial time differs"
pass "a decomposed serial time continues in parallel"

# pairwiseForce reports a surface energy that the processors do not split
bad=$(newCase parallelPairwise) || exit 1
decomposition "$bad" 2 simple
foamDictionary "$bad/constant/sphProperties" -entry surfaceTension \
    -set "{ model pairwiseForce; sigma 0.0728; }" > /dev/null
(cd "$bad" && decomposePar > log.decomposePar 2>&1 \
  && mpirun -np 2 sphDropletFoam -parallel > log.sphDropletFoam 2>&1) \
    && fail "pairwiseForce ran in parallel"
grep -q "Entry 'model'.*runs in serial only" "$bad/log.sphDropletFoam" \
    || { tail -20 "$bad/log.sphDropletFoam"; fail "no message naming the entry"; }
pass "a serial-only model is refused in parallel"
