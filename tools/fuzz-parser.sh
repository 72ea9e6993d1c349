#!/usr/bin/env bash
# Builds the parser fuzzer (clang, libFuzzer, ASan, UBSan) in build-fuzz/ and runs it for SECONDS
# seconds (default 60) on one core. Exits 1 on any crash, leak, timeout or sanitizer report; the
# input that triggered it is left in build-fuzz/ (crash-*, leak-*, timeout-*, oom-*).
#   tools/fuzz-parser.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
jobs=${CSGEVAL_JOBS:-$(nproc)}

cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCSGEVAL_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build build-fuzz --parallel "$jobs" --target parser_fuzz

# The fuzzer adds what it learns to build-fuzz/parser_corpus (kept between runs); the seeds are
# read-only input.
mkdir -p build-fuzz/parser_corpus
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
status=0
build-fuzz/tests/fuzz/parser_fuzz \
  -max_total_time="$seconds" -error_exitcode=1 -timeout_exitcode=1 -timeout=10 -rss_limit_mb=2048 \
  -dict=tests/fuzz/parser.dict -artifact_prefix=build-fuzz/ -print_final_stats=1 \
  build-fuzz/parser_corpus tests/fuzz/parser_seeds || status=$?
if [ "$status" -ne 0 ]; then
  echo "fuzz-parser: the fuzzer found a problem (exit status $status); see the report above" >&2
  exit 1
fi
echo "fuzz-parser: no findings in ${seconds} s"
