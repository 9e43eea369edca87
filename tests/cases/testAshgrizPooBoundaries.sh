#!/bin/bash
# ashgrizPooBoundaries prints the boundaries that collisionCase uses: at
# B = 0 and 0.5 for equal drops (and for a size ratio 0.8) its We_R and
# We_S are collisionCase's weberReflexive and weberStretching (inf where
# collisionParameters has VGREAT), and the paper's values (tests/unit,
# AshgrizPoo.EqualDropBoundaries: We_R(0) = 18.67, We_S(0.5) = 22.2). The
# default grid is B = 0, 0.01, ..., 1; a size ratio above 1 is an error.
. "$(dirname "$0")/common.sh"

dict="$testsDir/../tutorials/interFoam/headOnCollision/collisionDict"
root="$runRoot/ashgrizPooBoundaries"
rm -rf "$root" && mkdir -p "$root"

# near <a> <b> <relative tolerance>: both inf (collisionParameters:
# VGREAT, written 1e+300) or relatively near
near()
{
    awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN {
        big = 1e299
        if (a == "inf" || b == "inf" || a+0 >= big || b+0 >= big)
            exit !((a == "inf" || a+0 >= big) && (b == "inf" || b+0 >= big))
        d = a - b; if (d < 0) d = -d
        exit !(d <= tol*(b < 0 ? -b : b))
    }'
}

n=0
for D in 1 0.8
do
    table=$(ashgrizPooBoundaries -sizeRatio $D -B '(0 0.5)') || fail "ashgrizPooBoundaries -sizeRatio $D"
    echo "$table" | sed 's/^/  /'
    while read -r B weR weS
    do
        f="$root/D${D}_B$B.dict"
        cp "$dict" "$f"
        foamDictionary "$f" -entry sizeRatio -set $D > /dev/null \
            && foamDictionary "$f" -entry impactParameter -set $B > /dev/null \
            || fail "foamDictionary on $f"
        collisionCase -sph-only "$f" "$root/D${D}_B$B" > "$root/log.D${D}_B$B" 2>&1 \
            || { cat "$root/log.D${D}_B$B"; fail "collisionCase $f"; }
        p="$root/D${D}_B$B/collisionParameters"
        for pair in "$weR:weberReflexive" "$weS:weberStretching"
        do
            ref=$(foamDictionary -entry "${pair#*:}" -value "$p")
            near "${pair%%:*}" "$ref" 1e-5 \
                || fail "size ratio $D, B = $B: ${pair#*:} ${pair%%:*}, collisionCase's $ref"
            n=$((n+1))
        done
        if [ "$D" = 1 ] && [ "$B" = 0 ]
        then
            near "$weR" 18.67 3e-4 && [ "$weS" = inf ] || fail "B = 0: We_R $weR (18.67), We_S $weS (inf)"
        fi
        if [ "$D" = 1 ] && [ "$B" = 0.5 ]
        then
            near "$weS" 22.2 3e-3 && [ "$weR" = inf ] || fail "B = 0.5: We_S $weS (22.2), We_R $weR (inf)"
        fi
    done < <(echo "$table" | grep -v '^#')
done
echo "  $n boundary values as collisionCase's"

rows=$(ashgrizPooBoundaries | grep -vc '^#')
[ "$rows" -eq 101 ] || fail "the default grid has $rows rows, not 101"
[ "$(ashgrizPooBoundaries | grep -v '^#' | tail -1 | cut -d' ' -f1)" = 1 ] \
    || fail "the default grid does not end at B = 1"
ashgrizPooBoundaries -sizeRatio 1.5 > "$root/log.bad" 2>&1 && fail "-sizeRatio 1.5: exit code 0"
grep -q sizeRatio "$root/log.bad" || fail "-sizeRatio 1.5: the option is not named"

pass "ashgrizPooBoundaries: We_R, We_S as collisionCase's (size ratios 1, 0.8; B 0, 0.5) and the paper's; the default grid; a bad size ratio rejected"
