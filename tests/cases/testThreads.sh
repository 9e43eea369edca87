#!/bin/bash
# A run on 2 threads equals a serial run: the gather loops write to one
# particle each and sum its neighbours in a fixed order, so the result does
# not depend on the thread count (checked bit for bit).
. "$(dirname "$0")/common.sh"

serial=$(newCase threads1) || exit 1
(cd "$serial" && sphDropletFoam -threads 1 > log.sphDropletFoam 2>&1) \
    || fail "serial run"
grep -q "Threads: 1" "$serial/log.sphDropletFoam" || fail "thread count not logged"

threaded=$(newCase threads2) || exit 1
(cd "$threaded" && sphDropletFoam -threads 2 > log.sphDropletFoam 2>&1) \
    || fail "threaded run"
grep -q "Threads: 2" "$threaded/log.sphDropletFoam" || fail "thread count not logged"

sameCloud "$serial/4e-07" "$threaded/4e-07" \
    || fail "threaded run differs from the serial one"
pass "2 threads equal 1 thread"
