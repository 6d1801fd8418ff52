#!/usr/bin/env bash
# Configures and builds FeatureLines in build/ (or $FEATURELINES_BUILD_DIR).
# Incremental: a second run only rebuilds what changed.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${FEATURELINES_BUILD_DIR:-$here/build}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -j "${FEATURELINES_JOBS:-$(nproc)}"
