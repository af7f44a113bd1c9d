#!/usr/bin/env bash
# The row "blind labels, scans never used" of docs/scan_metrics.md: support relations on the three
# shipped scans no scan-metric work had used (PCL's test scans office1,
# table_scene_mug_stereo_textured, milk_cartoon_all_small_clorox: unlabelled), scored against
# labels made by hand before any classifier ran on them (data/scans/blind_support_labels.json;
# blind_support_labels_errors_excluded.json leaves out the pairs of segments that are
# segmentation errors). Protocol, in this order:
#   1. the segments the pipeline makes of each scan (pcl_ibs segment) and their pictures, the
#      evidence the labels were made from (out/blind/*.segments.png, *.segments.pcd);
#   2. classify scans with the shipped model (scripts/relations.sh), the table completed and the
#      hole-size Betti rule as scripts/scans.sh runs it, the level rule on (the default) and off;
#      each table holds the model's rows beside the height rule and "all on the table".
# Needs the PDDB model of scripts/relations.sh (out/relations/pddb.yml) or MODEL=path.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data/scans"
# SPLIT=on is refused: the blind labels (data/scans/blind_support_labels*.json) name the
# segments of the unsplit segmentation, and a split renumbers every segment, so the claims would
# be scored against other objects.
split_setting
[ "$SPLIT" = off ] || { echo "blind_scans: the blind labels are of the unsplit segments; SPLIT=on cannot be scored" >&2; exit 1; }
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/blind$SUFFIX"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
AUDIT="$PCL_IBS_ROOT/scripts/label_audit"
relations_model blind_scans
mkdir -p "$OUT"
NAMES=(office1 table_scene_mug_stereo_textured milk_cartoon_all_small_clorox)
SCANS=()
echo "== 1. the segments (no IBS, no classifier) and their pictures"
for s in "${NAMES[@]}"; do
  SCANS+=("$DATA/$s.pcd")
  "$TOOL" segment "$DATA/$s.pcd" --output "$OUT/$s.segments.pcd" --summary "$OUT/$s.segments.json" \
    --split-touching "$SPLIT" --overwrite --quiet
  pcl_convert_pcd_ascii_binary "$DATA/$s.pcd" "$OUT/$s.ascii.pcd" 0 >/dev/null
  pcl_convert_pcd_ascii_binary "$OUT/$s.segments.pcd" "$OUT/$s.segments.ascii.pcd" 0 >/dev/null
  SEGMENTS="$OUT/$s.segments.ascii.pcd" python3 "$AUDIT/label_image.py" "$OUT/$s.ascii.pcd" \
    "$OUT/$s.segments.png"
done
echo "== 2. classify scans against the blind labels"
RULE=(--betti-hole-ratio 6.2832)
for truth in blind_support_labels blind_support_labels_errors_excluded; do
  for level in on off; do
    echo "== truth $truth, level rule $level"
    "$TOOL" classify scans --model "$MODEL" "${SCANS[@]}" --complete-support 1 "${RULE[@]}" \
      --level-rule "$level" --split-touching "$SPLIT" --labels "$PCL_IBS_ROOT/data/scans/$truth.json" \
      --output "$OUT/${truth}_level_$level.json" --overwrite
  done
done
echo "results in $OUT"
