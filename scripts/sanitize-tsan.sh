#!/usr/bin/env bash
# Builds the GoogleTest suite and the CLI with ThreadSanitizer (GCC) in
# build-tsan/ (or $FEATURELINES_TSAN_BUILD_DIR) and runs the parallel code
# with 2 and 8 threads: the tests that compare one thread with several
# (FEATURELINES_TEST_THREADS, see Testing/Cxx/flTestMeshes.h), the tests of
# the parallel stages, and the CLI's detect, features and train with
# --threads. Any report fails the run. See docs/reliability.md.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${FEATURELINES_TSAN_BUILD_DIR:-$here/build-tsan}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer -g1" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" >/dev/null
fi
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$here/scripts/sanitizers/tsan.supp"
cmake --build "$build" -j "${FEATURELINES_JOBS:-2}" --target FeatureLinesTests featurelines
export VTK_SMP_BACKEND_IN_USE=STDThread
tests="$build/bin/FeatureLinesTests"
cli="$build/bin/featurelines"
data="$here/Data"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The tests that compare one thread with several (edge adjacency, features,
# tangent-plane angle, SVM decisions, graph cut), then the CLI through every
# parallel stage: detect (features, SVM, graph cut; the dihedral graph cut),
# features, and train (the grid search's worker threads). The whole suite
# under TSan takes too long on a 2-core machine to be worth it.
filter='*Thread*'
for threads in 2 8; do
  echo "== $threads threads"
  FEATURELINES_TEST_THREADS=$threads VTK_SMP_MAX_THREADS=$threads \
    "$tests" --gtest_filter="$filter" --gtest_brief=1
  for method in svm-graphcut dihedral-graphcut; do
    "$cli" detect "$data/fandisk.off" -o "$out/fandisk-$method.vtp" --method "$method" \
      --threads "$threads"
  done
  "$cli" features "$data/chamfer_box.off" -o "$out/chamfer_box.vtp" --threads "$threads"
  "$cli" train --out "$out/small.model" --threads "$threads" --folds 2 --log2c 1:1:1 \
    --log2g -3:-3:1 "$data/chamfer_box.off" "$data/roof_box.off"
done
echo "sanitize-tsan: no report"
