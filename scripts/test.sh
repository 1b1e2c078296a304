#!/usr/bin/env bash
# Sets up (scripts/setup.sh), builds and runs the whole test suite: unit, property,
# golden, fuzz-corpus replay, crash and scenario tests. This is what CI runs (.ci/run).
#   scripts/test.sh [BUILD_DIR]       (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
scripts/setup.sh "$build_dir"
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 600
