#!/usr/bin/env bash
# `cmake --install` into a scratch prefix, then a project outside the tree built against it with
# find_package(csgeval) (shared and static library) and with pkg-config (shared and --static);
# each evaluates a .csg and must print its exact volume. The installed csgeval, meshdiff, wrapper
# and man page are checked too.
#   install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"

for f in bin/csgeval bin/meshdiff bin/openscad-csgeval lib/libcsgeval.a include/csgeval/csgeval.hpp \
         include/csgeval/diagnostics.hpp lib/cmake/csgeval/csgevalConfig.cmake lib/pkgconfig/csgeval.pc \
         share/man/man1/csgeval.1; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
ls "$prefix"/lib/libcsgeval.so.* > /dev/null
# The headers name nothing of the engine's dependencies.
if grep -nE '#include *[<"](CGAL|gmp|boost|tbb|engine/|parser/|base/)' "$prefix"/include/csgeval/*.hpp; then
  echo "a public header includes an internal one"; exit 1
fi
version=$("$prefix/bin/csgeval" --version 2>&1)
grep -q "csgeval" <<< "$version" || { echo "csgeval --version: $version"; exit 1; }
grep -q '^\.TH CSGEVAL "1"' "$prefix/share/man/man1/csgeval.1" || { echo "man page has no .TH"; exit 1; }

# 10^3 minus a 5^3 corner: 875. Its overlap with itself moved by 1 in x is [1,10] x [0,10]^2
# minus the first copy's corner [5,10] x [5,10]^2 (the moved copy's lies inside it): 900 - 125.
cat > "$tmp/model.csg" <<'CSG'
difference() { cube(size = [10, 10, 10]); multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 5], [0, 0, 0, 1]]) cube(size = [10, 10, 10]); }
CSG
expected="875.000000 775.000000"

check() {  # name, program
  local out
  out=$("$2" "$tmp/model.csg")
  [ "${out% *}" = "$expected" ] || { echo "$1: printed '$out', expected '$expected ...'"; exit 1; }
  echo "$1: $out"
}

cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/consumer.log" || { cat "$tmp/consumer.log"; exit 1; }
cmake --build "$tmp/consumer" > "$tmp/consumer-build.log" || { cat "$tmp/consumer-build.log"; exit 1; }
check "find_package, shared" "$tmp/consumer/volume_shared"
check "find_package, static" "$tmp/consumer/volume_static"

export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
c++ -O1 -o "$tmp/pc_shared" "$src/tests/install/consumer/volume.cpp" $(pkg-config --cflags --libs csgeval) \
    -Wl,-rpath,"$prefix/lib"
check "pkg-config, shared" "$tmp/pc_shared"
c++ -O1 -o "$tmp/pc_static" "$src/tests/install/consumer/volume.cpp" $(pkg-config --cflags csgeval) \
    "$prefix/lib/libcsgeval.a" $(pkg-config --libs-only-l --static csgeval | sed 's/-lcsgeval//')
check "pkg-config, static" "$tmp/pc_static"
