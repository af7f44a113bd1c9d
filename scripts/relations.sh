#!/usr/bin/env bash
# The relationship classifier of thesis 4.1, end to end on the project's data:
#   1. two pair data sets (16 classes, 1381 pairs each): seed 1 to train, seed 2 held out;
#   2. a contact sheet of two pairs per class;
#   3. a PDDB model trained on seed 1 (5-fold hierarchical grid search);
#   4. the report: thesis tables 4.2 / 4.3 beside ours, per-class accuracy, confusion matrices,
#      and the seed-1 models scored on the seed-2 pairs;
#   5. the relations of every interacting object pair of a real Kinect scan (mosd_test43).
# Everything lands in out/relations/. Descriptors are cached in the data sets, so a second run
# takes seconds for steps 3-4 (the first computes 2 x 1381 descriptors, about 3 min on 2 cores).
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build
DATA="$PCL_IBS_ROOT/../shared/data"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/relations"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
mkdir -p "$OUT"

for seed in 1 2; do
  [ -f "$OUT/pairs_seed$seed/index.json" ] ||
    "$TOOL" dataset pairs --output "$OUT/pairs_seed$seed" --seed "$seed"
done
xvfb-run -a -s "-screen 0 1280x1024x24" "$TOOL" dataset pictures "$OUT/pairs_seed1" \
  --output "$OUT/pair_classes.png" --overwrite
"$TOOL" classify train "$OUT/pairs_seed1" --features PDDB --model "$OUT/pddb.yml" --overwrite
"$TOOL" classify report "$OUT/pairs_seed1" --test "$OUT/pairs_seed2" --output "$OUT/report" \
  --overwrite
# The scan's frame is the camera's: up is the table's normal (label 1 after mOSD relabelling).
"$TOOL" classify predict --model "$OUT/pddb.yml" "$DATA/scans/mosd_test43.pcd" \
  --label-scheme mosd --up-from 1 --output "$OUT/mosd_test43_relations.json" --overwrite
echo "results in $OUT (report/report.md, report/confusion_*.png, pair_classes.png)"
