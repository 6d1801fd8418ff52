#!/usr/bin/env bash
# Builds the GoogleTest suite and the CLI with AddressSanitizer (and
# LeakSanitizer) + UndefinedBehaviorSanitizer, GCC, in build-asan/ (or
# $FEATURELINES_ASAN_BUILD_DIR), and runs them with CTest: every GoogleTest
# test, the CLI tests among them. Any report fails the run. Extra arguments
# go to ctest (e.g. -R MeshIO). See docs/reliability.md.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${FEATURELINES_ASAN_BUILD_DIR:-$here/build-asan}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1"
# Tests run 2-5 times slower under ASan: 30 min per test instead of 5.
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFEATURELINES_TEST_TIMEOUT=1800 >/dev/null
# gtest_discover_tests runs the test program at build time: same options.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$here/scripts/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cmake --build "$build" -j "${FEATURELINES_JOBS:-2}" --target FeatureLinesTests featurelines
cd "$build"
ctest -L cxx --output-on-failure -j "${FEATURELINES_JOBS:-2}" "$@"
