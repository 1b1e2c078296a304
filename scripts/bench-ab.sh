#!/usr/bin/env bash
# A/B of the recorded benchmarks (docs/PERFORMANCE.md) between two builds of the project,
# one after the other on the same machine: each benchmark binary runs on build A, then on
# build B, ROUNDS times; the JSON goes to OUT/NAME.{a,b}.ROUND.json.
#   scripts/bench-ab.sh BUILD_A BUILD_B OUT [ROUNDS]     (default 3 rounds)
set -euo pipefail
a=$1 b=$2 out=$3 rounds=${4:-3}
mkdir -p "$out"
run() {  # NAME BINARY FILTER [EXTRA...]
  local name=$1 bin=$2 filter=$3 r=$4; shift 4
  for side in a b; do
    local root=$a; [ "$side" = b ] && root=$b
    "$root/$bin" --benchmark_filter="$filter" --benchmark_format=json "$@" \
      > "$out/$name.$side.$r.json"
  done
}
for r in $(seq 1 "$rounds"); do
  run frontend bench/frontend/csl_bench_frontend '/10000$' "$r"
  run runtime bench/runtime/csl_runtime_bench '.' "$r"
  run analysis bench/analysis/csl_analysis_bench '^(BM_Analyze/|BM_AnalyzeRing/|BM_CheckPatch$)' "$r"
  run dubins bench/sim/csl_bench_dubins '.' "$r" --benchmark_min_time=0.5
  run ccs bench/sim/csl_bench_ccs '^(BM_Greedy|BM_Replan|BM_Exact|BM_DistributedLoss30)' "$r"
  run fleet bench/sim/csl_bench_fleet '.' "$r"
done
echo "bench-ab: results in $out"
