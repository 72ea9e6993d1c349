#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds, and runs every test:
# the ctest suite (unit, integration, OpenSCAD comparisons, ThingiCSG fast subset) and the
# parser fuzzer for CSGEVAL_FUZZ_SECONDS (default 60) seconds; then the fresh-machine check.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
status=0
jobs=${CSGEVAL_JOBS:-$(nproc)}
ctest --test-dir build --output-on-failure --parallel "$jobs" || status=1
tools/fuzz-parser.sh "${CSGEVAL_FUZZ_SECONDS:-60}" || status=1
# After both builds (build/ and build-fuzz/): every header, library, program, Python module and
# font they and the tests used comes from a package tools/install-deps.sh installs, so a machine
# that happens to have more cannot hide a gap.
/usr/bin/python3 tools/check-deps.py || status=1
exit $status
