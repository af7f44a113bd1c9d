#!/usr/bin/env bash
# Scene hierarchies and relationship-based retrieval (thesis 4.2-4.3) end to end, on generated
# indoor scenes: generate (pcl_ibs dataset scenes) -> index (IBS, hierarchy, profiles per scene;
# SQLite) -> a hierarchy picture -> a query -> the precision-recall report by ground-truth role
# (IBS at depths 1-3 beside the DIS and BOX baselines), and the hierarchy of every shipped mOSD
# scan with its picture. The method never reads roles.json; only the report does.
#   scripts/retrieval.sh                 # seed 409 (the ninth pass's unseen seed), 6 scenes
#   SIBLINGS=1 scripts/retrieval.sh      # also --local-profile siblings (the default before the
#                                        # eighth pass, when neighbours became the default)
#   SCALE=0.7,1.4 scripts/retrieval.sh   # scenes with every furniture group scaled by 0.7-1.4
#                                        # (dataset scenes --group-scale; out/retrieval_seedS_scaled)
#   SIZES=narrow scripts/retrieval.sh    # the earlier generator's narrow furniture sizes (the
#                                        # default before the ninth pass; out/retrieval_seedS_narrow)
#   SEED=23 scripts/retrieval.sh         # a development seed (1-7, 23, 41, 59, 83, 131, 173, 211,
#                                        # 307 and 409 were looked at; 409 was the ninth pass's unseen seed)
# `index add` prints each room's gamma over tau (appendix C) and their mean; the hierarchies
# below print it again from `pcl_ibs hierarchy`'s own IBS.
# Results land in out/retrieval_seedS/ and out/hierarchy_scans/.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build pcl_ibs
DATA="$PCL_IBS_ROOT/../shared/data"
OUT="${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}"
TOOL="$PCL_IBS_BUILD/apps/pcl_ibs"
SEED="${SEED:-409}"
COUNT="${COUNT:-6}"
RUN="$OUT/retrieval_seed$SEED${SCALE:+_scaled}${SIZES:+_$SIZES}"
SCALE_OPTION=()
[ -n "${SCALE:-}" ] && SCALE_OPTION=(--group-scale "$SCALE")
[ -n "${SIZES:-}" ] && SCALE_OPTION+=(--furniture-sizes "$SIZES")
# The strips used to die with "bad X server connection" at the second strip (Xvfb's reset
# between render windows: common.sh on_display); one window a strip
# (visualization/src/retrieval_strip.cpp) and Mesa's software GL stay.
SHOW() { LIBGL_ALWAYS_SOFTWARE=1 on_display 1600x1200x24 "$@"; }
mkdir -p "$RUN"

# Scenes of an earlier run are reused only if they are of the same generator: roles.json
# records furniture_sizes since the varied sizes came in (files without it are narrow).
if [ -f "$RUN/scenes/roles.json" ]; then
  MADE=$(grep -o '"furniture_sizes": *"[a-z]*"' "$RUN/scenes/roles.json" | grep -o '[a-z]*"$' | tr -d '"' || true)
  [ "${MADE:-narrow}" = "${SIZES:-varied}" ] || {
    echo "retrieval: $RUN/scenes is of another generator (furniture sizes ${MADE:-narrow}); move it aside" >&2
    exit 1
  }
fi
[ -f "$RUN/scenes/roles.json" ] ||
  timed "scenes" "$TOOL" dataset scenes --output "$RUN/scenes" --count "$COUNT" --seed "$SEED" \
    --max-objects 40 "${SCALE_OPTION[@]}" --quiet
# Incremental: a scene already indexed with the same files is skipped.
timed "index" "$TOOL" index add "$RUN/index.sqlite" "$RUN"/scenes/scene_*.json
"$TOOL" index list "$RUN/index.sqlite"
timed "hierarchy picture" SHOW "$TOOL" hierarchy "$RUN/scenes/scene_0000.json" \
  --output "$RUN/hierarchy_scene_0000.json" --picture "$RUN/hierarchy_scene_0000.png" \
  --overwrite --quiet
first_object=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['objects'][0]['name'])" \
  "$RUN/scenes/scene_0000.json")
timed "query" "$TOOL" query "$RUN/index.sqlite" --scene scene_0000 --object "$first_object" \
  --top 10 --output "$RUN/query.json" --overwrite
timed "report" SHOW "$TOOL" retrieval report "$RUN/index.sqlite" \
  --roles "$RUN/scenes/roles.json" --output "$RUN/report" --overwrite --strips
cat "$RUN/report/report.md"
# The same index under the thesis's kernel and weights (p = 1; a, b, c = 0.1, 0.4, 0.5), beside
# the defaults above (p = 16, inverse-variance weights; docs/hierarchy_and_retrieval.md).
timed "report (thesis kernel and weights)" "$TOOL" retrieval report "$RUN/index.sqlite" \
  --roles "$RUN/scenes/roles.json" --output "$RUN/report_thesis" --overwrite --kernel-power 1 \
  --weights fixed
cat "$RUN/report_thesis/report.md"
# SIBLINGS=1: the same scenes indexed with the depth-1 profile of the communities that joined
# each object first (fig. 4.5; the default until the eighth pass), and its report.
if [ "${SIBLINGS:-0}" = 1 ]; then
  timed "index (siblings)" "$TOOL" index add "$RUN/index_siblings.sqlite" \
    "$RUN"/scenes/scene_*.json --local-profile siblings
  timed "report (siblings)" "$TOOL" retrieval report "$RUN/index_siblings.sqlite" \
    --roles "$RUN/scenes/roles.json" --output "$RUN/report_siblings" --overwrite
  cat "$RUN/report_siblings/report.md"
fi

# Stability of the hierarchies over tau (appendix C) on every generated scene, and the hierarchy
# of every mOSD scan (objects as their labelled points; the Kinect's -y is up) with its picture.
mkdir -p "$RUN/hierarchies" "$OUT/hierarchy_scans"
for scene in "$RUN"/scenes/scene_*.json; do
  "$TOOL" hierarchy "$scene" --output "$RUN/hierarchies/$(basename "$scene")" --overwrite --quiet ||
    echo "hierarchy of $scene failed" >&2
done
for scan in "$DATA"/scans/mosd_*.pcd; do
  name=$(basename "$scan" .pcd)
  SHOW "$TOOL" hierarchy "$scan" --label-scheme mosd --up 0,-1,0 --view 0.3,-0.8,-1 \
    --output "$OUT/hierarchy_scans/$name.json" --picture "$OUT/hierarchy_scans/$name.png" \
    --overwrite --quiet || echo "hierarchy of $name failed" >&2
done
python3 - "$RUN/hierarchies" "$OUT/hierarchy_scans" <<'PY'
import glob, json, os, sys
for folder in sys.argv[1:]:
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
        h = json.load(open(path))
        s = h["stability"]
        groups = [sorted((len(n["members"]) for n in l["nodes"] if len(n["members"]) > 1), reverse=True)
                  for l in h["levels"]]
        rows.append((s["mean"], s["minimum"]))
        print("%-16s %2d objects, %d levels, group sizes by level %s, gamma mean %s min %s" % (
            os.path.basename(path)[:-5], len(h["objects"]), len(h["levels"]), groups[1:-1],
            s["mean"], s["minimum"]))
    defined = [r for r in rows if r[0] is not None]
    if defined:
        print("%s: gamma over tau 0.1..0.5, mean over scenes %.3f, lowest %.3f (%d of %d defined; "
              "thesis: 0.989 / 0.779)" % (folder, sum(r[0] for r in defined) / len(defined),
                                          min(r[1] for r in defined), len(defined), len(rows)))
PY
echo "results in $RUN and $OUT/hierarchy_scans"
