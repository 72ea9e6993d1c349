#!/usr/bin/env bash
# Installs csgeval's build and test dependencies from Debian 12's packages, then the Python
# packages of thingicsg/requirements.txt (the regression runner's Dask support) and
# python/requirements.txt (the Python module's build and tests) with pip.
# Idempotent: packages already present are skipped, and nothing is run when all are present.
# python3-dev: the Python module's build (nanobind; python/requirements.txt by pip); help2man:
# csgeval(1) from --help; dpkg-shlibdeps (dpkg-dev, from build-essential): the .deb's Depends.
# xvfb: OpenSCAD draws report.html's pictures through GLX only; chromium: the page's test.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev libgtest-dev
  libpolyclipping-dev libpng-dev libfreetype-dev libharfbuzz-dev libfontconfig-dev lib3mf-dev libzip-dev
  fonts-liberation2 fonts-liberation fonts-dejavu-core fontconfig
  clang libclang-rt-14-dev
  openscad python3 python3-pip python3-dev
  help2man
  xvfb chromium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Python packages (thingicsg/requirements.txt, python/requirements.txt), for Debian's python3 (the
# one the tests run: tests/e2e/CMakeLists.txt), unless
# each pinned version is there already. Debian's own python3 is "externally managed" (PEP 668): as
# root the packages go to /usr/local, as a user to ~/.local, both beside Debian's, which is what
# --break-system-packages allows.
requirements=("$(dirname "$0")/../thingicsg/requirements.txt" "$(dirname "$0")/../python/requirements.txt")
py=/usr/bin/python3
if ! "$py" - "${requirements[@]}" <<'EOF'
import importlib.metadata as metadata, sys
def installed(name, version):
    try:
        return metadata.version(name) == version
    except metadata.PackageNotFoundError:
        return False
pins = [line.split("#")[0].strip().split("==") for f in sys.argv[1:] for line in open(f)]
sys.exit(0 if all(installed(*p) for p in pins if p != [""]) else 1)
EOF
then
  echo "install-deps: pip installing the pins of thingicsg/ and python/requirements.txt" >&2
  pip_flags=(--quiet --disable-pip-version-check --root-user-action=ignore -r "${requirements[0]}" -r "${requirements[1]}")
  "$py" -c 'import os, sys, sysconfig; sys.exit(not os.path.exists(os.path.join(sysconfig.get_path("stdlib"), "EXTERNALLY-MANAGED")))' \
    && pip_flags+=(--break-system-packages)
  [ "$(id -u)" -eq 0 ] || pip_flags+=(--user)
  "$py" -m pip install "${pip_flags[@]}"
fi
