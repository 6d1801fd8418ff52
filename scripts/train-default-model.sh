#!/usr/bin/env bash
# Trains the shipped SVM model Data/featurelines-default.model (docs/svm.md):
#
#   scripts/train-default-model.sh [DATASET_DIR] [OUT_MODEL]
#
# DATASET_DIR (default build/dataset) is the generated data set
# (scripts/generate_dataset.py, docs/dataset.md); it is generated first when
# it has no manifest.tsv. Every mesh of the manifest is used, clean and noisy
# (0.1, 0.25, 0.5 %), the two smooth controls included; the cross-validation
# folds are whole parts (all resolutions and noise levels of a part in one
# fold), so that (C, gamma) are chosen for parts the model has not seen.
# The grid is the moderate corner that scripts/reproduce-table2.py's folds
# search (docs/results.md measures this configuration on left-out parts): the
# full grid's best points (C 512, gamma 2) are within 0.004 CV AUC but miss
# crease edges of unusual triangulations (docs/svm.md, "The shipped model").
# Features are cached in DATASET_DIR/features (reused by
# scripts/leave-one-part-out.py). Environment: FEATURELINES (the CLI, default
# build/bin/featurelines), FEATURELINES_THREADS (default 2).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
dataset=${1:-$here/build/dataset}
out=${2:-$here/Data/featurelines-default.model}
cli=${FEATURELINES:-$here/build/bin/featurelines}
threads=${FEATURELINES_THREADS:-2}

if [ ! -x "$cli" ]; then
  echo "train-default-model: '$cli' not found: build first (scripts/build.sh) or set FEATURELINES" >&2
  exit 1
fi
if [ ! -f "$dataset/manifest.tsv" ]; then
  /usr/bin/python3 "$here/scripts/generate_dataset.py" --out "$dataset" --jobs "$threads"
fi

# The list file: MESH TRUTH GROUP, one line per manifest row, grouped by part.
list="$dataset/training.list"
awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  { printf "%s.off %s.edges %s\n", $col["name"], $col["name"], $col["part"] }' \
  "$dataset/manifest.tsv" > "$list"

exec "$cli" train --out "$out" "$list" \
  --cache "$dataset/features" \
  --group-folds --folds 5 \
  --samples-per-mesh 5000 --feature-weight 9 \
  --log2c 1:3:2 --log2g -7:-4:3 \
  --search-samples 10000 --training-samples 30000 --max-support-vectors 2500 \
  --seed 1 --threads "$threads" \
  --grid-csv "$dataset/default-model-grid.csv"
