#!/usr/bin/env bash
# Installs the dependencies, configures and builds csgeval (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
jobs=${CSGEVAL_JOBS:-$(nproc)}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$jobs"
