#!/usr/bin/env bash
# The whole engine built with AddressSanitizer and UndefinedBehaviorSanitizer (gcc, build-asan/),
# then the ctest suite run on it: the unit tests, the OpenSCAD comparisons, the CLI tests and the
# ThingiCSG fast subset (whose runner drives build-asan's csgeval). Any sanitizer report aborts
# the process that made it, so it fails its test. Prints the figures: tests run, failed, seconds.
#   tools/sanitize.sh [CTEST ARGUMENTS...]      e.g. tools/sanitize.sh -R Oracle
# CGAL's filtered predicates switch the FPU rounding mode; ASan and UBSan keep it (valgrind does
# not: CGAL's hull crashed under valgrind), so this is the memory checker for the engine.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${CSGEVAL_JOBS:-$(nproc)}
sanitizers="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

# -O1 -g1: ASan's recommended optimization, and line tables for the reports' stack traces
# without the cost of full debug information; NDEBUG as in Release (CGAL's own checks would
# multiply the time).
start=$(date +%s)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$sanitizers" -DCMAKE_C_FLAGS="$sanitizers" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" >/dev/null
cmake --build build-asan --parallel "$jobs"
build_seconds=$(( $(date +%s) - start ))

# allocator_may_return_null: a refused allocation throws std::bad_alloc as without ASan (the
# out-of-memory tests check csgeval's message for it) instead of ASan's own report.
# detect_leaks: fontconfig and FreeType keep caches for the life of the process, reported as
# leaks at exit; the suppressions name them.
export ASAN_OPTIONS=abort_on_error=1:allocator_may_return_null=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=0
export LSAN_OPTIONS=suppressions=$PWD/tools/sanitize.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
# Not run here, each for a reason of the sanitizer build, not of the code:
# - python_module, install_and_consume: an ASan-built library cannot be loaded by an uninstrumented
#   Python, nor linked into an uninstrumented consumer (ASan's runtime must come first);
# - the .scad recursion tests that unwind an exception through more than 64 MiB of stack (10 000
#   levels at ASan's frame sizes, on the evaluation's 512 MiB stack): ASan then declines to unpoison
#   the stack ("ASan is ignoring requested __asan_handle_no_return ... False positive error reports
#   may follow") and reports the frames reused afterwards.
excluded='^(python_module|install_and_consume|ScadParserRobustness\.DeepNestingStopsWithAnError|Scad/Feature\.MatchesOpenscadsOutput/(deep_nesting|recursion_error))( |$)'
start=$(date +%s)
status=0
ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 3000 -E "$excluded" "$@" | tee build-asan/ctest.log || status=1
seconds=$(( $(date +%s) - start ))
summary=$(grep -E "tests passed|tests failed" build-asan/ctest.log | tail -1 || true)
reports=$(grep -cE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" build-asan/ctest.log || true)
echo "sanitize: ${summary:-no summary}; ${reports} sanitizer reports; build ${build_seconds} s, tests ${seconds} s"
exit $status
