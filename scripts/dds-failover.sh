#!/usr/bin/env bash
# The time from a vehicle's death to its task being re-assigned, over DDS, in real time
# (--speed 1; docs/PERFORMANCE.md): two cslvehicle processes and cslrun --dds on Figure 5;
# once a vehicle flies task 1 it is killed with SIGKILL; printed: the wall seconds until
# the engine notices (its "vehicle ... lost" line) and until tasks.xml shows task 1
# assigned to the other vehicle, and the load average before and after (the machine may
# be shared). RUNS=N repeats (default 5); BUILD=dir (default build);
# ALLOCATOR=improved|greedy, the vehicles' protocol (default improved, cslvehicle's default);
# DOMAIN=n, the DDS domain (default 232, which no test uses: tests/dds/test_domain.h);
# KEEP=1 keeps each run's folder (the vehicles' and the engine's logs, --out) and prints it.
# A run whose wait times out (30 s) is reported as such; every process started is killed.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BUILD:-build}/tools
RUNS=${RUNS:-5}
ALLOCATOR=${ALLOCATOR:-improved}
D=${DOMAIN:-232}
case "$ALLOCATOR" in improved|greedy) ;; *) echo "ALLOCATOR must be improved or greedy" >&2; exit 2;; esac
now() { date +%s.%N; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
wait_for() {  # wait_for SECONDS COMMAND...: true once COMMAND succeeds
  local end=$(( $(date +%s) + $1 )); shift
  until "$@"; do [ "$(date +%s)" -lt $end ] || return 1; sleep 0.01; done
}
pids=()
W=
cleanup() {
  [ ${#pids[@]} -eq 0 ] || kill "${pids[@]}" 2>/dev/null || true
  wait 2>/dev/null || true
  pids=()
  if [ -n "$W" ]; then
    if [ -n "${KEEP:-}" ]; then echo "  kept $W"; else rm -rf "$W"; fi
  fi
  W=
}
trap cleanup EXIT
echo "allocator $ALLOCATOR, domain $D, load average $(load)"
for run in $(seq 1 "$RUNS"); do
  W=$(mktemp -d)
  $B/cslvehicle/cslvehicle --id uav1 --lat 35.6970 --lon -120.7950 --yaw 90 --domain $D --allocator "$ALLOCATOR" > "$W/uav1.log" 2>&1 & pids+=($!)
  $B/cslvehicle/cslvehicle --id uav2 --lat 35.6920 --lon -120.7950 --yaw 90 --domain $D --allocator "$ALLOCATOR" > "$W/uav2.log" 2>&1 & pids+=($!)
  $B/cslrun/cslrun --dds --domain $D --initial examples/fig5-constrained-concurrency.xml \
    --out "$W/out" --until 60 --speed 1 --no-sync -q > "$W/engine.log" 2>&1 & pids+=($!)
  if ! wait_for 30 grep -q "flying 1" "$W/uav1.log" "$W/uav2.log"; then
    printf 'run %d: no vehicle flew task 1 within 30 s\n' "$run"; cleanup; continue
  fi
  if grep -q "flying 1" "$W/uav1.log"; then flier=uav1; other=uav2; victim=${pids[0]}
  else flier=uav2; other=uav1; victim=${pids[1]}; fi
  t0=$(now); kill -9 "$victim"; wait "$victim" 2>/dev/null || true  # (no "Killed" line)
  lost=timeout; assigned=timeout
  if wait_for 30 grep -q "vehicle $flier lost" "$W/engine.log"; then
    lost=$(printf '%.3f s' "$(echo "$(now) - $t0" | bc)")
  fi
  if wait_for 30 grep -qs "TASK id=\"1\" mid=\"1\" creation_time=\"0\" status=\"assigned\" status_time=\"[0-9.]*\" agent_ID=\"$other\"" "$W/out/tasks.xml"; then
    assigned=$(printf '%.3f s' "$(echo "$(now) - $t0" | bc)")
  fi
  printf 'run %d: %s killed; lost after %s; task 1 assigned to %s after %s\n' \
    "$run" "$flier" "$lost" "$other" "$assigned"
  cleanup
done
echo "load average $(load)"
