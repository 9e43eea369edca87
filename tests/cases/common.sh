# Helpers of the case tests; source from a test script.
# The environment (etc/bashrc) is set by tests/Alltest.
set -u

testsDir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runRoot="${SPH_TEST_RUN_DIR:-$testsDir/../build/tests/run}"
PYTHON=/usr/bin/python3

fail() { echo "FAIL: $*" 1>&2; exit 1; }
pass() { echo "PASS: $*"; }

# newCase <name> [template]: a fresh copy of a case under the run folder,
# with its mesh
newCase()
{
    local name="$1" template="${2:-$testsDir/cases/smallCollision}"
    local dir="$runRoot/$name"
    rm -rf "$dir"
    mkdir -p "$dir"
    cp -r "$template/system" "$template/constant" "$dir/"
    (cd "$dir" && blockMesh > log.blockMesh 2>&1) || fail "blockMesh in $dir"
    echo "$dir"
}

# sameCloud <timeDirA> <timeDirB>: the cloud fields a restart reads are
# byte-identical in the two time folders
sameCloud()
{
    local f
    for f in positions U rho e mass dropId origId
    do
        cmp -s "$1/lagrangian/sphCloud/$f" "$2/lagrangian/sphCloud/$f" \
            || { echo "  $f differs between $1 and $2"; return 1; }
    done
}

# runSolver <dir> [log]: run sphDropletFoam, fail on a non-zero exit
runSolver()
{
    local dir="$1" log="${2:-log.sphDropletFoam}"
    (cd "$dir" && sphDropletFoam > "$log" 2>&1) \
        || { tail -30 "$dir/$log"; fail "sphDropletFoam in $dir"; }
}
