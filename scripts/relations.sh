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
on_display 1280x1024x24 "$TOOL" dataset pictures "$OUT/pairs_seed1" \
  --output "$OUT/pair_classes.png" --overwrite
# The hole-size Betti rule (features/betti_holes.h, docs/scan_metrics.md): a hole of IBS(a, b)
# whose rim is shorter than 2 pi times its distance from the objects, or a loop through a pinch,
# is not counted in b1. It changes no Betti number of the generated pairs (each has its class's)
# and the model keeps it, so predict and scans describe scans with it.
BETTI_HOLE_RATIO=6.2832
"$TOOL" classify train "$OUT/pairs_seed1" --features PDDB --model "$OUT/pddb.yml" \
  --betti-hole-ratio "$BETTI_HOLE_RATIO" --overwrite
"$TOOL" classify report "$OUT/pairs_seed1" --test "$OUT/pairs_seed2" --output "$OUT/report" \
  --betti-hole-ratio "$BETTI_HOLE_RATIO" --overwrite
# The scan's frame is the camera's: up is the table's normal (label 1 after mOSD relabelling).
"$TOOL" classify predict --model "$OUT/pddb.yml" "$DATA/scans/mosd_test43.pcd" \
  --label-scheme mosd --up-from 1 --output "$OUT/mosd_test43_relations.json" --overwrite
echo "results in $OUT (report/report.md, report/confusion_*.png, pair_classes.png)"
