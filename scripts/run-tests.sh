#!/usr/bin/env bash
# The README's second command: installs what is missing, builds and runs
# the whole test suite (GoogleTest and pvpython tests) with CTest.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install-deps.sh"
bash "$here/scripts/build.sh"
build=${FEATURELINES_BUILD_DIR:-$here/build}
cd "$build"
# Rendering tests need a display: one virtual X server for the whole run.
# -noreset: by default Xvfb resets when its last client disconnects, and a
# test (or a second connection of the same pvpython) that connects during
# the reset dies with "bad X server connection".
xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" ctest --output-on-failure -j "$(nproc)" "$@"
