#!/usr/bin/env bash
# Indexing throughput of `pcl_ibs index add` in one process and under `mpirun -np 2`, on the
# same generated scenes (procedural box scenes, plus data/scenes/*.json with BIG=1), each run
# into a fresh index; prints seconds per run, seconds per scene and the speed-up.
#   scripts/bench_index.sh [N_SCENES=8] [SAMPLES=600]
# Each run uses --threads 1 so that the ranks, not the threads inside a scene, share the cores.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
N=${1:-8}
SAMPLES=${2:-600}
configure_and_build pcl_ibs >/dev/null
CLI="$PCL_IBS_BUILD/apps/pcl_ibs"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
python3 - "$WORK" "$N" <<'PY'
import json, sys
work, n = sys.argv[1], int(sys.argv[2])
def box(lo, hi):
    v = "".join("v %g %g %g\n" % (hi[0] if k & 1 else lo[0], hi[1] if k & 2 else lo[1],
                                  hi[2] if k & 4 else lo[2]) for k in range(8))
    return v + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n"
for i in range(n):
    s, h = 1 + 0.1 * (i % 5), 0.75
    boxes = [("table", (0, 0, 0.7), (1.2, 0.8, h)),
             ("box_a", (0.3, 0.3, h + 0.001), (0.3 + 0.25 * s, 0.55, h + 0.001 + 0.15 * s)),
             ("box_b", (0.32, 0.32, h + 0.002 + 0.15 * s), (0.3 + 0.2 * s, 0.5, h + 0.002 + 0.25 * s)),
             ("box_c", (0.9, 0.2, h + 0.001), (1.1, 0.4, h + 0.001 + 0.1 * s))]
    objects = []
    for name, lo, hi in boxes:
        mesh = "b%d_%s.obj" % (i, name)
        open("%s/%s" % (work, mesh), "w").write(box(lo, hi))
        objects.append({"name": name, "mesh": mesh})
    json.dump({"up": [0, 0, 1], "objects": objects}, open("%s/b%d.json" % (work, i), "w"))
PY
SCENES=("$WORK"/b*.json)
if [ "${BIG:-0}" = 1 ]; then
  for s in "$PCL_IBS_ROOT"/data/scenes/*.json; do cp "$s" "$WORK/"; done
  cp "$PCL_IBS_ROOT"/data/scenes/*.obj "$WORK/"
  SCENES+=("$WORK"/cup_on_table.json)
fi
ARGS=(--samples "$SAMPLES" --threads 1 --quiet)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
t() { local s=$(date +%s.%N); "$@"; echo "$(date +%s.%N) - $s" | bc; }
T1=$(t "$CLI" index add "$WORK/one.sqlite" "${SCENES[@]}" "${ARGS[@]}")
T2=$(t mpirun --oversubscribe --bind-to none -np 2 "$CLI" index add "$WORK/two.sqlite" "${SCENES[@]}" "${ARGS[@]}")
TQ=$(t sh -c '"$0" query "$1" --scene b0 --object box_b --quiet >/dev/null' "$CLI" "$WORK/one.sqlite")
n=${#SCENES[@]}
printf "scenes: %d, %s samples per object, %d cores\n" "$n" "$SAMPLES" "$(nproc)"
printf "1 process : %6.2f s  (%.2f s a scene)\n" "$T1" "$(echo "$T1 / $n" | bc -l)"
printf "2 ranks   : %6.2f s  (%.2f s a scene)\n" "$T2" "$(echo "$T2 / $n" | bc -l)"
printf "speed-up  : %.2f\n" "$(echo "$T1 / $T2" | bc -l)"
printf "query     : %6.3f s  (whole process, %d scenes indexed)\n" "$TQ" "$n"
