#!/bin/bash
# The AddressSanitizer + UBSan build (./Allwmake -sanitize, a Debug build in
# platforms/*Debug): its unit tests, or a small collision written, continued
# from its last write and run on two threads, with no sanitizer report.
#   testSanitize.sh unit | case
. "$(dirname "$0")/common.sh"

sanDir="$testsDir/../platforms/${WM_OPTIONS%Opt}Debug"
[ -x "$sanDir/bin/sphUnitTests" ] && [ -x "$sanDir/bin/sphDropletFoam" ] \
    || fail "no sanitizer build in $sanDir (./Allwmake -sanitize)"
export LD_LIBRARY_PATH="$sanDir/lib:$LD_LIBRARY_PATH"
# Any report is fatal, leaks at exit included
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

reports() { grep -E "ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: (Address|Undefined)" "$@"; }

case "${1:-}" in
unit)
    log="$runRoot/sanitize.unit.log"
    mkdir -p "$runRoot"
    "$sanDir/bin/sphUnitTests" > "$log" 2>&1
    rc=$?
    reports "$log" && fail "sanitizer reports in the unit tests ($log)"
    [ "$rc" -eq 0 ] || { tail -20 "$log"; fail "unit tests failed (exit $rc)"; }
    pass "unit tests clean under AddressSanitizer and UBSan"
    ;;
case)
    dir=$(newCase sanitizeCase) || exit 1
    foamDictionary "$dir/system/controlDict" -entry endTime -set 2e-08 > /dev/null
    foamDictionary "$dir/system/controlDict" -entry writeInterval -set 1e-08 > /dev/null
    foamDictionary "$dir/constant/sphProperties" -entry particleShifting \
        -set "{ coefficient 0.5; }" > /dev/null
    foamDictionary "$dir/constant/sphProperties" -entry surfaceTension \
        -set "{ model csf; sigma 0.0728; }" > /dev/null
    (cd "$dir" && "$sanDir/bin/sphDropletFoam" -threads 2 > log.1 2>&1)
    rc=$?
    reports "$dir/log.1" && fail "sanitizer reports in the run ($dir/log.1)"
    [ "$rc" -eq 0 ] || { tail -20 "$dir/log.1"; fail "the run failed (exit $rc)"; }
    foamDictionary "$dir/system/controlDict" -entry endTime -set 3e-08 > /dev/null
    foamDictionary "$dir/system/controlDict" -entry startFrom -set latestTime > /dev/null
    (cd "$dir" && "$sanDir/bin/sphDropletFoam" -threads 2 > log.2 2>&1)
    rc=$?
    reports "$dir/log.2" && fail "sanitizer reports in the restart ($dir/log.2)"
    [ "$rc" -eq 0 ] || { tail -20 "$dir/log.2"; fail "the restart failed (exit $rc)"; }
    grep -q "Restart at step" "$dir/log.2" || fail "did not restart"
    pass "a run and its restart clean under AddressSanitizer and UBSan"
    ;;
*)
    fail "usage: testSanitize.sh unit | case"
    ;;
esac
