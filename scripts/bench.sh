#!/usr/bin/env bash
# Builds the IBS benchmark (Release, ./build) and runs it: 5 repetitions, median aggregates, and
# the IBS / bare-Delaunay ratio table at the end. Extra arguments go to the benchmark, e.g.
#   scripts/bench.sh --benchmark_filter=2obj
#   scripts/bench.sh --benchmark_out=bench.json --benchmark_out_format=json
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
cmake --build "${build}" -j2 --target bench_ibs
exe="${build}/tests/bench/bench_ibs"
[[ -x "${exe}" ]] || { echo "bench.sh: ${exe} was not built" >&2; exit 1; }
exec "${exe}" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
