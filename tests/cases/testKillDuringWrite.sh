#!/bin/bash
# Writes that survive a kill: the solver is killed (SIGKILL, injected by
# strace at a chosen system call) in the middle of writing the time 2e-07:
# while a cloud field is being opened, just before the staging folder is
# renamed, and while a VTK file is being opened. Each time the case holds
# only complete time folders and VTK files, and startFrom latestTime
# continues from the last complete time to the same result as an
# uninterrupted run, bit for bit.
. "$(dirname "$0")/common.sh"

command -v strace > /dev/null || fail "strace is not installed (etc/installDependencies)"

CD=system/controlDict
cloudFiles="positions U rho p e mass n dropId origId dUdt drhodt dedt dxXSPH"

ref=$(newCase killReference) || exit 1
foamDictionary "$ref/$CD" -entry endTime -set 3e-07 > /dev/null
runSolver "$ref"

# complete <case>: every time folder holds the whole restart state, every
# VTK file is a complete XML document
complete()
{
    local dir="$1" t f
    for t in $(foamListTimes -case "$dir" -noZero 2> /dev/null)
    do
        for f in $cloudFiles
        do
            [ -s "$dir/$t/lagrangian/sphCloud/$f" ] \
                || { echo "  $t lacks lagrangian/sphCloud/$f"; return 1; }
        done
        for f in uniform/sphState uniform/time
        do
            [ -s "$dir/$t/$f" ] || { echo "  $t lacks $f"; return 1; }
        done
    done
    for f in "$dir"/VTK/*.vtp "$dir"/VTK/*.pvd
    do
        tail -c 20 "$f" | grep -q "</VTKFile>" \
            || { echo "  $f is incomplete"; return 1; }
    done
}

# killAt <label> <strace filter arguments...>: kill the run there, check
# the case, continue it and compare with the reference
killAt()
{
    local label="$1"; shift
    local dir
    dir=$(newCase "kill_$label") || exit 1
    foamDictionary "$dir/$CD" -entry endTime -set 3e-07 > /dev/null
    dir=$(realpath "$dir")
    (cd "$dir" && strace -f -qq -o /dev/null "${@//@/$dir}" \
        sphDropletFoam > log.killed 2>&1)
    local rc=$?
    [ "$rc" -eq 137 ] || { tail -5 "$dir/log.killed"; fail "$label: not killed (exit $rc)"; }
    complete "$dir" || fail "$label: an incomplete result after the kill"
    local last
    last=$(foamListTimes -case "$dir" -latestTime 2> /dev/null | tail -1)

    foamDictionary "$dir/$CD" -entry startFrom -set latestTime > /dev/null
    runSolver "$dir" log.continued
    grep -q "Restart at step" "$dir/log.continued" || fail "$label: no restart"
    ls -a "$dir" | grep -q "^\.writing_" && fail "$label: a staging folder is left"
    complete "$dir" || fail "$label: an incomplete result after the restart"
    sameCloud "$ref/3e-07" "$dir/3e-07" \
        || fail "$label: the continued run differs from the uninterrupted one"
    echo "  $label: killed, continued from ${last:-0}, equal to the uninterrupted run"
}

# @ stands for the case folder
killAt field -P @/2e-07/lagrangian/sphCloud/mass \
    -P @/.writing_2e-07/lagrangian/sphCloud/mass \
    -e trace=openat -e inject=openat:signal=KILL
killAt rename -P @/.writing_2e-07 \
    -e trace=rename,renameat,renameat2 \
    -e inject=rename,renameat,renameat2:signal=KILL
killAt vtk -P @/VTK/sphCloud_2e-07.vtp -P @/VTK/.sphCloud_2e-07.vtp.writing \
    -e trace=openat -e inject=openat:signal=KILL

pass "a kill while writing leaves complete results; the restart continues exactly"
