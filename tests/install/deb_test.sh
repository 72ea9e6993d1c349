#!/usr/bin/env bash
# CPack's Debian package: its dependencies declared (dpkg-deb --info), its files (dpkg-deb
# --contents), and csgeval --version run from it unpacked into a scratch root (dpkg -x).
#   deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
command -v dpkg-deb > /dev/null || { echo "dpkg-deb is not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$build" && cpack -G DEB -B "$tmp/out" > "$tmp/cpack.log") || { cat "$tmp/cpack.log"; exit 1; }
deb=$(ls "$tmp"/out/csgeval_*.deb)
echo "package: $(basename "$deb")"
info=$(dpkg-deb --info "$deb")
depends=$(sed -n 's/^ Depends: //p' <<< "$info")
echo "Depends: $depends"
for lib in libgmp10 libmpfr6 libtbb12 libpolyclipping22 libfreetype6 libharfbuzz0b libfontconfig1 lib3mf1 libpng16-16 libstdc++6; do
  grep -q "$lib" <<< "$depends" || { echo "Depends lacks $lib"; exit 1; }
done
grep -q '^ Recommends: openscad' <<< "$info" || { echo "openscad is not recommended"; exit 1; }
contents=$(dpkg-deb --contents "$deb")
for f in ./usr/bin/csgeval ./usr/bin/meshdiff ./usr/bin/openscad-csgeval ./usr/include/csgeval/csgeval.hpp \
         ./usr/lib/libcsgeval.a ./usr/lib/cmake/csgeval/csgevalConfig.cmake ./usr/lib/pkgconfig/csgeval.pc \
         ./usr/share/man/man1/csgeval.1; do
  grep -q " $f\$" <<< "$contents" || { echo "the package lacks $f"; exit 1; }
done
dpkg -x "$deb" "$tmp/root"
version=$("$tmp/root/usr/bin/csgeval" --version 2>&1)
echo "unpacked csgeval --version: $version"
grep -q csgeval <<< "$version"
echo 'cube(size = 2);' > "$tmp/cube.csg"
"$tmp/root/usr/bin/csgeval" -q -o "$tmp/cube.off" "$tmp/cube.csg"
head -c 3 "$tmp/cube.off" | grep -q OFF
