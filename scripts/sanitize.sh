#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer: configures its own build
# directory (build-sanitize, or $PCL_IBS_SANITIZE_BUILD) with -DPCL_IBS_SANITIZE=ON and
# RelWithDebInfo, builds, runs ctest. Extra arguments go to ctest, as with test.sh
# (e.g. -R 'registration|hashing'); PCL_IBS_SANITIZE_TARGETS="test_a test_b" builds only those
# targets (the whole suite otherwise: every library built again with the sanitizers, slow).
# A sanitizer report fails its test: UBSan does not recover (-fno-sanitize-recover), ASan stops
# at the first error; the ASan options of the tests are set by the build (PCL_IBS_TEST_ENVIRONMENT).
source "$(dirname "$0")/common.sh"
ensure_packages
build="${PCL_IBS_SANITIZE_BUILD:-$PCL_IBS_ROOT/build-sanitize}"
cmake -S "$PCL_IBS_ROOT" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPCL_IBS_SANITIZE=ON >/dev/null
targets=()
for t in ${PCL_IBS_SANITIZE_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
cd "$build"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
ctest --output-on-failure -j"$(nproc)" "$@"
