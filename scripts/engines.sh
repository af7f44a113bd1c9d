#!/usr/bin/env bash
# The demo's IBS computations (scripts/demo.sh) on both Voronoi engines, side by side (issue 20:
# what moves between the default, CGAL, and Qhull; docs/speed.md). Per scene and engine: polygons, area, Betti
# numbers, refinement rounds, penetrations first -> left, and per object pair its Betti numbers
# and area. Outputs (summaries) land in out/engines/<scene>_<engine>.json.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/engines"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
mkdir -p "$OUT"

run() { # name, scene, compute options...
  local name=$1 scene=$2
  shift 2
  for engine in qhull cgal; do
    PCL_IBS_VORONOI_ENGINE=$engine "$TOOL" compute "$scene" --output "$OUT/${name}_$engine.ply" \
      --summary "$OUT/${name}_$engine.json" --overwrite --quiet "$@" >/dev/null
  done
  python3 - "$name" "$OUT/${name}_qhull.json" "$OUT/${name}_cgal.json" <<'PY'
import json, sys
name, files = sys.argv[1], sys.argv[2:]
summaries = [json.load(open(f)) for f in files]
for engine, s in zip(("qhull", "cgal"), summaries):
    b, r = s["betti"], s["refinement"]
    print(f"{name:17s} {engine:5s} polygons {s['ibs']['polygons']:6d}  area {s['ibs']['area']:9.4f}"
          f"  betti ({b['b0']},{b['b1']},{b['b2']})  rounds {r['rounds']}"
          f"  penetrations {r['penetrations_initial']} -> {r['penetrations_left']}"
          f"  inside {r['inside_solid_left']}  ibs {s['timings_ms']['ibs']:.0f} ms")
pairs = [{(p["a"], p["b"]): p for p in s["pairs"]} for s in summaries]
moved = 0
for key in sorted(set(pairs[0]) | set(pairs[1])):
    q, c = pairs[0].get(key), pairs[1].get(key)
    bq = tuple(q["betti"].values()) if q else None
    bc = tuple(c["betti"].values()) if c else None
    if bq != bc:
        moved += 1
        print(f"  pair {key[0]}-{key[1]}: betti qhull {bq} cgal {bc}")
print(f"  {len(pairs[0])} pairs on qhull, {len(pairs[1])} on cgal, {moved} with other Betti numbers")
PY
}

run mosd_test43 "$DATA/scans/mosd_test43.pcd" --label-scheme mosd
run table_mug "$DATA/scans/table_scene_mug_stereo_textured.pcd"
run chair_under_desk "$PCL_IBS_ROOT/data/scenes/chair_under_desk.json" --samples 4000
run cup_on_table "$PCL_IBS_ROOT/data/scenes/cup_on_table.json"
