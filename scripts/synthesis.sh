#!/usr/bin/env bash
# Scene synthesis experiments (thesis 6.5): each example scene's objects replaced by new meshes
# from ../shared/data, with `pcl_ibs synthesize`; then a table of time per new object (beside the
# thesis's 661 s for table-chair and 226 s for hook-bag) and of the results' validity, judged by
# a second method: the project's relation classifier (a PDDB model trained on generated pairs,
# as scripts/relations.sh trains it) must give each interacting pair of a result the class it
# gives the example's pair. Upright and penetration are the synthesis's own criteria (results.json
# names them); the classifier is the independent check. Results land in out/synthesis/<name>/.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data"
F="$DATA/meshes/furniture"
SCENES="$PCL_IBS_ROOT/data/scenes"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
MODEL="$OUT/relations/pddb.yml"
mkdir -p "$OUT/synthesis" "$OUT/relations"

# The relation model (the one scripts/relations.sh trains; reused when it exists).
if [ ! -f "$MODEL" ]; then
  [ -f "$OUT/relations/pairs_seed1/index.json" ] ||
    timed "pair data set (seed 1)" "$TOOL" dataset pairs --output "$OUT/relations/pairs_seed1" --seed 1
  timed "relation model (PDDB)" "$TOOL" classify train "$OUT/relations/pairs_seed1" --features PDDB \
    --model "$MODEL" --overwrite
fi

experiment() { # name, example, synthesize options...
  local name=$1 example=$2
  shift 2
  echo "== $name: $(basename "$example")"
  xvfb-run -a -s "-screen 0 1280x1024x24" "$TOOL" synthesize "$example" --output "$OUT/synthesis/$name" \
    --render --overwrite --top 10 "$@" || true
  "$TOOL" classify predict --model "$MODEL" "$example" --output "$OUT/synthesis/$name/example_relations.json" \
    --overwrite --quiet
  for scene in "$OUT/synthesis/$name"/result_*.json; do
    [ -f "$scene" ] || continue
    "$TOOL" classify predict --model "$MODEL" "$scene" --output "${scene%.json}_relations.json" \
      --overwrite --quiet
  done
}

timed chair_under_desk experiment chair_under_desk "$SCENES/chair_under_desk.json" \
  --new desk="$F/desk.obj,$F/table.obj,$F/squareTable.obj,$F/roundTable.obj,$F/coffeeTable.obj" \
  --new chair="$F/chair2.obj,$F/chair.obj,$F/stool.obj,$F/armchair2.obj"
timed desk_chair_lamp experiment desk_chair_lamp "$SCENES/desk_chair_lamp.json" \
  --new desk="$F/desk.obj,$F/table.obj,$F/squareTable.obj" \
  --new chair="$F/chair2.obj,$F/stool.obj,$F/armchair2.obj" \
  --new lamp="$F/lamp.obj,$F/plant.obj,$F/laptop.obj"

python3 "$PCL_IBS_ROOT/scripts/synthesis_table.py" "$OUT/synthesis" chair_under_desk desk_chair_lamp
