#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, then renders examples/example.csg to example.stl.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build/tools/csgeval examples/example.csg -o example.stl
echo "wrote $(pwd)/example.stl"
