#!/usr/bin/env bash
# The geometry fuzzer's long run: random grid-snapped CSG trees (unions, differences,
# intersections, hulls, extrusions of boxes, tetrahedra and prisms) through the whole engine,
# each against CGAL Nef over exact rationals, for SECONDS seconds (default 3600) from seed SEED
# (default: the time, so that runs differ). Failing cases are written to build/fuzz-geometry/ as
# seed-N.csg; replay one with CSGEVAL_FUZZ_SEED=N CSGEVAL_FUZZ_CASES=1 build/tests/geometry_fuzz/geometry_fuzz_tests.
#   tools/fuzz-geometry.sh [SECONDS [SEED]]
# (CSGEVAL_CULL_ALWAYS=1 culls every boolean, even where culling would not pay: it fuzzes the
# culling; CSGEVAL_CULL_LEAF=3, say, makes its trees deep.)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-3600}
seed=${2:-$(date +%s)}
cmake --build build --parallel "${CSGEVAL_JOBS:-$(nproc)}" --target geometry_fuzz_tests
mkdir -p build/fuzz-geometry
CSGEVAL_FUZZ_SEED=$seed CSGEVAL_FUZZ_SECONDS=$seconds CSGEVAL_FUZZ_FAILURES=$PWD/build/fuzz-geometry \
  build/tests/geometry_fuzz/geometry_fuzz_tests --gtest_brief=1
