#!/usr/bin/env bash
# The simulated-scan tables of docs/scan_metrics.md ("Simulated Kinect scans, truth by
# construction"): support relations (X on_top_of Y, Y supports X) of the shipped model on N
# simulated Kinect tabletop scans of one seed (pcl_ibs dataset scans: a table, 2-8 boxes and real
# meshes alone, stacked, side by side touching or 1-3 cm apart; generators/simulated_tabletop_scans.h),
# scored against the truth of their construction, with precision, recall and F1 per class and
# overall (95 % bootstrap intervals over scans) beside the height rule and "every object on the
# table", with the settings of scripts/scans.sh (table completed, hole-size Betti rule, level rule
# and contact gate as shipped), on two paths:
#   1. labelled: the generator's labels (mOSD's scheme), as the mOSD scans are scored;
#   2. unlabelled: the labels dropped, the pipeline's own segmentation (TabletopSegmentation, as
#      blind_scans.sh), its segments mapped onto the labelled objects (pcl_ibs dataset scans
#      --segment-truth): strict (fragments and segments that are no object rest on nothing), then
#      with their pairs left out; relations whose object has no segment are counted apart;
# then the shipped row's false claims and misses by cause (scripts/simulated_scans_causes.py).
# SEED (default 2027: the unseen seed of branch scan37; 101 and 102 were its dev seeds) and COUNT
# (default 100, the figures of docs/scan_metrics.md). Needs the PDDB model of scripts/relations.sh (out/relations/pddb.yml) or MODEL=path.
# SPLIT=on segments the unlabelled path with --split-touching on (default off, the shipped
# segmentation); its outputs go to seedS_split/, so both settings of a seed can stand side by side.
# LABELLED=0 skips the labelled path (the split changes only the unlabelled one).
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
SEED="${SEED:-2027}"
COUNT="${COUNT:-100}"
LABELLED="${LABELLED:-1}"
split_setting
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/simulated_scans/seed$SEED$SUFFIX"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
CAUSES="$PCL_IBS_ROOT/scripts/simulated_scans_causes.py"
relations_model simulated_scans
RULE=(--betti-hole-ratio 6.2832)

echo "== the scans: seed $SEED, $COUNT scans"
"$TOOL" dataset scans --output "$OUT" --count "$COUNT" --seed "$SEED" --overwrite
pcl_convert_pcd_ascii_binary "$OUT/labelled/scan_0000.pcd" "$OUT/scan_0000.ascii.pcd" 0 >/dev/null
python3 "$PCL_IBS_ROOT/scripts/label_audit/label_image.py" "$OUT/scan_0000.ascii.pcd" \
  "$OUT/scan_0000.png"
rm -f "$OUT/scan_0000.ascii.pcd"

if [ "$LABELLED" != 0 ]; then
echo "== 1. labelled: the generator's labels, truth by construction"
"$TOOL" classify scans --model "$MODEL" "$OUT"/labelled/*.pcd --label-scheme mosd \
  --complete-support 1 "${RULE[@]}" --labels "$OUT/truth.json" --output "$OUT/labelled.json" \
  --overwrite
python3 "$CAUSES" "$OUT/labelled.json" "$OUT/manifest.json"
fi

echo "== 2. unlabelled: the pipeline's own segments, mapped onto the labelled objects"
"$TOOL" dataset scans --segment-truth "$OUT" --split-touching "$SPLIT"
python3 "$PCL_IBS_ROOT/scripts/segment_split_counts.py" "$OUT/manifest.json" "$OUT/unlabelled/truth.json"
# The scans the pipeline segments (a refused scan is in truth.json's "refused", not "scans").
SCANS=()
for id in $(python3 -c "import json,sys; print(' '.join(sorted(json.load(open(sys.argv[1]))['scans'])))" \
  "$OUT/unlabelled/truth.json"); do SCANS+=("$OUT/unlabelled/$id.pcd"); done
for truth in truth truth_errors_excluded; do
  echo "== 2. unlabelled, truth $truth"
  "$TOOL" classify scans --model "$MODEL" "${SCANS[@]}" --complete-support 1 "${RULE[@]}" \
    --split-touching "$SPLIT" --labels "$OUT/unlabelled/$truth.json" --output "$OUT/unlabelled_$truth.json" --overwrite
  python3 "$CAUSES" "$OUT/unlabelled_$truth.json" "$OUT/manifest.json" "$OUT/unlabelled/$truth.json"
done
echo "results in $OUT"
