#!/usr/bin/env bash
# The engine's cycle time with and without the operator server's load (docs/PERFORMANCE.md,
# issue 12): three runs of the same `cslrun --sim --serve` for S seconds each: idle; with
# N SSE clients and P polling clients (GET /api/v1/state once a second each) and no
# patches; and with those clients and R patch submissions per second
# (bench/server/sse_load.js). Each prints the engine's cycle p50/p99/max from GET
# /api/v1/metrics. Not a test. The environment variable CSLRUN_EXTRA is added to each
# cslrun command line (e.g. CSLRUN_EXTRA=--no-pre-patch-check).
#   bench/server/cycle_load.sh CSLRUN [SECONDS=60] [CLIENTS=200] [RATE=20] [PERIOD=0.25] [POLLERS=20]
set -euo pipefail
cslrun=$1
seconds=${2:-60}
clients=${3:-200}
rate=${4:-20}
period=${5:-0.25}
pollers=${6:-20}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/csl-cycle-load.XXXXXX")
pid=
cleanup() {
  [[ -n $pid ]] && kill -9 "$pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

start_server() {  # start_server NAME: sets pid, base, token
  "$cslrun" --sim --fleet "$src/examples/fleets/two-uavs.xml" --initial "$src/examples/paper-example.xml" \
    --out "$work/$1" --serve 127.0.0.1:0 --serve-threads $((clients + pollers + 56)) --period "$period" \
    --no-sync -q ${CSLRUN_EXTRA:-} > "$work/$1.stdout" 2> "$work/$1.stderr" &
  pid=$!
  for _ in $(seq 200); do grep -q "serving on" "$work/$1.stdout" && break; sleep 0.05; done
  local url
  url=$(grep -o 'http://127.0.0.1:[0-9]*/?token=[0-9a-f]*' "$work/$1.stdout" | head -1)
  base=${url%%/?token=*}
  token=${url##*token=}
}
stop_server() {
  kill -TERM "$pid"
  wait "$pid" || true
  pid=
}

start_server idle
sleep "$seconds"
echo "without load ($seconds s, period $period s): $(curl -s -H "Authorization: Bearer $token" "$base/api/v1/metrics")"
stop_server

metrics() { curl -s -H "Authorization: Bearer $token" "$base/api/v1/metrics"; }
load() {  # load NAME RATE
  start_server "$1"
  node "$src/bench/server/sse_load.js" "$base" "$token" "$pid" "$clients" "$2" "$seconds" "$pollers" \
    > "$work/$1.json"
  echo "with $clients SSE clients, $pollers polling clients and $2 patches/s ($seconds s): $(metrics)"
  grep -E '"(accepted|applied|applied_in_submission_order|journaled_exactly_once|clients_without_events|polls_answered|polls_failed|rss_kib|threads)"' \
    "$work/$1.json" | tr -d ' \n'
  echo
  stop_server
}
load clients 0
if (( $(awk "BEGIN{print ($rate > 0)}") )); then load loaded "$rate"; fi  # RATE 0: the first two runs only
