#!/usr/bin/env bash
# Sets up (scripts/setup.sh), builds and runs the whole test suite: unit, property,
# golden, fuzz-corpus replay, crash and scenario tests. This is what CI runs (.ci/run).
#   scripts/test.sh [BUILD_DIR]       (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
# No test runs a benchmark (bench/), so a build folder this script creates leaves them out
# (CSL_BUILD_BENCH=OFF; CI's is always new), and compiles the libraries as unity builds
# (CSL_UNITY=ON: a third of their CPU time). An existing folder keeps its own settings, so
# running this in a developer's build/ neither drops its benchmarks nor rebuilds anything.
cmake_options=()
[ -f "$build_dir/CMakeCache.txt" ] || cmake_options+=(-DCSL_BUILD_BENCH=OFF -DCSL_UNITY=ON)
scripts/setup.sh "$build_dir" "${cmake_options[@]}"
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 600
