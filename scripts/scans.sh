#!/usr/bin/env bash
# The scan table of docs/scans.md: support relations (X on_top_of Y, Y supports X) of a model on the
# shipped mOSD Kinect scans, scored against those their ground-truth segmentation implies (who
# rests on whom, pcl::ibs::findSupportRelations), with the thesis's way (the model trained on the
# complete generated pairs, the scan as it is) beside ours (the same model, the table's plane
# completed under and behind the objects before the IBS: --complete-support 1).
# Needs the PDDB model of scripts/relations.sh (out/relations/pddb.yml) or MODEL=path.
# Tuning was done on the mosd_learn* scans only; the mosd_test* ones are the reported figures.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data/scans"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/scans"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
MODEL="${MODEL:-${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/relations/pddb.yml}"
[ -f "$MODEL" ] || { echo "scans: no model at $MODEL (run scripts/relations.sh first)" >&2; exit 1; }
mkdir -p "$OUT"
SCANS=("$DATA"/mosd_test*.pcd)
[ "${1:-}" = "--learn" ] && SCANS=("$DATA"/mosd_learn*.pcd)

echo "== the thesis's way: complete-mesh training, the scan as it is"
"$TOOL" classify scans --model "$MODEL" "${SCANS[@]}" --label-scheme mosd \
  --output "$OUT/thesis.json" --overwrite
echo "== ours: the same model, the table's plane completed under and behind the objects"
"$TOOL" classify scans --model "$MODEL" "${SCANS[@]}" --label-scheme mosd --complete-support 1 \
  --output "$OUT/completed.json" --overwrite
echo "results in $OUT"
