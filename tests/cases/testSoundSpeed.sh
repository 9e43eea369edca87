#!/bin/bash
# The flocculation outcome does not depend on the weakly compressible sound
# speed (quick mode of the tutorial's study: c0 = 10 and 20 m/s).
. "$(dirname "$0")/common.sh"
"$testsDir/../tutorials/sphDropletFoam/flocculation/soundSpeedStudy" --quick \
    || fail "the outcome depends on c0"
pass "same outcome for c0 = 10 and 20 m/s"
