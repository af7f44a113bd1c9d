#!/usr/bin/env bash
# Builds a benchmark (Release, ./build) and runs it: 5 repetitions, median aggregates, and its
# ratio table against the baselines of the same run at the end.
#   scripts/bench.sh                      # IBS vs bare Qhull Delaunay
#   scripts/bench.sh features             # descriptor extraction per pair
#   scripts/bench.sh classifier           # grid search vs OpenCV trainAuto (3 repetitions)
#   scripts/bench.sh scf                  # SCF per query point vs rtcIntersect1 per ray
#   scripts/bench.sh registration         # geometric hashing vs RANSAC on triplets
#   scripts/bench.sh registration_real    # hashing vs PCL's SAC on FPFH of each cloud (1 pass)
#   scripts/bench.sh synthesis            # one new object matched to one side of an example IBS
#   scripts/bench.sh retrieval            # hierarchy and profiles vs the scene IBS; a query vs 1000 scenes
#   scripts/bench.sh motion               # the per-frame IBS stream vs from scratch (~15 min on 2 idle cores)
# Extra arguments go to the benchmark, e.g.
#   scripts/bench.sh ibs --benchmark_filter=2obj
#   scripts/bench.sh ibs --benchmark_out=bench.json --benchmark_out_format=json
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${root}/build"
if [[ ! -f "${build}/CMakeCache.txt" ]]; then
  cmake -S "${root}" -B "${build}" -DCMAKE_BUILD_TYPE=Release -DPCL_IBS_BUILD_BENCHMARKS=ON
elif ! grep -q '^PCL_IBS_BUILD_BENCHMARKS:BOOL=ON' "${build}/CMakeCache.txt" ||
  ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release' "${build}/CMakeCache.txt" ||
  [[ ! -f "${build}/tests/bench/Makefile" && ! -f "${build}/build.ninja" ]]; then
  cmake -S "${root}" -B "${build}" -DCMAKE_BUILD_TYPE=Release -DPCL_IBS_BUILD_BENCHMARKS=ON
fi
which=ibs
if [[ $# -gt 0 && "$1" != --* ]]; then
  which="$1"
  shift
fi
case "${which}" in
ibs | features | classifier | scf | registration | registration_real | synthesis | retrieval | motion) ;;
*)
  echo "bench.sh: unknown benchmark '${which}' (ibs, features, classifier, scf, registration, registration_real, synthesis, retrieval or motion)" >&2
  exit 2
  ;;
esac
repetitions=5
[[ "${which}" == classifier ]] && repetitions=3 # each repetition is a whole grid search
# One pass over 120 seeded problems per method; it reports success counts and medians itself.
[[ "${which}" == registration_real ]] && repetitions=1
cmake --build "${build}" -j2 --target "bench_${which}"
exe="${build}/tests/bench/bench_${which}"
[[ -x "${exe}" ]] || { echo "bench.sh: ${exe} was not built" >&2; exit 1; }
# The classifier benchmark keeps its generated pairs and their cached descriptors here.
export PCL_IBS_BENCH_PAIRS="${PCL_IBS_BENCH_PAIRS:-${build}/bench_pairs}"
exec "${exe}" --benchmark_repetitions="${repetitions}" --benchmark_report_aggregates_only=true "$@"
