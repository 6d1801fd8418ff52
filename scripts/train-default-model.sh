#!/usr/bin/env bash
# Trains the shipped SVM model Data/featurelines-default.model (docs/svm.md):
#
#   scripts/train-default-model.sh [OUT_MODEL]
#
# Training data (docs/dataset.md), each generated first when it has no
# manifest.tsv:
#   build/training        random CAD parts (scripts/generate_training_set.py:
#                         520 parts, 2 meshes each at random densities and
#                         mesher settings, random rotation, unit and winding,
#                         clean and one noisy copy), of which the meshes of
#                         the first TRAINED_PARTS parts (rp0000, rp0001, ...;
#                         default 105, the shipped model's) are used
#   build/training-dense  with TRAIN_DENSE=1 (not the shipped model: docs/svm.md): one
#                         dense mesh (60,000 to 300,000 target edges) of
#                         each of the TRAINED_PARTS parts, clean and noisy
#                         (generate_training_set.py --dense)
#   build/realcad-train   with TRAIN_REAL_CAD=1 (the shipped model's): the
#                         real CAD models that may be trained on
#                         (../shared/cad, voron0_/voron2_ files;
#                         scripts/cad_models.py --split train)
# Nothing of the evaluation sets (the project's 19 hand-made parts, the
# evaluation-only real models) is used. Features: the invariant set (the
# Edge Feature Vector's default). The cross-validation folds are whole
# parts (all meshes and noise levels of a part in one fold), so that
# (C, gamma) are chosen for parts the model has not seen.
# Features are cached in each data folder's features/. Environment:
# FEATURELINES (the CLI, default build/bin/featurelines),
# FEATURELINES_THREADS (default 2), TRAINING_PARTS (parts generated,
# default 520), TRAINED_PARTS (default 105), TRAIN_DENSE (default 0),
# TRAIN_REAL_CAD (default 1).
# One bias for every mesh (--no-context-calibration): on held-out random
# parts the bias per mesh-context bin lowered the clean mean F1 (docs/svm.md).
# Half of each mesh's samples come from its edges of >= 10 degrees
# (--creased-share 0.5), where the hard cases are (docs/svm.md).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/Data/featurelines-default.model}
cli=${FEATURELINES:-$here/build/bin/featurelines}
threads=${FEATURELINES_THREADS:-2}
parts=${TRAINING_PARTS:-520}
trained=${TRAINED_PARTS:-105}
random=$here/build/training
dense=$here/build/training-dense
real=$here/build/realcad-train
cad=$here/../shared/cad/models

if [ ! -x "$cli" ]; then
  echo "train-default-model: '$cli' not found: build first (scripts/build.sh) or set FEATURELINES" >&2
  exit 1
fi
if [ ! -f "$random/manifest.tsv" ]; then
  /usr/bin/python3 "$here/scripts/generate_training_set.py" --out "$random" --parts "$parts" \
    --jobs "$threads"
fi
dirs=("$random")
if [ "${TRAIN_REAL_CAD:-1}" = 1 ] && [ -d "$cad" ]; then
  if [ ! -f "$real/manifest.tsv" ]; then
    /usr/bin/python3 "$here/scripts/cad_models.py" --split train --out "$real" --jobs "$threads"
  fi
  dirs+=("$real")
fi
if [ "${TRAIN_DENSE:-0}" = 1 ]; then
  if [ ! -f "$dense/manifest.tsv" ]; then
    /usr/bin/python3 "$here/scripts/generate_training_set.py" --out "$dense" --parts "$trained" \
      --dense --jobs "$threads"
  fi
  dirs+=("$dense")
fi

# The list file: MESH TRUTH GROUP, one line per manifest row, grouped by part
# (the random parts' names, rpNNNN, are those of their dense meshes too, so
# that both are in one group; the real models are voron*).
list="$here/build/training.list"
: > "$list"
for dir in "${dirs[@]}"; do
  mkdir -p "$dir/features"
  awk -F'\t' -v dir="$dir" -v trained="$trained" \
    'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $col["part"] ~ /^rp[0-9]+$/ && substr($col["part"], 3) + 0 >= trained { next }
    { printf "%s/%s.off %s/%s.edges %s\n", dir, $col["name"], dir, $col["name"], $col["part"] }' \
    "$dir/manifest.tsv" >> "$list"
done

exec "$cli" train --out "$out" "$list" \
  --cache "$here/build/training-features" \
  --group-folds --folds 5 \
  --samples-per-mesh 600 --creased-share 0.5 --feature-weight 9 \
  --log2c 1:5:2 --log2g -7:-3:2 \
  --search-samples 12000 --training-samples 30000 --max-support-vectors 3000 \
  --no-context-calibration \
  --seed 1 --threads "$threads" \
  --grid-csv "$here/build/default-model-grid.csv"
