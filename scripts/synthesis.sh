#!/usr/bin/env bash
# Scene synthesis experiments (thesis 6.5): each example scene's objects replaced by new meshes
# from ../shared/data, with `pcl_ibs synthesize`; then a table of time per new object (beside the
# thesis's 661 s for table-chair and 226 s for hook-bag) and of the results' validity, judged by
# a second method: the project's relation classifier (a PDDB model trained on generated pairs,
# as scripts/relations.sh trains it) must give each interacting pair of a result the class it
# gives the example's pair. Upright and penetration are the synthesis's own criteria (results.json
# names them); the classifier is the independent check. Results land in out/synthesis/<name>/.
# SEED=S runs the synthesis with --seed S (default 1) into out/synthesis_seedS/ instead.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data"
F="$DATA/meshes/furniture"
SCENES="$PCL_IBS_ROOT/data/scenes"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
MODEL="$OUT/relations/pddb.yml"
SEED="${SEED:-1}"
RESULTS="$OUT/synthesis"
[ "$SEED" = 1 ] || RESULTS="$OUT/synthesis_seed$SEED"
mkdir -p "$RESULTS" "$OUT/relations"

# The relation model (the one scripts/relations.sh trains; reused when it exists).
if [ ! -f "$MODEL" ]; then
  [ -f "$OUT/relations/pairs_seed1/index.json" ] ||
    timed "pair data set (seed 1)" "$TOOL" dataset pairs --output "$OUT/relations/pairs_seed1" --seed 1
  timed "relation model (PDDB)" "$TOOL" classify train "$OUT/relations/pairs_seed1" --features PDDB \
    --model "$MODEL" --overwrite
fi

experiment() { # name, example, view, synthesize options...
  local name=$1 example=$2 view=$3
  shift 3
  echo "== $name: $(basename "$example")"
  xvfb-run -a -s "-screen 0 1280x1024x24" "$TOOL" synthesize "$example" --output "$RESULTS/$name" \
    --render --view "$view" --overwrite --top 10 --seed "$SEED" --quiet "$@" || true
  "$TOOL" classify predict --model "$MODEL" "$example" --output "$RESULTS/$name/example_relations.json" \
    --overwrite --quiet >/dev/null
  for scene in "$RESULTS/$name"/result_[0-9][0-9].json; do
    [ -f "$scene" ] || continue
    "$TOOL" classify predict --model "$MODEL" "$scene" --output "${scene%.json}_relations.json" \
      --overwrite --quiet >/dev/null
  done
}

timed chair_under_desk experiment chair_under_desk "$SCENES/chair_under_desk.json" -0.6,0.5,1.2 \
  --new desk="$F/desk.obj,$F/table.obj,$F/squareTable.obj,$F/roundTable.obj,$F/coffeeTable.obj" \
  --new chair="$F/chair2.obj,$F/chair.obj,$F/stool.obj,$F/armchair2.obj"
# Hook and bag: the rack's mesh and the backpack are z up (the example's up), the bags and the
# household racks y up (data/mesh_axes.json).
H="$DATA/meshes/hanging"
HH="$DATA/meshes/household"
timed bag_on_rack experiment bag_on_rack "$SCENES/bag_on_rack.json" 0.3,-1,0.5 \
  --new rack="$H/simple_rack.obj,$HH/homedecor_coatrack.obj,$HH/homedecor_towel_rod.obj" \
  --new bag="$H/bag0_0.obj,$H/bag0_5.obj,$H/bag0_10.obj,$H/backpack_0.obj" \
  --mesh-up "$H/bag0_0.obj=0,1,0" --mesh-up "$H/bag0_5.obj=0,1,0" --mesh-up "$H/bag0_10.obj=0,1,0" \
  --mesh-up "$HH/homedecor_coatrack.obj=0,1,0" --mesh-up "$HH/homedecor_towel_rod.obj=0,1,0"
timed desk_chair_lamp experiment desk_chair_lamp "$SCENES/desk_chair_lamp.json" -0.6,0.5,1.2 \
  --new desk="$F/desk.obj,$F/table.obj,$F/squareTable.obj" \
  --new chair="$F/chair2.obj,$F/stool.obj,$F/armchair2.obj" \
  --new lamp="$F/lamp.obj,$F/plant.obj,$F/laptop.obj"

python3 "$PCL_IBS_ROOT/scripts/synthesis_table.py" "$RESULTS" chair_under_desk bag_on_rack desk_chair_lamp
