#!/usr/bin/env bash
# 500 connections at once (docs/SERVER.md, "Many connections"), three times: every one is
# served (200) or refused cleanly (503), all within 90 s, and the Publisher's cycles
# meanwhile stay within their period (GET /api/v1/metrics, the engine's cycle timer).
#   many_connections.sh CSLRUN
set -uo pipefail
cslrun=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/csl-many-connections.XXXXXX")
pid=
cleanup() {
  [[ -n $pid ]] && kill -9 "$pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

period=0.1
"$cslrun" --out "$work/out" --no-sync --period "$period" --serve 127.0.0.1:0 -q \
  > "$work/stdout" 2> "$work/stderr" &
pid=$!
for _ in $(seq 200); do grep -q "serving on" "$work/stdout" && break; sleep 0.05; done
url=$(grep -o 'http://127.0.0.1:[0-9]*/?token=[0-9a-f]*' "$work/stdout" | head -1)
[[ -n $url ]] || fail "no URL printed: $(cat "$work/stdout" "$work/stderr")"
base=${url%%/?token=*}
token=${url##*token=}
auth="Authorization: Bearer $token"

# 500 requests, all opened at once (curl's parallel mode, one connection each), three
# times, so that the engine runs cycles while they are served.
args=()
for _ in $(seq 500); do args+=(-o /dev/null "$base/api/v1/state"); done
start=$(date +%s)
for round in 1 2 3; do
  curl -s --no-progress-meter -Z --parallel-immediate --parallel-max 500 -m 60 -H "$auth" \
    -H 'Connection: close' -w '%{http_code}\n' "${args[@]}" > "$work/codes"
  elapsed=$(( $(date +%s) - start ))
  served=$(grep -c '^200$' "$work/codes")
  refused=$(grep -c '^503$' "$work/codes")
  others=$(grep -vc '^\(200\|503\)$' "$work/codes")
  echo "round $round, 500 connections: $served served, $refused refused (503), $others other, ${elapsed} s so far"
  (( served + refused == 500 && others == 0 )) || fail "not every connection was answered 200 or 503: $(sort "$work/codes" | uniq -c | tr '\n' ' ')"
done
(( elapsed <= 90 )) || fail "three rounds of 500 connections took ${elapsed} s"

# The engine's cycles while that went on: the 99th percentile within the period.
metrics=$(curl -s -m 10 -H "$auth" "$base/api/v1/metrics")
echo "metrics: $metrics"
wall=$(grep -o '"cycle_seconds":{[^}]*}' <<< "$metrics")  # not cycle_cpu_seconds
p99=$(grep -o '"p99":[0-9.e+-]*' <<< "$wall" | cut -d: -f2)
count=$(grep -o '"count":[0-9]*' <<< "$wall" | cut -d: -f2)
[[ -n $p99 && -n $count && $count -gt 0 ]] || fail "no cycle times in /api/v1/metrics: $metrics"
awk -v p="$p99" -v t="$period" 'BEGIN { exit !(p <= t) }' || fail "cycle p99 $p99 s is over the period $period s"

kill -TERM "$pid"
for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
kill -0 "$pid" 2>/dev/null && fail "cslrun did not stop within 5 s of SIGTERM"
pid=
echo "ok"
