#!/usr/bin/env bash
# Character-object interaction retrieval (thesis 5.5) end to end on generated clips: generate
# (pcl_ibs motion generate: 9 classes on CMU 01_01's skeleton; SET=pooled, the default: classes
# defined by the interaction, each pooling objects and motions; SET=single: one object and one
# script a class, the earlier generator) -> describe (every clip's frames,
# keyframes; cached in clips/descriptions) -> report (similarity matrices, precision-recall per
# class, mAP with a 95 % bootstrap interval for MULTI+PFH, PFH, POS+OBJ and MULTI), and one frame
# of the first clip rendered (fig. 5.8). The measures never read the classes; only the report does.
#   scripts/motion.sh                   # pooled, seed 6067 (a development seed now), 54 clips
#   SEED=7919 scripts/motion.sh         # the seed held out until motion26's single run (ae5d201)
#   SEED=101 COUNT=36 scripts/motion.sh # a development seed of the pooled set (101 and 102)
#   SET=single SEED=4049 scripts/motion.sh  # the one-object generator's held-out seed
# The pooled set's free arms are on (motion generate's default, 0.75 per side); the figures
# before motion26 were made with hanging arms (add --free-arms 0 to the generate line).
# Results land in out/motion_SET_seedS/. About 5-15 minutes on 2 loaded cores.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
SET="${SET:-pooled}"
SEED="${SEED:-6067}"
COUNT="${COUNT:-54}"
RUN="$OUT/motion_${SET}_seed$SEED"
mkdir -p "$RUN"

[ -f "$RUN/clips/manifest.json" ] ||
  timed "generate" "$TOOL" motion generate --output "$RUN/clips" --count "$COUNT" --seed "$SEED" \
    --set "$SET" --quiet
# Incremental: descriptions cached under clips/descriptions are reused.
timed "describe + report" "$TOOL" motion report "$RUN/clips" --output "$RUN/report" --overwrite \
  --quiet | tee "$RUN/summary.txt"
timed "render" on_display 1600x1200x24 "$TOOL" motion render \
  "$RUN/clips/clip_0000.json" --frame 40 --output "$RUN/clip_0000_frame40.png" --overwrite
echo "report: $RUN/report"
