#!/usr/bin/env bash
# The scan tables of docs/scan_metrics.md (summarised in docs/scans.md): support relations (X on_top_of Y, Y supports X) of a
# model on the shipped mOSD Kinect scans, with precision, recall and F1 (95 % bootstrap intervals
# over scans) beside the height rule and "every object on the table", scored against those their
# ground-truth segmentation implies (who rests on whom, pcl::ibs::findSupportRelations): the
# thesis's way (the scan as it is) beside ours (the table's plane completed under and behind the
# objects before the IBS: --complete-support 1); then ours against the 10 scans labelled by hand
# (data/scans/mosd_support_labels.json), and the 7 test scans against hand labels (those of the 5
# test scans there and of 55 and 60, data/scans/mosd_cluttered_support_labels.json). Each table
# also holds the model's claims of each pair alone, before the contact gate (support_claims.h).
# Needs the PDDB model of scripts/relations.sh (out/relations/pddb.yml) or MODEL=path.
# Tuning was done on the mosd_learn* scans only; the mosd_test* ones are the reported figures.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data/scans"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/scans"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
relations_model scans
mkdir -p "$OUT"
# The hole-size Betti rule (docs/scan_metrics.md), over the model's own value, so a model trained
# before scripts/relations.sh passed it describes the scans the same way.
RULE=(--betti-hole-ratio 6.2832)
SCANS=("$DATA"/mosd_test*.pcd)
[ "${1:-}" = "--learn" ] && SCANS=("$DATA"/mosd_learn*.pcd)

echo "== the thesis's way: complete-mesh training, the scan as it is"
"$TOOL" classify scans --model "$MODEL" "${SCANS[@]}" --label-scheme mosd "${RULE[@]}" \
  --output "$OUT/thesis.json" --overwrite
echo "== ours: the same model, the table's plane completed under and behind the objects"
"$TOOL" classify scans --model "$MODEL" "${SCANS[@]}" --label-scheme mosd --complete-support 1 \
  "${RULE[@]}" --output "$OUT/completed.json" --overwrite
echo "== ours against the hand labels (10 scans)"
LABELS="$PCL_IBS_ROOT/data/scans/mosd_support_labels.json"
HAND=()
for s in mosd_learn17 mosd_learn20 mosd_learn24 mosd_learn33 mosd_learn40 mosd_test16 mosd_test20 \
  mosd_test31 mosd_test43 mosd_test47; do HAND+=("$DATA/$s.pcd"); done
[ "${1:-}" = "--learn" ] || "$TOOL" classify scans --model "$MODEL" "${HAND[@]}" --label-scheme mosd \
  --complete-support 1 "${RULE[@]}" --labels "$LABELS" --output "$OUT/hand_labels.json" --overwrite
echo "== ours against hand labels of the 7 test scans: the 5 of the set above, 55 and 60 labelled"
echo "   for issue 23 (data/scans/mosd_cluttered_support_labels.json, a row beside the segmentation's)"
CLUTTERED="$PCL_IBS_ROOT/data/scans/mosd_cluttered_support_labels.json"
[ "${1:-}" = "--learn" ] || "$TOOL" classify scans --model "$MODEL" "$DATA"/mosd_test*.pcd --label-scheme mosd \
  --complete-support 1 "${RULE[@]}" --labels "$LABELS" --labels "$CLUTTERED" \
  --output "$OUT/test_hand_labels.json" --overwrite
echo "results in $OUT"
