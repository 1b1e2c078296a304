#!/usr/bin/env bash
# The engine's cycle time with and without the operator server's load (docs/PERFORMANCE.md,
# issue 12): runs of the same `cslrun --sim --serve` for S seconds each. The kinds of run:
#   idle     no client;
#   clients  N SSE clients and P polling clients (GET /api/v1/state once a second each),
#            no patches;
#   loaded   those clients and R patch submissions per second through the server
#            (bench/server/sse_load.js);
#   folder   no client, the same R patches per second written into the RPL folder
#            (sse_load.js with RPL_DIR): against "loaded", what the server and its
#            clients cost the cycles that apply patches.
# Every run goes through sse_load.js (idle: no client, no patch), which reads the engine's
# cycle timers (GET /api/v1/metrics?buckets=1) when its load starts and once its patches
# are applied: the quantiles below are over that window alone (not the start-up, not the
# clients' connecting), bucket bounds at most 1/128 (0.78 %) above the true ones.
#
# Two ways to run it:
#   RUNS="idle clients loaded folder" (the default without PAIRS): each kind once, in
#     that order, printing each run's figures.
#   PAIRS=K: K pairs of the two kinds in PAIR (default "folder loaded"), in ABBA order
#     (pair 1: folder then loaded, pair 2: loaded then folder, ...), so that a drift of
#     the machine's load over the measurement falls on both kinds alike; then a table of
#     every run and the verdict.
#
# The verdict rule, fixed before any paired measurement was made (docs/PERFORMANCE.md,
# "The paired protocol"): for each pair, ratio = (the second kind's window wall-clock
# p99) / (the first kind's), e.g. loaded / folder. The goal "the cycle p99 with the load
# within 10 % of without" is MET when the median of the K per-pair ratios is <= 1.10,
# NOT MET when it is above (a median of an even count: the mean of the two middle
# ratios). The run is INVALID (no verdict) when any run had a submission refused or a
# patch not applied, applied one out of submission order, journaled one other than
# exactly once, or left an SSE client without events. The table also gives the ratio of
# the two kinds' median p99s and how many pairs are within 10 % (ratio <= 1.10), for the
# record; they do not decide.
#
# Environment: LOAD_NICE (default 10) is the nice value of the load generator (node),
# which shares the engine's 2 cores here while real clients run on other machines (the
# argument: docs/PERFORMANCE.md); LOAD_NICE=0 measures the generator competing at the
# engine's priority; LOAD_SCHED=idle runs it in Linux's SCHED_IDLE class (chrt --idle 0),
# a stand-in for clients on other machines that take none of the engine's cores (with
# CSLRUN_EXTRA="--serve-sched idle" the server's threads too). CSLRUN_EXTRA is added to
# each cslrun command line. KEEP=DIR keeps
# each run's JSON (sse_load.js's output) in DIR.
#   [PAIRS=K [PAIR="folder loaded"]] bench/server/cycle_load.sh CSLRUN [SECONDS=60] [CLIENTS=200] [RATE=20] [PERIOD=0.25] [POLLERS=20]
# The final measurement of issue 12 (about 17 minutes):
#   PAIRS=8 bench/server/cycle_load.sh build/tools/cslrun/cslrun 60 200 20 0.05 20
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
  if [[ -n $pid ]]; then kill -9 "$pid" 2>/dev/null || true; fi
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
  [[ -n $url ]] || { echo "cycle_load.sh: cslrun did not start: $(cat "$work/$1.stderr")" >&2; exit 1; }
  base=${url%%/?token=*}
  token=${url##*token=}
}
stop_server() {
  kill -TERM "$pid"
  wait "$pid" || true
  pid=
}

# One run: NAME KIND. Its sse_load.js output, with the kind and `uptime` added, is
# $work/NAME.json.
run() {
  local name=$1 kind=$2 n=0 p=0 r=0 dir=
  case $kind in
    idle) ;;
    clients) n=$clients; p=$pollers ;;
    loaded) n=$clients; p=$pollers; r=$rate ;;
    folder) r=$rate; dir=$work/$name/rpl ;;
    *) echo "cycle_load.sh: unknown run '$kind' (idle, clients, loaded, folder)" >&2; exit 2 ;;
  esac
  start_server "$name"
  local load_before
  load_before=$(cut -d' ' -f1 /proc/loadavg)
  local sched=()
  [[ ${LOAD_SCHED:-normal} == idle ]] && sched=(chrt --idle 0)
  RPL_DIR=$dir "${sched[@]}" nice -n "${LOAD_NICE:-10}" node "$src/bench/server/sse_load.js" "$base" "$token" "$pid" "$n" "$r" "$seconds" "$p" \
    > "$work/$name.raw.json"
  stop_server
  node -e '
    const [file, kind, name, before, after] = process.argv.slice(1);
    const j = JSON.parse(require("fs").readFileSync(file, "utf8"));
    Object.assign(j, { kind, name, load_average: [Number(before), Number(after)] });
    console.log(JSON.stringify(j));' \
    "$work/$name.raw.json" "$kind" "$name" "$load_before" "$(cut -d' ' -f1 /proc/loadavg)" > "$work/$name.json"
  node "$src/bench/server/cycle_summary.js" --run "$work/$name.json"
  if [[ -n ${KEEP:-} ]]; then mkdir -p "$KEEP" && cp "$work/$name.json" "$KEEP/"; fi
}

patches=$(awk "BEGIN{print ($rate > 0)}")
needs_patches() { [[ $1 == loaded || $1 == folder ]]; }
echo "cycle_load.sh: $seconds s a run, $clients SSE + $pollers polling clients, $rate patches/s, period $period s, load generator at nice ${LOAD_NICE:-10} (class ${LOAD_SCHED:-normal}), cslrun ${CSLRUN_EXTRA:-}; $(uptime)"
if [[ -n ${PAIRS:-} ]]; then
  read -r first second <<< "${PAIR:-folder loaded}"
  [[ -n ${second:-} ]] || { echo "cycle_load.sh: PAIR names two kinds, e.g. \"folder loaded\"" >&2; exit 2; }
  if (( ! patches )) && { needs_patches "$first" || needs_patches "$second"; }; then
    echo "cycle_load.sh: PAIR \"$first $second\" needs RATE > 0" >&2; exit 2
  fi
  files=()
  for i in $(seq "$PAIRS"); do
    if (( i % 2 )); then order="$first $second"; else order="$second $first"; fi
    for kind in $order; do
      run "pair$i-$kind" "$kind"
      files+=("$work/pair$i-$kind.json")
    done
  done
  node "$src/bench/server/cycle_summary.js" --pairs "$first" "$second" "${files[@]}"
else
  for kind in ${RUNS:-idle clients loaded folder}; do
    if needs_patches "$kind" && (( ! patches )); then continue; fi  # RATE 0: loaded and folder are skipped
    run "$kind" "$kind"
  done
fi
