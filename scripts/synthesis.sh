#!/usr/bin/env bash
# Scene synthesis experiments (thesis 6.5): each example scene's objects replaced by new meshes
# from ../shared/data, with `pcl_ibs synthesize`; then a table of time per new object (beside the
# thesis's 661 s for table-chair and 226 s for hook-bag) and of the results' validity, judged by
# a second method: the project's relation classifier (a PDDB model trained on generated pairs,
# as scripts/relations.sh trains it) must give each interacting pair of a result the class it
# gives the example's pair. Upright and penetration are the synthesis's own criteria (results.json
# names them); the classifier is a second check, and `pcl_ibs oracle` a third that uses no IBS at
# all (one floor, no penetration, the seat under the top, the handle round the peg, contact and
# centre of mass over the support: synthesis/placement_oracle.h), written into results.json.
# chair_under_desk_household was held out (its meshes, ../shared/data/meshes/household, are not
# the example's own) until issue 22's second pass looked at its results and changed the open
# space of open meshes because of them: it is a dev set now; the generated shapes' unseen seeds
# are the held-out evidence (docs/synthesis.md). Results land in out/synthesis/<name>/.
# SEED=S runs the synthesis with --seed S (default 1) into out/synthesis_seedS/ instead.
# SYNTHESIZE_OPTIONS="..." is passed to every `pcl_ibs synthesize` (e.g. --free-height, the thesis's
# free fit, to compare). CLASSIFIER=0 skips the relation classifier (its model's training and its table): the oracle only.
# ONLY="NAME ..." runs only these experiments (e.g. ONLY=scan_box_on_box, the Kinect scan's).
# RENDER=0 skips the pictures.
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
CLASSIFIER="${CLASSIFIER:-1}"
RESULTS="$OUT/synthesis"
[ "$SEED" = 1 ] || RESULTS="$OUT/synthesis_seed$SEED"
mkdir -p "$RESULTS" "$OUT/relations"

# The relation model (the one scripts/relations.sh trains; reused when it exists).
if [ "$CLASSIFIER" != 0 ] && [ ! -f "$MODEL" ]; then
  [ -f "$OUT/relations/pairs_seed1/index.json" ] ||
    timed "pair data set (seed 1)" "$TOOL" dataset pairs --output "$OUT/relations/pairs_seed1" --seed 1
  timed "relation model (PDDB)" "$TOOL" classify train "$OUT/relations/pairs_seed1" --features PDDB \
    --model "$MODEL" --overwrite
fi

# RENDER=0 writes no pictures (the results, their scenes and the oracle's verdicts are the same).
render=--render
[ "${RENDER:-1}" != 0 ] || render=
experiment() { # name, example, view, oracle relations (A,B=REL, space-separated), synthesize options...
  local name=$1 example=$2 view=$3 relations=$4
  shift 4
  [ -z "${ONLY:-}" ] || [[ " $ONLY " == *" $name "* ]] || return 0
  echo "== $name: $(basename "$example")"
  # Pictures need an X server (common.sh on_display); without them none is started.
  local show=()
  [ -z "${render}" ] || show=(on_display 1280x1024x24)
  rm -f "$RESULTS/$name/results.json"
  "${show[@]}" "$TOOL" synthesize "$example" --output "$RESULTS/$name" \
    ${render} --view "$view" --overwrite --top 10 --seed "$SEED" --quiet ${SYNTHESIZE_OPTIONS:-} "$@" ||
    true
  [ -f "$RESULTS/$name/results.json" ] || return 0
  local r oracle=()
  for r in $relations; do oracle+=(--relation "$r"); done
  "$TOOL" oracle "$RESULTS/$name" "${oracle[@]}"
  [ "$CLASSIFIER" != 0 ] || return 0
  # A scan's example is classified as the synthesis saw it (its seen surfaces and the table).
  [ ! -f "$RESULTS/$name/example.json" ] || example="$RESULTS/$name/example.json"
  "$TOOL" classify predict --model "$MODEL" "$example" --output "$RESULTS/$name/example_relations.json" \
    --overwrite --quiet >/dev/null
  for scene in "$RESULTS/$name"/result_[0-9][0-9].json; do
    [ -f "$scene" ] || continue
    "$TOOL" classify predict --model "$MODEL" "$scene" --output "${scene%.json}_relations.json" \
      --overwrite --quiet >/dev/null
  done
}

timed chair_under_desk experiment chair_under_desk "$SCENES/chair_under_desk.json" -0.6,0.5,1.2 \
  "chair,desk=tucked_under" \
  --new desk="$F/desk.obj,$F/table.obj,$F/squareTable.obj,$F/roundTable.obj,$F/coffeeTable.obj" \
  --new chair="$F/chair2.obj,$F/chair.obj,$F/stool.obj,$F/armchair2.obj"
# Hook and bag: the rack's mesh and the backpack are z up (the example's up), the bags and the
# household racks y up (data/mesh_axes.json).
H="$DATA/meshes/hanging"
HH="$DATA/meshes/household"
timed bag_on_rack experiment bag_on_rack "$SCENES/bag_on_rack.json" 0.3,-1,0.5 "bag,rack=hanging_on" \
  --new rack="$H/simple_rack.obj,$HH/homedecor_coatrack.obj,$HH/homedecor_towel_rod.obj" \
  --new bag="$H/bag0_0.obj,$H/bag0_5.obj,$H/bag0_10.obj,$H/backpack_0.obj" \
  --mesh-up "$H/bag0_0.obj=0,1,0" --mesh-up "$H/bag0_5.obj=0,1,0" --mesh-up "$H/bag0_10.obj=0,1,0" \
  --mesh-up "$HH/homedecor_coatrack.obj=0,1,0" --mesh-up "$HH/homedecor_towel_rod.obj=0,1,0"
timed desk_chair_lamp experiment desk_chair_lamp "$SCENES/desk_chair_lamp.json" -0.6,0.5,1.2 \
  "chair,desk=tucked_under lamp,desk=on_top_of" \
  --new desk="$F/desk.obj,$F/table.obj,$F/squareTable.obj" \
  --new chair="$F/chair2.obj,$F/stool.obj,$F/armchair2.obj" \
  --new lamp="$F/lamp.obj,$F/plant.obj,$F/laptop.obj"
# Household desks and chairs (the kitchen chair is z up), none the example's own (dev: looked at).
timed chair_under_desk_household experiment chair_under_desk_household \
  "$SCENES/chair_under_desk.json" -0.6,0.5,1.2 "chair,desk=tucked_under" \
  --new desk="$HH/homedecor_desk.obj,$HH/homedecor_table_small_square.obj" \
  --new chair="$HH/homedecor_kitchen_chair.obj,$HH/homedecor_office_chair_basic.obj" \
  --mesh-up "$HH/homedecor_kitchen_chair.obj=0,0,1"

# New shapes nobody tuned on: `pcl_ibs dataset furniture` with the run's seed (so each seed
# offers other desks, chairs, lamps, racks and bags), each in its own unit (m, cm or mm), yaw,
# offset and up axis (generators/furniture_set.h), each kept at its real size (--size real: its
# unit guessed from its height among mm, cm, m; docs/synthesis.md "New shapes"). Seeds 1-5 were
# used while the synthesis was tuned; the others are held out (11-15 reported).
FURNITURE="$RESULTS/furniture"
if [ -z "${ONLY:-}" ] || [[ "$ONLY" == *_generated* ]]; then
  "$TOOL" dataset furniture --output "$FURNITURE" --seed "$SEED" --overwrite --quiet
fi
# shapes KIND [N]: --new-ready "file,file,..." of the first N shapes of KIND, and their --mesh-up.
shapes() {
  python3 - "$FURNITURE/manifest.json" "$1" "${2:-1000}" <<'PY'
import json, os, sys
m = json.load(open(sys.argv[1]))
dir, kind, n = os.path.dirname(sys.argv[1]), sys.argv[2], int(sys.argv[3])
chosen = [s for s in m["shapes"] if s["kind"] == kind][:n]
print(",".join(os.path.join(dir, s["file"]) for s in chosen))
for s in chosen:
    print("--mesh-up=%s=%s" % (os.path.join(dir, s["file"]), ",".join("%g" % u for u in s["up"])))
PY
}
new_of() { # NAME KIND [N]: --new NAME=files and the files' --mesh-up options, one a line
  local lines
  mapfile -t lines < <(shapes "$2" "${3:-1000}")
  printf '%s\n' --new "$1=${lines[0]}"
  local l
  for l in "${lines[@]:1}"; do printf '%s\n' --mesh-up "${l#--mesh-up=}"; done
}
if [ -f "$FURNITURE/manifest.json" ]; then
  mapfile -t args < <(new_of desk desk; new_of chair chair)
  timed chair_under_desk_generated experiment chair_under_desk_generated \
    "$SCENES/chair_under_desk.json" -0.6,0.5,1.2 "chair,desk=tucked_under" --size real "${args[@]}"
  mapfile -t args < <(new_of rack rack; new_of bag bag)
  timed bag_on_rack_generated experiment bag_on_rack_generated "$SCENES/bag_on_rack.json" \
    0.3,-1,0.5 "bag,rack=hanging_on" --size real "${args[@]}"
  mapfile -t args < <(new_of desk desk 3; new_of chair chair 3; new_of lamp lamp 3)
  timed desk_chair_lamp_generated experiment desk_chair_lamp_generated \
    "$SCENES/desk_chair_lamp.json" -0.6,0.5,1.2 "chair,desk=tucked_under lamp,desk=on_top_of" \
    --size real "${args[@]}"
fi

# From a Kinect scan (synthesis/scan_example.h): mOSD test16's box (label 30, "top") on a box
# (label 20, "bottom") on the table (label 1, the floor); the new objects are boxes of other
# proportions (metres, z up), written here as OBJ files. Oracle: each new top box on the new
# bottom box, each new bottom box on the scan's table.
BOXES="$RESULTS/scan_boxes"
mkdir -p "$BOXES"
box_obj() { # FILE X Y Z: a box X x Y x Z metres standing on z = 0, centred on the z axis
  awk -v x="$2" -v y="$3" -v z="$4" 'BEGIN {
    for (i = 0; i < 8; ++i)
      printf "v %g %g %g\n", (i % 2 ? x : -x) / 2, (int(i / 2) % 2 ? y : -y) / 2, (i >= 4 ? z : 0)
    print "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6" }' >"$1"
}
box_obj "$BOXES/top_10x8x16.obj" 0.10 0.08 0.16
box_obj "$BOXES/top_14x6x22.obj" 0.14 0.06 0.22
box_obj "$BOXES/top_8x8x8.obj" 0.08 0.08 0.08
box_obj "$BOXES/bottom_30x20x8.obj" 0.30 0.20 0.08
box_obj "$BOXES/bottom_40x30x5.obj" 0.40 0.30 0.05
box_obj "$BOXES/bottom_24x24x12.obj" 0.24 0.24 0.12
ups=()
for f in "$BOXES"/*.obj; do ups+=(--mesh-up "$f=0,0,1"); done
timed scan_box_on_box experiment scan_box_on_box "$DATA/scans/mosd_test16.pcd" 0.7,0.1,-1 \
  "top,bottom=on_top_of bottom,table=on_top_of" \
  --scan-object top=3 --scan-object bottom=2 --support 1 --label-scheme mosd \
  --new top="$BOXES/top_10x8x16.obj,$BOXES/top_14x6x22.obj,$BOXES/top_8x8x8.obj" \
  --new bottom="$BOXES/bottom_30x20x8.obj,$BOXES/bottom_40x30x5.obj,$BOXES/bottom_24x24x12.obj" \
  "${ups[@]}"
# The same example with the new objects also scans: the boxes of the other stacked-box scans
# (mosd_learn17/20/24: label 20 on the table, label 30 on it), each its convex hull, its open
# space sampled only where its own scan saw free space.
S="$DATA/scans"
timed scan_box_on_box_scans experiment scan_box_on_box_scans "$S/mosd_test16.pcd" 0.7,0.1,-1 \
  "top,bottom=on_top_of bottom,table=on_top_of" \
  --scan-object top=3 --scan-object bottom=2 --support 1 --label-scheme mosd \
  --new top="$S/mosd_learn17.pcd:3,$S/mosd_learn20.pcd:3,$S/mosd_learn24.pcd:3" \
  --new bottom="$S/mosd_learn17.pcd:2,$S/mosd_learn20.pcd:2,$S/mosd_learn24.pcd:2"

if [ "$CLASSIFIER" != 0 ]; then
  python3 "$PCL_IBS_ROOT/scripts/synthesis_table.py" "$RESULTS" chair_under_desk bag_on_rack desk_chair_lamp
  echo
fi
python3 "$PCL_IBS_ROOT/scripts/synthesis_table.py" --oracle "$OUT" chair_under_desk bag_on_rack \
  desk_chair_lamp chair_under_desk_household chair_under_desk_generated bag_on_rack_generated \
  desk_chair_lamp_generated scan_box_on_box scan_box_on_box_scans
