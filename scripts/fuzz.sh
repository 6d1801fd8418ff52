#!/usr/bin/env bash
# Fuzz targets of Testing/Fuzz (docs/reliability.md), in their own clang
# build (libFuzzer + ASan + UBSan):
#   scripts/fuzz.sh build [DIR]                 configure and build (default DIR: build-fuzz)
#   scripts/fuzz.sh run DIR TARGET [ARGS...]    run one target on its corpus, libFuzzer ARGS
#                                               (e.g. -runs=1000000 or -max_total_time=20)
#   scripts/fuzz.sh all [DIR] [SECONDS]         build, then run every target SECONDS (default 20)
# A target's corpus is DIR/corpus/TARGET: the seeds of Testing/Fuzz/seeds.py
# (Data/ and hand-made edge cases) plus what the runs found. Crashes, leaks,
# sanitizer reports and inputs slower than 1 s stop the run with exit code != 0
# and leave the input in DIR/artifacts/.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
TARGETS=(FuzzOFFReader FuzzEdgesReader FuzzSvmModel FuzzPipeline FuzzMeshReaders)
CXX=${FEATURELINES_FUZZ_CXX:-$(command -v clang++-14 || command -v clang++ || true)}
CC=${FEATURELINES_FUZZ_CC:-$(command -v clang-14 || command -v clang || true)}

build() {
  local dir=$1
  if [ -z "$CXX" ]; then
    echo "fuzz: clang++ not found (scripts/install-deps.sh installs it)" >&2
    exit 1
  fi
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$here/Testing/Fuzz" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_C_COMPILER="$CC" >/dev/null
  fi
  cmake --build "$dir" -j "${FEATURELINES_JOBS:-2}"
}

run() {
  local dir=$1 target=$2
  shift 2
  local corpus="$dir/corpus/$target"
  if [ ! -d "$corpus" ]; then
    /usr/bin/python3 "$here/Testing/Fuzz/seeds.py" "$dir/seeds"
    mkdir -p "$dir/corpus"
    cp -r "$dir/seeds/$target" "$corpus"
  fi
  mkdir -p "$dir/artifacts"
  # No leak, no sanitizer report, no input over 1 s, at most 2 GB.
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1} \
  LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/scripts/sanitizers/lsan.supp:print_suppressions=0} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$dir/$target" -timeout=1 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
      -artifact_prefix="$dir/artifacts/$target-" "$@" "$corpus"
}

command=${1:-all}
case "$command" in
  build) build "${2:-$here/build-fuzz}" ;;
  run)
    [ $# -ge 3 ] || { echo "usage: fuzz.sh run DIR TARGET [ARGS...]" >&2; exit 2; }
    dir=$2 target=$3
    shift 3
    run "$dir" "$target" "$@"
    ;;
  all)
    dir=${2:-$here/build-fuzz}
    build "$dir"
    for t in "${TARGETS[@]}"; do
      run "$dir" "$t" -max_total_time="${3:-20}"
    done
    ;;
  *) echo "usage: fuzz.sh build|run|all ..." >&2; exit 2 ;;
esac
