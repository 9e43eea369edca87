#!/bin/bash
# A tutorial run as a user runs it: copied out of the repository into a
# folder of its own, its Allrun run there (with the given options). The
# copy finds the project's utilities through the PATH of etc/bashrc only.
#   testTutorialCopy.sh <folder under tutorials/> [Allrun options]
. "$(dirname "$0")/common.sh"

src="$testsDir/../tutorials/$1"
shift
[ -x "$src/Allrun" ] || fail "no Allrun in $src"
copies=$(mktemp -d "${TMPDIR:-/tmp}/sphTutorialCopy.XXXXXX") || fail "mktemp"
trap 'rm -rf "$copies"' EXIT
dir="$copies/$(basename "$src")"
cp -r "$src" "$dir"
(cd "$dir" && ./Allrun "$@") > "$copies/log.Allrun" 2>&1 \
    || { tail -30 "$copies/log.Allrun"; fail "Allrun $* in a copy of $src"; }
tail -5 "$copies/log.Allrun"
pass "a copy of tutorials/${src#*/tutorials/} runs (Allrun $*)"
