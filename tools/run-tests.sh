#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds, and runs every test:
# the ctest suite (unit, integration, OpenSCAD comparisons, ThingiCSG fast subset) and the
# parser fuzzer for CSGEVAL_FUZZ_SECONDS (default 60) seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
jobs=${CSGEVAL_JOBS:-$(nproc)}
status=0
ctest --test-dir build --output-on-failure --parallel "$jobs" || status=1
tools/fuzz-parser.sh "${CSGEVAL_FUZZ_SECONDS:-60}" || status=1
exit $status
