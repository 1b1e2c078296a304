#!/usr/bin/env bash
# The engine's cycle time with and without the operator server's load (docs/PERFORMANCE.md,
# issue 12): runs of the same `cslrun --sim --serve` for S seconds each, chosen by the
# environment variable RUNS (default "idle clients loaded folder"):
#   idle     no client;
#   clients  N SSE clients and P polling clients (GET /api/v1/state once a second each),
#            no patches;
#   loaded   those clients and R patch submissions per second through the server
#            (bench/server/sse_load.js);
#   folder   no client, the same R patches per second written into the RPL folder
#            (sse_load.js with RPL_DIR): against "loaded", what the server and its
#            clients cost the cycles that apply patches.
# Each prints the engine's cycle wall-clock and CPU p50/p99/max from GET /api/v1/metrics
# and `uptime`. Not a test. The environment variable CSLRUN_EXTRA is added to each cslrun
# command line (e.g. CSLRUN_EXTRA=--no-pre-patch-check); LOAD_NICE (default 0) is the nice
# value of the load generator (node), which shares the engine's cores here: at 10 it
# yields to the engine as clients on other machines would.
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

metrics() { curl -s -H "Authorization: Bearer $token" "$base/api/v1/metrics"; }
summary() {  # summary NAME: the load run's outcome
  grep -E '"(accepted|applied|applied_in_submission_order|journaled_exactly_once|clients_without_events|polls_answered|polls_failed|rss_kib|threads|p50|p99|max)"' \
    "$work/$1.json" | tr -d ' \n'
  echo
}
load() {  # load NAME CLIENTS POLLERS RATE [RPL_DIR]
  start_server "$1"
  RPL_DIR=${5:-} nice -n "${LOAD_NICE:-0}" node "$src/bench/server/sse_load.js" "$base" "$token" "$pid" "$2" "$4" "$seconds" "$3" \
    > "$work/$1.json"
  echo "$1: $2 SSE clients, $3 polling clients, $4 patches/s${5:+ into the RPL folder} ($seconds s, period $period s): $(metrics)"
  summary "$1"
  echo "  $(uptime)"
  stop_server
}
patches=$(awk "BEGIN{print ($rate > 0)}")
for run in ${RUNS:-idle clients loaded folder}; do
  case $run in
    idle)
      start_server idle
      sleep "$seconds"
      echo "idle: no client ($seconds s, period $period s): $(metrics)"
      echo "  $(uptime)"
      stop_server ;;
    clients) load clients "$clients" "$pollers" 0 ;;  # RATE 0: loaded and folder are skipped
    loaded) if (( patches )); then load loaded "$clients" "$pollers" "$rate"; fi ;;
    folder) if (( patches )); then load folder 0 0 "$rate" "$work/folder/rpl"; fi ;;
    *) echo "cycle_load.sh: unknown run '$run' (idle, clients, loaded, folder)" >&2; exit 2 ;;
  esac
done
