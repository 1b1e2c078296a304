#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: checks the paper's examples, then
# flies Figure 5 of the paper in the simulator with two UAVs and prints what happened.
#   scripts/demo.sh [BUILD_DIR]       (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
scripts/setup.sh "$build_dir"
"$build_dir/tools/cslc/cslc" check examples/*.xml examples/fig8/*.xml
# Figure 5 with two UAVs in the simulator (the default fleet, simulated clock,
# distributed CCS); prints the summary: per task its mission, creation, assignment and
# done times, per vehicle the distance flown, and the new folder under runs/ that holds
# tracks.kml (open it in Google Earth), summary.txt, the state documents (controller.xml
# tasks.xml resources.xml tokens.xml) and the journal (journal.sqlite).
"$build_dir/tools/cslrun/cslrun" --sim examples/fig5-constrained-concurrency.csl --until done --quiet
