#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: checks the paper's examples, then
# flies Figure 5 of the paper in the simulator with two UAVs and prints what happened.
#   scripts/demo.sh [BUILD_DIR]       (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
scripts/setup.sh "$build_dir"
"$build_dir/tools/cslc/cslc" check examples/*.xml examples/fig8/*.xml
