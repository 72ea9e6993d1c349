#!/usr/bin/env bash
# The Makefile project in make_project/ (a `use <>`d library, -D strings and numbers, a parameter
# set file, -d dependencies, -m make for an imported file, a 2D export) built once with the real
# openscad and once with tools/openscad-csgeval linked as `openscad` first on PATH: the same files,
# geometry that matches by meshdiff, dependency files that list the same inputs, and make sees
# every output up to date afterwards.
#   make_project_test.sh MESHDIFF CSGEVAL_SOURCE_DIR   (exit 77: skipped, no openscad)
set -euo pipefail
meshdiff=$1
src=$2
command -v openscad >/dev/null || { echo "openscad is not on PATH"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/bin"
ln -s "$src/tools/openscad-csgeval" "$tmp/bin/openscad"
cp -r "$src/tests/e2e/make_project" "$tmp/real"
cp -r "$src/tests/e2e/make_project" "$tmp/wrapped"
outputs=(small.stl big.off outline.dxf)
fail() { echo "FAILED: $*"; exit 1; }

make -s -C "$tmp/real" >"$tmp/real.log" 2>&1 || { cat "$tmp/real.log"; fail "make with openscad"; }
PATH="$tmp/bin:$PATH" make -s -C "$tmp/wrapped" >"$tmp/wrapped.log" 2>&1 || { cat "$tmp/wrapped.log"; fail "make with the wrapper"; }
# The wrapper ran csgeval: OpenSCAD's render report ("Top level object is a 3D object") is absent,
# and part.stl, which -m make asked for, was made by csgeval too.
grep -q "Top level object" "$tmp/real.log" || fail "openscad's render report is missing from the real run"
! grep -q "Top level object" "$tmp/wrapped.log" || fail "the wrapper ran openscad for a mesh export"
# ECHO lines reach the user in both runs, the same.
diff <(grep '^ECHO' "$tmp/real.log") <(grep '^ECHO' "$tmp/wrapped.log") || fail "ECHO lines differ"

[ "$(cd "$tmp/real" && ls)" = "$(cd "$tmp/wrapped" && ls)" ] || fail "different files: $(cd "$tmp/real" && ls) vs $(cd "$tmp/wrapped" && ls)"
for f in small.stl big.off part.stl; do
  "$meshdiff" "$tmp/wrapped/$f" "$tmp/real/$f" >"$tmp/diff.json" || { cat "$tmp/diff.json"; fail "$f differs"; }
done
cmp "$tmp/real/outline.dxf" "$tmp/wrapped/outline.dxf" || fail "outline.dxf differs"
for f in "${outputs[@]}"; do
  # The same target and the same inputs, in any order, once the folders' names are the same.
  a=$(sed "s|$tmp/real|DIR|g" "$tmp/real/$f.deps" | tr -d '\\' | tr -s ' \t\n' '\n' | sort)
  b=$(sed "s|$tmp/wrapped|DIR|g" "$tmp/wrapped/$f.deps" | tr -d '\\' | tr -s ' \t\n' '\n' | sort)
  [ "$a" = "$b" ] || fail "$f.deps: $a vs $b"
  grep -q "DIR/lib.scad" <<<"$b" || fail "$f.deps does not name the used library"
done
grep -q "DIR/part.stl" <<<"$(sed "s|$tmp/wrapped|DIR|g" "$tmp/wrapped/small.stl.deps")" || fail "small.stl.deps does not name the import"
make -q -C "$tmp/real" "${outputs[@]}" || fail "make does not see openscad's outputs up to date"
PATH="$tmp/bin:$PATH" make -q -C "$tmp/wrapped" "${outputs[@]}" || fail "make does not see the wrapper's outputs up to date"
touch "$tmp/wrapped/lib.scad"
! PATH="$tmp/bin:$PATH" make -q -C "$tmp/wrapped" small.stl || fail "a changed library does not make small.stl out of date"
echo "make project: the same files and geometry with openscad and with the wrapper"
