#!/usr/bin/env bash
# Installs csgeval's build and test dependencies from Debian 12's packages.
# Idempotent: packages already present are skipped, and nothing is run when all are present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev libgtest-dev
  libpolyclipping-dev libpng-dev libfreetype-dev libharfbuzz-dev libfontconfig-dev lib3mf-dev libzip-dev
  fonts-liberation2 fonts-liberation fonts-dejavu-core fontconfig
  clang libclang-rt-14-dev
  openscad python3
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
