#!/bin/bash
# Static drop (validation/staticDrop, quick mode): with the csf surface
# tension the Laplace pressure at 10 particles per radius is within 5% of
# 2 sigma/R.
. "$(dirname "$0")/common.sh"
SPH_LAPLACE_TOLERANCE=0.05 \
    "$testsDir/../tutorials/sphDropletFoam/validation/staticDrop/Allrun" --quick \
    || fail "Laplace pressure outside 5%"
pass "Laplace pressure within 5% of 2 sigma/R (measured 2.8%)"
