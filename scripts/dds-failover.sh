#!/usr/bin/env bash
# The time from a vehicle's death to its task being re-assigned, over DDS, in real time
# (--speed 1; docs/PERFORMANCE.md): two cslvehicle processes and cslrun --dds on Figure 5;
# once a vehicle flies task 1 it is killed with SIGKILL; printed: the wall seconds until
# the engine notices (its "vehicle ... lost" line) and until tasks.xml shows task 1
# assigned to the other vehicle. RUNS=N repeats (default 5); BUILD=dir (default build);
# ALLOCATOR=improved|greedy, the vehicles' protocol (default improved, cslvehicle's default).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BUILD:-build}/tools
RUNS=${RUNS:-5}
ALLOCATOR=${ALLOCATOR:-improved}
now() { date +%s.%N; }
wait_for() {  # wait_for SECONDS COMMAND...: true once COMMAND succeeds
  local end=$(( $(date +%s) + $1 )); shift
  until "$@"; do [ "$(date +%s)" -lt $end ] || return 1; sleep 0.01; done
}
for run in $(seq 1 "$RUNS"); do
  W=$(mktemp -d)
  D=$(( 150 + run ))
  pids=()
  $B/cslvehicle/cslvehicle --id uav1 --lat 35.6970 --lon -120.7950 --yaw 90 --domain $D --allocator "$ALLOCATOR" > "$W/uav1.log" 2>&1 & pids+=($!)
  $B/cslvehicle/cslvehicle --id uav2 --lat 35.6920 --lon -120.7950 --yaw 90 --domain $D --allocator "$ALLOCATOR" > "$W/uav2.log" 2>&1 & pids+=($!)
  $B/cslrun/cslrun --dds --domain $D --initial examples/fig5-constrained-concurrency.xml \
    --out "$W/out" --until 60 --speed 1 --no-sync -q > "$W/engine.log" 2>&1 & engine=$!
  wait_for 30 grep -q "flying 1" "$W/uav1.log" "$W/uav2.log"
  if grep -q "flying 1" "$W/uav1.log"; then flier=uav1; other=uav2; victim=${pids[0]}
  else flier=uav2; other=uav1; victim=${pids[1]}; fi
  t0=$(now); kill -9 "$victim"
  wait_for 30 grep -q "vehicle $flier lost" "$W/engine.log"; t1=$(now)
  wait_for 30 grep -q "TASK id=\"1\" mid=\"1\" creation_time=\"0\" status=\"assigned\" status_time=\"[0-9.]*\" agent_ID=\"$other\"" "$W/out/tasks.xml"; t2=$(now)
  printf 'run %d: %s killed; lost after %.3f s; task 1 assigned to %s after %.3f s\n' \
    "$run" "$flier" "$(echo "$t1 - $t0" | bc)" "$other" "$(echo "$t2 - $t0" | bc)"
  kill "$engine" "${pids[@]}" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$W"
done
