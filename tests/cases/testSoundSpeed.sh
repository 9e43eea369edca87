#!/bin/bash
# Over the first 0.5 ms of the flocculation case (250 particles per drop),
# the outcome does not depend on the weakly compressible sound speed (quick
# mode of the tutorial's study: c0 = 10 and 20 m/s). The full study shows
# what happens later (tutorials/sphDropletFoam/README.md).
. "$(dirname "$0")/common.sh"
"$testsDir/../tutorials/sphDropletFoam/flocculation/soundSpeedStudy" --quick \
    || fail "the outcome depends on c0"
pass "same outcome for c0 = 10 and 20 m/s"
