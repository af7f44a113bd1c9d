#!/usr/bin/env bash
# The honest relation benchmark with statistics (docs/relations.md, "An honest benchmark"):
#   1. one honest pair data set per data seed (real meshes from ../shared/data/meshes);
#   2. `classify report` over all of them with several split seeds: per row and test set the
#      mean accuracy and a group-bootstrap 95 % interval, PDDB vs BOX paired (McNemar), the
#      majority-class row, and the manifest (commit, seeds, grid, chosen C and gamma).
# The defaults are the size of the table in docs/relations.md; override with the variables below
# (the descriptors cost about 1.7 s a pair on 2 cores, and are cached in each data set).
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/benchmark"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
SEEDS="${BENCH_SEEDS:-21 22 23}"
COUNT="${BENCH_COUNT:-70}"
HARD="${BENCH_HARD_GROUPS:-12}"
SPLITS="${BENCH_SPLITS:-3}"
ROUNDS="${BENCH_MAX_ROUNDS:-2}"
# Samples of the opt-in layout part (features/ibs_layout.h) and its rows PDIL, PDDBL, PDDBBOX,
# PDDBLBOX; 0 gives the thesis's parts only (the table before issue 23 item 4).
LAYOUT="${BENCH_LAYOUT_SAMPLES:-500}"
mkdir -p "$OUT"

sets=()
for seed in $SEEDS; do
  dir="$OUT/honest_c${COUNT}_h${HARD}_s$seed"
  [ -f "$dir/index.json" ] ||
    "$TOOL" dataset pairs --generator honest --meshes "$DATA/meshes" --count "$COUNT" \
      --hard-groups "$HARD" --seed "$seed" --output "$dir"
  sets+=("$dir")
done
commit="$(git -C "$PCL_IBS_ROOT" rev-parse HEAD 2>/dev/null || echo unknown)"
timed benchmark "$TOOL" classify report "${sets[@]}" --splits "$SPLITS" --max-rounds "$ROUNDS" \
  --commit "$commit" --layout-samples "$LAYOUT" --output "$OUT/report" --overwrite
echo "results in $OUT/report (benchmark.md, benchmark.json)"
