#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, finds the
# feature lines of the default mesh Data/bracket.off and renders them.
# Writes out/bracket-features.vtp and out/bracket-features.png.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/install-deps.sh"
bash "$here/scripts/build.sh"
build=${FEATURELINES_BUILD_DIR:-$here/build}
mesh=${1:-$here/Data/bracket.off}
name=$(basename "${mesh%.*}")
mkdir -p "$here/out"
"$build/bin/featurelines" detect "$mesh" -o "$here/out/$name-features.vtp"
xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" pvpython --force-offscreen-rendering \
  "$here/scripts/render_feature_lines.py" --plugin "$build/lib/paraview-5.11/plugins/FeatureLines/FeatureLines.so" \
  --mesh "$mesh" --lines "$here/out/$name-features.vtp" --png "$here/out/$name-features.png"
echo "feature lines: out/$name-features.vtp, picture: out/$name-features.png"
