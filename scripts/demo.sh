#!/usr/bin/env bash
# Quick start, command 1: the main job on shipped real data. For each scene it computes the IBS
# and writes, under out/<scene>/: ibs.ply (the whole IBS) and ibs.vtk (the part near the objects,
# --min-weight; coloured by object pair; pcl_viewer opens meshes as .vtk), scene.pcd (samples
# coloured by object), summary.json, and view.png (a render).
# Open one in PCL's viewer with:
#   pcl_viewer out/<scene>/scene.pcd out/<scene>/ibs.vtk
source "$(dirname "$0")/common.sh"
timed "setup (Debian packages)" ensure_packages
# Only what the demo runs: the command-line tool and the libraries under it (no tests, benchmarks).
timed "build (pcl_ibs tool)" configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
[ -d "$DATA" ] || { echo "demo: error: shared data not found at $DATA" >&2; exit 1; }

run_scene() { # name, render options (one word-split string), scene, extra compute options...
  local name=$1 render_options=$2 scene=$3
  shift 3
  mkdir -p "$OUT/$name"
  echo "== $name: $scene"
  "$TOOL" compute "$scene" --output "$OUT/$name/ibs.ply" --output "$OUT/$name/ibs.vtk" \
    --scene-cloud "$OUT/$name/scene.pcd" --summary "$OUT/$name/summary.json" --overwrite "$@"
  # shellcheck disable=SC2086 # the render options are several words
  on_display 1280x1024x24 "$TOOL" render "$scene" --ibs "$OUT/$name/ibs.ply" \
    --output "$OUT/$name/view.png" --overwrite $render_options
  python3 - "$OUT/$name/summary.json" <<'PY' 2>/dev/null || true
import json, sys
s = json.load(open(sys.argv[1]))
b = s["betti"]; r = s["refinement"]
print(f"   objects {len(s['objects'])}, polygons {s['ibs']['polygons']}, betti ({b['b0']},{b['b1']},{b['b2']}),"
      f" refinement {r['rounds']} rounds / {r['penetrations_left']} left, total {s['timings_ms']['total']:.0f} ms")
PY
}

# Kinect tabletop scan with per-object labels (mOSD scheme: table parts -> 1, objects label/10);
# the scan's frame is the camera's (y down).
timed mosd_test43 run_scene mosd_test43 "--label-scheme mosd --up 0,-1,0 --view 0.3,-0.8,-1" \
  "$DATA/scans/mosd_test43.pcd" --label-scheme mosd
# Unlabelled stereo scan: segmented into the table plane and the clusters on it (up: the table's
# normal), seen from low down, as the stereo camera saw it.
timed table_mug run_scene table_mug "--view 0,-0.3,-1" "$DATA/scans/table_scene_mug_stereo_textured.pcd"
# Furniture meshes: a chair tucked under a desk (Y up), seen from the front left.
timed chair_under_desk run_scene chair_under_desk "--view -0.6,0.5,1.2" "$PCL_IBS_ROOT/data/scenes/chair_under_desk.json" \
  --samples 4000
# A cup resting on a table (meshes, in contact): the cut through both shows the IBS of the
# thesis's method (no refinement) pass through the table, and the refined one stay out of both.
mkdir -p "$OUT/cup_on_table"
echo "== cup_on_table: cross-sections before and after refinement"
sections() {
  for rounds in 0 8; do
    "$TOOL" section "$PCL_IBS_ROOT/data/scenes/cup_on_table.json" --normal y --at -0.02 \
      --window -0.03,-0.03,0.13,0.12 --size 700 --refine-rounds "$rounds" --overwrite --quiet \
      --title "refine-rounds $rounds" --output "$OUT/cup_on_table/section_rounds_$rounds.png"
  done
}
timed cup_on_table sections
# The shape coverage feature (thesis 6.3) of the open space around a mesh (the chair, Y up) and
# around one object of the Kinect scan (its points; the camera frame is y down), with renders
# of a section coloured by the first three values, and the chair's convergence with the ray
# grid's bandwidth (thesis fig. 6.12).
mkdir -p "$OUT/scf"
echo "== scf: chair.obj (mesh), mosd_test43 object 2 (scan points)"
scf_demo() {
  on_display 1280x1024x24 "$TOOL" scf "$DATA/meshes/furniture/chair.obj" \
    --pole 0,1,0 --open-space 20000 --output "$OUT/scf/chair.pcd" --summary "$OUT/scf/chair.json" \
    --render "$OUT/scf/chair.png" --overwrite --quiet
  on_display 1280x1024x24 "$TOOL" scf "$DATA/scans/mosd_test43.pcd" \
    --label-scheme mosd --object 2 --pole 0,-1,0 --open-space 8000 --output "$OUT/scf/scan_object.pcd" \
    --summary "$OUT/scf/scan_object.json" --render "$OUT/scf/scan_object.png" --overwrite --quiet
  "$TOOL" scf-bands "$DATA/meshes/furniture/chair.obj" --pole 0,1,0 --open-space 2000 \
    --output "$OUT/scf/bands_chair.png" --summary "$OUT/scf/bands_chair.json" --overwrite --quiet
  "$TOOL" scf-bands "$DATA/meshes/furniture/plant.obj" --pole 0,1,0 --open-space 2000 \
    --output "$OUT/scf/bands_plant.png" --summary "$OUT/scf/bands_plant.json" --overwrite --quiet
  python3 - "$OUT/scf" <<'PY' 2>/dev/null || true
import json, sys
for name in ("chair", "scan_object"):
    s = json.load(open(f"{sys.argv[1]}/{name}.json"))
    t = s["timings_ms"]
    print(f"   {name}: {s['points']} points x {s['rays_per_point']} rays, cast {t['cast']:.0f} ms, "
          f"transform {t['transform']:.0f} ms, {1000 * (t['cast'] + t['transform']) / s['points']:.1f} us/point")
for name in ("chair", "plant"):
    b = json.load(open(f"{sys.argv[1]}/bands_{name}.json"))
    row = next(r for r in b["bandwidths"] if r["bands"] == 10)
    print(f"   {name}: B = 10 vs B = 40: worst dimension {max(row['mean_abs_difference']):.4f} "
          f"({100 * row['worst_relative_to_range']:.1f} % of the value range {b['value_range']:.2f})")
PY
}
timed scf scf_demo
echo "results in $OUT"
