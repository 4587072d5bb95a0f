#!/usr/bin/env bash
# The test suite under address + undefined sanitizers (clang, preset asan, which also builds the
# fuzz targets and runs their seed corpora as tests; its test preset leaves out the shell-driven
# scenarios labelled integration, tests/README.md), and the batch runner's tests (runner, thread
# pool, results store) under ThreadSanitizer (preset tsan). What CI runs; developers too.
# Usage: scripts/sanitizers.sh [asan] [tsan]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(asan tsan)

# Any sanitizer report fails its test.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# OpenCV's TBB pool is not instrumented: tests/sanitizers/tsan.supp.
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizers/tsan.supp}
for step in "${steps[@]}"; do
  case "$step" in
    asan)
      [ -f build/asan/build.ninja ] || cmake --preset asan
      cmake --build --preset asan
      ctest --preset asan -j2
      ;;
    tsan)
      [ -f build/tsan/build.ninja ] || cmake --preset tsan
      cmake --build --preset tsan --target batch_tests
      build/tsan/tests/batch_tests
      ;;
    *) echo "sanitizers.sh: unknown step \"$step\" (expected asan or tsan)" >&2; exit 2 ;;
  esac
done
