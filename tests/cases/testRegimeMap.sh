#!/bin/bash
# The regimeMap tutorial's quick mode run from a copy outside the
# repository, as a user runs it, then:
#  - map.dat has one row per point, each with a regime name of
#    collisionRegime (src/sphDroplet/analysis/collisionRegime.C), the same
#    as the point's collisionOutcome; map.md has the table and the
#    agreement line; map.png is a PNG;
#  - a second run reruns nothing: every point reported done, the SPH
#    results untouched, the same map.dat;
#  - two points at a time (-j 2); a regime none and a massInMeshAtRegime
#    below 0.5 flagged in map.dat and map.md, not counted as agreeing;
#  - a point whose solver fails is reported, the others still run, the
#    exit code is non-zero and map.dat marks it failed; the next run
#    reruns only that point.
. "$(dirname "$0")/common.sh"

# Three runs of 2 x 300 particles: threads give nothing
export OMP_NUM_THREADS=1
src="$testsDir/../tutorials/sphDropletFoam/regimeMap"
regimeSource="$testsDir/../src/sphDroplet/analysis/collisionRegime.C"
copies=$(mktemp -d "${TMPDIR:-/tmp}/sphRegimeMap.XXXXXX") || fail "mktemp"
trap 'rm -rf "$copies"' EXIT
dir="$copies/regimeMap"
cp -r "$src" "$dir"
out="$dir/quick"

# The number of quick points: the (We B) groups of quick/points
nPoints=$(( $(foamDictionary -entry quick/points -value "$dir/collisionMapDict" \
    | tr -cd '(' | wc -c) - 1 ))
[ "$nPoints" -ge 2 ] || fail "the tutorial's quick mode has $nPoints points"

start=$(date +%s)
(cd "$dir" && ./Allrun -quick) > "$copies/log.1" 2>&1 \
    || { tail -30 "$copies/log.1"; fail "Allrun -quick in a copy of $src"; }
echo "  Allrun -quick: $nPoints points in $(( $(date +%s) - start )) s wall"
cat "$copies/log.1"

# map.dat: one row per point, with valid names
rows=$(grep -v '^#' "$out/map.dat" | grep -c .)
[ "$rows" -eq "$nPoints" ] || fail "map.dat has $rows rows for $nPoints points"
isRegime() { grep -q "regime::$1, \"$1\"" "$regimeSource"; }
while read -r name We B D expected sph vof agreement mass ohEff ohLam tRegime
do
    isRegime "$sph" || fail "$name: SPH regime '$sph' is not a regime name"
    isRegime "$expected" || fail "$name: expected regime '$expected' is not a regime name"
    [ "$vof" = - ] || fail "$name: a VOF regime '$vof' without methods vof"
    [[ " agree disagree flagged " == *" $agreement "* ]] \
        || fail "$name: agreement '$agreement'"
    o="$out/points/$name/sph/postProcessing/collisionOutcome/0/outcome"
    [ "$(foamDictionary -entry regime -value "$o")" = "$sph" ] \
        || fail "$name: map.dat's regime is not collisionOutcome's ($o)"
    [ "$(foamDictionary -entry expectedRegime -value "$out/points/$name/collisionParameters")" \
        = "$expected" ] || fail "$name: map.dat's expected regime is not collisionCase's"
    [ "$(foamDictionary -entry weberNumber -value "$out/points/$name/collisionDict")" = "$We" ] \
        && [ "$(foamDictionary -entry impactParameter -value "$out/points/$name/collisionDict")" = "$B" ] \
        || fail "$name: its collisionDict has not the point's We and B"
    for x in "$mass" "$ohEff" "$ohLam" "$tRegime"
    do
        awk -v x="$x" 'BEGIN { exit !(x + 0 == x && x >= 0) }' \
            || fail "$name: '$x' is not a number >= 0"
    done
    if [ "$sph" = none ] || awk -v m="$mass" 'BEGIN { exit !(m < 0.5) }'
    then
        [ "$agreement" = flagged ] || fail "$name: regime $sph, mass $mass, not flagged"
    fi
done < <(grep -v '^#' "$out/map.dat")
echo "  map.dat: $rows rows, valid regimes: $(grep -v '^#' "$out/map.dat" | cut -d' ' -f6 | tr '\n' ' ')"

# map.md: the table, one row per point, and the agreement line
[ "$(grep -c '^| We' "$out/map.md")" -eq "$nPoints" ] || fail "map.md: not one row per point"
grep -q "SPH agrees with Ashgriz & Poo at \*\*[0-9]* of $nPoints points\*\*" "$out/map.md" \
    || fail "map.md: no agreement line"
grep "SPH agrees" "$out/map.md"

# map.png: the PNG signature and a header of a non-empty picture
[ "$(head -c 8 "$out/map.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
    || fail "map.png is not a PNG"
[ "$(head -c 16 "$out/map.png" | tail -c 4)" = IHDR ] && [ "$(stat -c %s "$out/map.png")" -gt 5000 ] \
    || fail "map.png has no picture"

# A second run: nothing rerun
stamps() { find "$out/points" -path '*/sph/*' -type f -printf '%p %T@\n' | sort; }
before=$(stamps); cp "$out/map.dat" "$copies/map.dat.1"
(cd "$dir" && ./Allrun -quick) > "$copies/log.2" 2>&1 \
    || { cat "$copies/log.2"; fail "the second Allrun -quick"; }
[ "$(grep -c ': done (-force to re-run)$' "$copies/log.2")" -eq "$nPoints" ] \
    || { cat "$copies/log.2"; fail "the second run did not report every point done"; }
[ "$(stamps)" = "$before" ] || fail "the second run changed the SPH results"
cmp -s "$out/map.dat" "$copies/map.dat.1" || fail "the second run changed map.dat"
echo "  second run: $nPoints points done, the SPH results and map.dat unchanged"

# Two points at a time (-j 2), with a stand-in solver that gives each
# point the outcome of its first run (two real solvers would share the
# cores), but the first point's regime none and the second's
# massInMeshAtRegime 0.3: at most two at once, at some time two; those two
# flagged, the third as before
mkdir -p "$copies/bin" "$copies/outcomes"
for o in "$out"/points/*/sph/postProcessing/collisionOutcome/0/outcome
do
    cp "$o" "$copies/outcomes/$(basename "${o%/sph/*}")"
done
mapfile -t names < <(grep -v '^#' "$out/map.dat" | cut -d' ' -f1)
foamDictionary "$copies/outcomes/${names[0]}" -entry regime -set none > /dev/null \
    && foamDictionary "$copies/outcomes/${names[1]}" -entry massInMeshAtRegime -set 0.3 > /dev/null \
    || fail "foamDictionary on the stand-in outcomes"
cat > "$copies/bin/sphDropletFoam" <<EOF
#!/bin/bash
name=\$(basename "\${PWD%/sph}")
touch "$copies/running.\$name"
ls "$copies"/running.* | wc -l >> "$copies/concurrency"
sleep 2
mkdir -p postProcessing/collisionOutcome/0
cp "$copies/outcomes/\$name" postProcessing/collisionOutcome/0/outcome
rm "$copies/running.\$name"
EOF
chmod +x "$copies/bin/sphDropletFoam"
(cd "$dir" && PATH="$copies/bin:$PATH" ./Allrun -quick -force -j 2) > "$copies/log.j2" 2>&1 \
    || { cat "$copies/log.j2"; fail "Allrun -quick -force -j 2"; }
[ "$(sort -n "$copies/concurrency" | tail -1)" -eq 2 ] \
    || fail "-j 2: $(sort -n "$copies/concurrency" | tail -1) solvers at most at once"
for k in 0 1
do
    grep -q "^${names[k]} .* flagged " "$out/map.dat" || fail "${names[k]} is not flagged in map.dat"
    grep -q "^| ${names[k]} |.*| \*\*flagged\*\*: " "$out/map.md" || fail "${names[k]} is not flagged in map.md"
done
grep -q "^SPH agrees .*; 2 flagged (not counted as agreeing)" "$out/map.md" \
    || fail "map.md does not count the flagged points"
[ "$(grep "^${names[2]} " "$out/map.dat")" = "$(grep "^${names[2]} " "$copies/map.dat.1")" ] \
    || fail "-j 2 gives another row for ${names[2]}"
echo "  -j 2: two points at a time; regime none and massInMeshAtRegime 0.3 flagged"

# A failing point: its solver (a stand-in first on PATH) exits 1
victim=$(grep -v '^#' "$out/map.dat" | tail -1 | cut -d' ' -f1)
cat > "$copies/bin/sphDropletFoam" <<EOF
#!/bin/bash
case "\$PWD" in */$victim/*) echo "a failing solver"; exit 1 ;; esac
exec "$(command -v sphDropletFoam)" "\$@"
EOF
chmod +x "$copies/bin/sphDropletFoam"
(cd "$dir" && PATH="$copies/bin:$PATH" ./Allrun -quick -force) > "$copies/log.3" 2>&1 \
    && { cat "$copies/log.3"; fail "a failed point, exit code 0"; }
grep -q "== $victim: FAILED" "$copies/log.3" || { cat "$copies/log.3"; fail "the failed point is not reported"; }
[ "$(grep -c ': SPH .*expected' "$copies/log.3")" -eq $((nPoints - 1)) ] \
    || { cat "$copies/log.3"; fail "the other points did not run"; }
grep -q "^$victim .* failed " "$out/map.dat" || fail "map.dat does not mark $victim failed"
[ "$(grep -v '^#' "$out/map.dat" | grep -c .)" -eq "$nPoints" ] || fail "map.dat lost a row"
(cd "$dir" && ./Allrun -quick) > "$copies/log.4" 2>&1 \
    || { cat "$copies/log.4"; fail "the run after the failure"; }
[ "$(grep -c ': done (-force to re-run)$' "$copies/log.4")" -eq $((nPoints - 1)) ] \
    && grep -q "== $victim: SPH" "$copies/log.4" \
    || { cat "$copies/log.4"; fail "the run after the failure did not rerun only $victim"; }
echo "  a failing point: reported, exit code 1, the others run; the next run reruns only it"

# -templates: collisionCase's templates from elsewhere reach every point;
# a folder without an sph/ template is refused before anything is run
tpl="$copies/templates"
cp -r "$testsDir/../applications/utilities/preProcessing/collisionCase/templates" "$tpl"
foamDictionary "$tpl/sph/constant/sphProperties" -entry XSPH -set "{ epsilon 0; }" > /dev/null \
    || fail "foamDictionary on the copied template"
(cd "$dir" && ./Allrun -quick -force -templates "$tpl") > "$copies/log.5" 2>&1 \
    || { cat "$copies/log.5"; fail "Allrun -quick -templates"; }
for p in "$out"/points/*/sph/constant/sphProperties
do
    [ "$(foamDictionary -entry XSPH/epsilon -value "$p")" = 0 ] \
        || fail "-templates: $p is not the copied template's"
done
(cd "$dir" && ./Allrun -quick -templates "$copies/bin") > "$copies/log.6" 2>&1 \
    && fail "-templates without an sph/ template: exit code 0"
grep -q "has no sph/ case template" "$copies/log.6" || { cat "$copies/log.6"; fail "-templates: no message"; }
echo "  -templates: the copied template in every point; a folder without sph/ refused"

pass "regimeMap -quick from a copy: $nPoints points, map.dat/md/png; resumed without rerunning; a failed point reported"
