#!/usr/bin/env bash
# The improved allocator at scale (issue 15 item 3; docs/CCS.md "The improved allocator at
# scale", docs/PERFORMANCE.md): 100 tasks x 10 vehicles and 1,000 x 100, Dubins, against
# the lower bound of sim/ccs/lower_bound.h. Runs build/bench/sim/csl_bench_ccs:
#   BM_ImprovedScale/T/A/0     visit points (seed 11): best_allocate's defaults
#                              (2,000,000 evaluations, no clock)
#   BM_ImprovedScale/T/A/MS/C  the anytime search with a time budget of MS milliseconds
#                              (C = 1: of CPU, 0: of wall clock)
#   BM_ImprovedSeeds/T/A/MS/V  the anytime search over seeds 1-5 (MS ms of CPU each; V = 0
#                              before the search's two savings, 1 the defaults, 2 with ruin
#                              and recreate): mean and worst makespan / lower bound
#   BM_LowerBound/T/A          the bound's own cost
#   BM_RouteCover/T/A/I/S/R/M/H  the bound's route cover (I steps, seed S, R = 1 with turns, M its memory, H 1-2 for DubinsCostModel's plans, 2 with the turn history)
#   BM_ImprovedSeedsCover/T/A/MS  BM_ImprovedSeeds/T/A/MS/1 against the route cover too
#   BM_CoverToOptimum/A/T/S    the bound (fleet bound and cover) against the exact
#                              fleet-model optimum of small fleets, seeds 1-10
#   BM_MixedScale/T/A/M/MS     the mixed workload (bench/sim/mixed_workload.h: visit points,
#                              lines, sweeps; mix M = 0..3), seeds 1-5, MS ms of CPU each
#   BM_MixedPinned/T/A/M/MS/V  the same with every vehicle flying a line or sweep (pinned)
#   BM_ConstructionScale, BM_ConstructionSeeds, BM_PartitionConstruct, BM_GiantRouteConstruct
#                              the partition and giant route constructions against the
#                              greedy start
#   BM_LongSearchReference     the visit-point search for 30 s / 60 s of CPU: the best plans found
#   BM_MixedLongSearch         the mixes with areas at 100 x 10, 5 s of CPU per instance
# The whole run takes about 7-8 minutes of one core without the route cover (6 min 39 s
# at load average 1-3, 2026-12-16, before the giant route's rows; more of wall clock on a
# loaded machine), about 20 with it:
# BM_ImprovedScale and BM_LowerBound ~15 s; SEEDS=0 skips BM_ImprovedSeeds (~45 s);
# COVER=0 the route cover's rows (~92 minutes, 80 of them the 1,000 x 100 rows, and the
# cover against the optimum, ~3 minutes);
# MIXED=0 the mixed workload (~2 minutes); CONSTRUCTION=0 the construction rows (~2
# minutes); LONG=0 the references (~2.5 minutes, 140 s of them the searches' budgets).
# BUILD=dir (default build). Prints the benchmark's tables (counters: makespan_s,
# lower_bound_s and its parts, to_bound, mean_to_bound, worst_to_bound, ...) and the load
# average, which wall-clock times depend on (the budgets that matter are CPU).
set -euo pipefail
cd "$(dirname "$0")/.."
BENCH=${BUILD:-build}/bench/sim/csl_bench_ccs
[ -x "$BENCH" ] || { echo "build it first: cmake --build ${BUILD:-build} --target csl_bench_ccs" >&2; exit 1; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$BENCH" --benchmark_filter='BM_ImprovedScale/|BM_LowerBound'
if [ "${SEEDS:-1}" != 0 ]; then "$BENCH" --benchmark_filter='BM_ImprovedSeeds/'; fi
if [ "${COVER:-1}" != 0 ]; then "$BENCH" --benchmark_filter='BM_RouteCover|BM_ImprovedSeedsCover|BM_CoverToOptimum'; fi
if [ "${MIXED:-1}" != 0 ]; then "$BENCH" --benchmark_filter='BM_MixedScale|BM_MixedPinned'; fi
if [ "${CONSTRUCTION:-1}" != 0 ]; then
  "$BENCH" --benchmark_filter='BM_ConstructionScale|BM_ConstructionSeeds|BM_PartitionConstruct|BM_GiantRouteConstruct'
fi
if [ "${LONG:-1}" != 0 ]; then "$BENCH" --benchmark_filter='BM_LongSearchReference|BM_MixedLongSearch'; fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
