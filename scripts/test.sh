#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build, run the whole test suite with ctest.
source "$(dirname "$0")/common.sh"
ensure_packages
configure_and_build
cd "$PCL_IBS_BUILD"
ctest --output-on-failure -j"$(nproc)" "$@"
