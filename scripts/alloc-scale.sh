#!/usr/bin/env bash
# The improved allocator at scale (issue 15 item 3; docs/CCS.md "A lower bound at scale",
# docs/PERFORMANCE.md): 100 tasks x 10 vehicles and 1,000 x 100, seed 11, Dubins, against
# the lower bound of sim/ccs/lower_bound.h. Runs build/bench/sim/csl_bench_ccs:
#   BM_ImprovedScale/T/A/0     best_allocate's defaults (2,000,000 evaluations, no clock)
#   BM_ImprovedScale/T/A/MS    the anytime search with a time budget of MS milliseconds
#   BM_LowerBound/T/A          the bound's own cost
#   BM_LongSearchReference     the same search for 30 s / 60 s of CPU: the best plans found
# LONG=0 skips the reference (90 s of CPU; minutes of wall clock on a loaded machine). BUILD=dir (default build). Prints the
# benchmark's table (counters: makespan_s, lower_bound_s and its parts, to_bound, ...)
# and the load average, which the times depend on (the budget is wall clock).
set -euo pipefail
cd "$(dirname "$0")/.."
BENCH=${BUILD:-build}/bench/sim/csl_bench_ccs
[ -x "$BENCH" ] || { echo "build it first: cmake --build ${BUILD:-build} --target csl_bench_ccs" >&2; exit 1; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$BENCH" --benchmark_filter='BM_ImprovedScale/|BM_LowerBound'
if [ "${LONG:-1}" != 0 ]; then "$BENCH" --benchmark_filter=BM_LongSearchReference; fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
