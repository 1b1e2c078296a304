#!/usr/bin/env bash
# The operator server, black box (docs/SERVER.md): starts
#   cslrun --sim --fleet F --initial M --out D --serve 127.0.0.1:0 --users U --speed 5
# on an ephemeral port, checks the API with curl, and kills by PID what it started.
#   server_blackbox.sh CSLRUN SOURCE_DIR
set -uo pipefail
cslrun=$1
src=$2
schema=$src/tests/data/kml-2.2/ogckml22.xsd
# shellcheck source=../common/blackbox.sh
source "$src/tests/common/blackbox.sh" csl-server-test
# expect NAME WANTED_STATUS CURL_ARGS...: the status, and the body in $work/body
expect() {
  local name=$1 want=$2
  shift 2
  local got
  got=$(curl -s -m 10 -o "$work/body" -w '%{http_code}' "$@")
  if [[ $got == "$want" ]]; then pass "$name ($got)"; else fail "$name: HTTP $got, wanted $want: $(head -c 300 "$work/body")"; fi
}

# Users: a token each, from `cslrun users add`.
users=$work/users.json
for spec in "viewer viewer" "ann operator" "zed operator --scope Z" "root admin"; do
  set -- $spec
  name=$1
  shift
  token=$("$cslrun" users add "$name" --role "$@" --file "$users" 2>/dev/null)
  [[ ${#token} == 64 ]] || { echo "users add $name gave '$token'" >&2; exit 1; }
  declare "tok_$name=$token"
done
grep -q "$tok_ann" "$users" && fail "the users file holds a token in clear"

# A non-loopback address without --users is refused.
"$cslrun" --sim --initial "$src/tests/server/data/zones.csl" --out "$work/refused" \
  --serve 0.0.0.0:0 -q > /dev/null 2> "$work/refused.err"
[[ $? == 2 ]] && grep -q "non-loopback" "$work/refused.err" && pass "0.0.0.0 without --users is refused" \
  || fail "0.0.0.0 without --users: $(cat "$work/refused.err")"

"$cslrun" --sim --fleet "$src/examples/fleets/two-uavs.xml" \
  --initial "$src/tests/server/data/zones.csl" --out "$work/out" --no-sync \
  --serve 127.0.0.1:0 --users "$users" --speed 5 -q > "$work/stdout" 2> "$work/stderr" &
pids+=($!)
server_pid=$!
for _ in $(seq 100); do grep -q "serving on" "$work/stdout" && break; sleep 0.05; done
base=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/stdout" | head -1)
[[ -n $base ]] || { echo "no URL printed: $(cat "$work/stdout" "$work/stderr")" >&2; exit 1; }
echo "server at $base (pid $server_pid)"
bearer() { printf 'Authorization: Bearer %s' "$1"; }
ok_patch=$'rpl {\n  add mission P = visit point (35.71, -120.77);\n  add token p1 in P;\n}\n'
zone_patch=$'rpl {\n  add into Z: mission Z2 = visit point (35.72, -120.76);\n}\n'

# The auth matrix.
expect "state without a token" 401 "$base/api/v1/state"
expect "state with a bad token" 401 -H "$(bearer nope)" "$base/api/v1/state"
for who in viewer ann zed root; do
  t=tok_$who
  expect "state as $who" 200 -H "$(bearer "${!t}")" "$base/api/v1/state"
done
expect "patch without a token" 401 -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches"
expect "patch as viewer" 403 -H "$(bearer "$tok_viewer")" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches?dry_run=1"
expect "scoped operator outside Z" 403 -H "$(bearer "$tok_zed")" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches?dry_run=1"
grep -q "command 1 (ADD MISSION 'P')" "$work/body" || fail "the 403 does not name the command and element: $(cat "$work/body")"
expect "scoped operator inside Z" 200 -H "$(bearer "$tok_zed")" -H 'Content-Type: text/plain' --data-binary "$zone_patch" "$base/api/v1/patches?dry_run=1"
expect "operator dry run" 200 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches?dry_run=1"
expect "admin dry run" 200 -H "$(bearer "$tok_root")" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches?dry_run=1"
grep -q '"applies": true' "$work/body" || fail "the dry run is not the pre-patch report: $(head -c 300 "$work/body")"

# The dry run changed nothing.
expect "state after the dry runs" 200 -H "$(bearer "$tok_root")" "$base/api/v1/state"
grep -q '"id":"P"' "$work/body" && fail "a dry run applied its patch"
ls "$work/out/rpl"/*.xml > /dev/null 2>&1 && fail "a dry run wrote into the RPL folder"

# 422 with lines of the submitted text.
expect "a patch that does not parse" 422 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' \
  --data-binary $'rpl {\n  add mission Q = visit point (35.7, -120.7)\n}\n' "$base/api/v1/patches"
grep -q '"line":2' "$work/body" || fail "the 422 has no diagnostic at line 2: $(cat "$work/body")"
expect "a patch that would not apply" 422 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' \
  --data-binary $'rpl {\n\n  add token t9 in Nowhere;\n}\n' "$base/api/v1/patches"
grep -q '"line":3' "$work/body" && grep -q "Nowhere" "$work/body" || fail "the 422 does not name the element at line 3: $(cat "$work/body")"

# A patch applied, and its task in the state; the journal has its author.
expect "operator submits a patch" 202 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/x-csl' --data-binary "$ok_patch" "$base/api/v1/patches"
number=$(sed -n 's/.*"number":\([0-9]*\).*/\1/p' "$work/body")
status=""
for _ in $(seq 50); do
  status=$(curl -s -m 5 -H "$(bearer "$tok_ann")" "$base/api/v1/patches/$number" | sed -n 's/.*"status":"\([a-z]*\)".*/\1/p')
  [[ $status == applied ]] && break
  sleep 0.1
done
[[ $status == applied ]] && pass "patch $number reported applied" || fail "patch $number is '$status', not applied"
grep -q '"author":"ann"' <(curl -s -m 5 -H "$(bearer "$tok_ann")" "$base/api/v1/patches/$number") || fail "patch $number has no author ann"
curl -s -m 5 -H "$(bearer "$tok_viewer")" "$base/api/v1/state" | grep -q '"id":"p1"' && pass "task p1 is in the state" || fail "task p1 is not in the state"
expect "history" 200 -H "$(bearer "$tok_viewer")" "$base/api/v1/history?from=0&to=100000"
grep -q '"author":"ann"' "$work/body" && grep -q '"task":"p1"' "$work/body" && pass "the history says who added p1" || fail "history: $(head -c 300 "$work/body")"
expect "history with a bad bound" 400 -H "$(bearer "$tok_viewer")" "$base/api/v1/history?from=abc"
expect "XML patch from an admin" 202 -H "$(bearer "$tok_root")" -H 'Content-Type: application/xml' \
  --data-binary '<RPL><ADD_ACTION><MISSION mid="R"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.75"/></TRAVEL></MISSION></ADD_ACTION></RPL>' "$base/api/v1/patches"

# Conversion (the page's .xml files): any role, the frontend's writers, bounded, located.
expect "convert without a token" 401 -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/convert?to=xml"
expect "a viewer converts a patch to XML" 200 -H "$(bearer "$tok_viewer")" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/convert?to=xml"
grep -q '<TOKEN mid="P" id="p1"/>' "$work/body" || fail "the converted patch: $(head -c 300 "$work/body")"
expect "and the XML back to text" 200 -H "$(bearer "$tok_viewer")" -H 'Content-Type: application/xml' --data-binary @"$work/body" "$base/api/v1/convert?to=text"
[[ $(cat "$work/body") == "${ok_patch%$'\n'}" ]] && pass "the round trip gives the canonical text back" || fail "convert round trip: $(cat "$work/body")"
expect "convert a document that does not check" 422 -H "$(bearer "$tok_viewer")" -H 'Content-Type: text/plain' \
  --data-binary $'mcl {\n  token k in Nowhere;\n}\n' "$base/api/v1/convert?to=xml"
grep -q '"line":2' "$work/body" || fail "the convert 422 has no diagnostic at line 2: $(cat "$work/body")"
expect "convert to an unknown syntax" 400 -H "$(bearer "$tok_viewer")" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/convert?to=dot"

# Bad input.
head -c 2097152 /dev/zero | tr '\0' 'x' > "$work/big"
expect "a 2 MiB body" 413 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' --data-binary @"$work/big" "$base/api/v1/patches"
expect "an empty body" 422 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' --data-binary '' "$base/api/v1/patches"
head -c 4096 /dev/urandom > "$work/binary"
expect "a binary body" 422 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' --data-binary @"$work/binary" "$base/api/v1/patches"
expect "a malformed XML body" 422 -H "$(bearer "$tok_ann")" -H 'Content-Type: application/xml' --data-binary '<RPL><ADD_ACTION>' "$base/api/v1/patches"
expect "an MCL controller as a patch" 422 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' --data-binary 'mcl { mission 5 = visit point (1, 2); }' "$base/api/v1/patches"
expect "a wrong content type" 415 -H "$(bearer "$tok_ann")" -H 'Content-Type: application/json' --data-binary '{}' "$base/api/v1/patches"
expect "a 2 MiB body to convert" 413 -H "$(bearer "$tok_ann")" -H 'Content-Type: text/plain' --data-binary @"$work/big" "$base/api/v1/convert?to=xml"
expect "an unknown path" 404 -H "$(bearer "$tok_root")" "$base/api/v2/nothing"
grep -q '"error"' "$work/body" || fail "a 404 without a JSON error"
expect "an unknown document" 404 -H "$(bearer "$tok_root")" "$base/api/v1/documents/journal.sqlite"
for path in "/api/v1/documents/../../../etc/passwd" "/api/v1/documents/%2e%2e/%2e%2e/etc/passwd" \
            "/api/v1/documents/..%2f..%2fjournal.sqlite" "/%2e%2e/%2e%2e/etc/passwd" "/kml/..%2f..%2fetc%2fpasswd"; do
  code=$(curl -s -m 5 --path-as-is -o "$work/body" -w '%{http_code}' -H "$(bearer "$tok_root")" "$base$path")
  if [[ $code == 404 || $code == 400 ]] && ! grep -q "root:" "$work/body"; then pass "traversal $path ($code)"; else fail "traversal $path: $code"; fi
done
for doc in controller tasks resources tokens; do
  expect "document $doc.xml" 200 -H "$(bearer "$tok_viewer")" "$base/api/v1/documents/$doc.xml"
done

# The browser's way in: the token becomes a cookie; a cookie POST needs the origin.
code=$(curl -s -m 5 -D "$work/headers" -o /dev/null -w '%{http_code}' "$base/?token=$tok_ann")
[[ $code == 303 ]] && grep -qi 'Set-Cookie: csl_session=.*HttpOnly; SameSite=Strict' "$work/headers" && grep -qi '^Location: /' "$work/headers" \
  && pass "/?token sets the session cookie and redirects" || fail "/?token: $code $(cat "$work/headers")"
expect "the operator page" 200 "$base/"
expect "cookie POST without Origin" 403 -H "Cookie: csl_session=$tok_ann" -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches?dry_run=1"
expect "cookie POST from another origin" 403 -H "Cookie: csl_session=$tok_ann" -H 'Origin: http://evil.example' -H 'Content-Type: text/plain' --data-binary "$ok_patch" "$base/api/v1/patches?dry_run=1"
expect "cookie POST from the same origin" 200 -H "Cookie: csl_session=$tok_ann" -H "Origin: $base" -H 'Content-Type: text/plain' --data-binary "$zone_patch" "$base/api/v1/patches?dry_run=1"

# Google Earth: both KML files valid against the OGC schema.
expect "live.kml" 200 "$base/kml/live.kml?token=$tok_viewer"
cp "$work/body" "$work/live.kml"
grep -q "<refreshMode>onInterval</refreshMode><refreshInterval>2</refreshInterval>" "$work/live.kml" || fail "live.kml does not refresh every 2 s"
sleep 1.5  # some track points
expect "fleet.kml" 200 "$base/kml/fleet.kml?token=$tok_viewer"
cp "$work/body" "$work/fleet.kml"
grep -q "<heading>" "$work/fleet.kml" || fail "fleet.kml has no vehicle heading"
for f in live fleet; do
  xmllint --nonet --noout --schema "$schema" "$work/$f.kml" 2> "$work/xmllint" && pass "$f.kml validates" || fail "$f.kml: $(cat "$work/xmllint")"
done

# An SSE event within 5 s, with an id; a stale Last-Event-ID gets a resync.
timeout 5 curl -s -N -H "$(bearer "$tok_viewer")" "$base/api/v1/events" > "$work/events" 2>/dev/null
grep -q '^event: vehicles' "$work/events" && grep -q '^id: [0-9a-f]\{8\}-[0-9]' "$work/events" && pass "an SSE event within 5 s" || fail "no SSE event in 5 s: $(head -c 300 "$work/events")"
timeout 2 curl -s -N -H "$(bearer "$tok_viewer")" -H 'Last-Event-ID: -5' "$base/api/v1/events" > "$work/events" 2>/dev/null
grep -q '^event: resync' "$work/events" && pass "an old Last-Event-ID gets resync" || fail "no resync: $(head -c 300 "$work/events")"

# A client that connects and sends nothing, and one that asks for events and never
# reads them: the others are still answered and the run goes on.
port=${base##*:}
exec 5<> "/dev/tcp/127.0.0.1/$port"
exec 6<> "/dev/tcp/127.0.0.1/$port"
printf 'GET /api/v1/events HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer %s\r\n\r\n' "$tok_viewer" >&6
cycle_of() { curl -s -m 2 -H "$(bearer "$tok_viewer")" "$base/api/v1/state" | sed -n 's/.*"cycle":\([0-9-]*\).*/\1/p'; }
c1=$(cycle_of)
sleep 1
c2=$(cycle_of)
[[ -n $c1 && -n $c2 && $c2 -gt $c1 ]] && pass "a silent client and a non-reading stream delay nobody (cycle $c1 -> $c2)" \
  || fail "with a silent client: cycle '$c1' -> '$c2'"

# SIGTERM with streams open (one not reading): the cycle finished, exit 0 within 2 s.
curl -s -N -H "$(bearer "$tok_viewer")" "$base/api/v1/events" > /dev/null 2>&1 &
pids+=($!)
sleep 0.3
start=$(date +%s%N)
kill -TERM "$server_pid"
code=0
wait "$server_pid" || code=$?
elapsed=$(( ($(date +%s%N) - start) / 1000000 ))
[[ $code == 0 && $elapsed -lt 2000 ]] && pass "SIGTERM: exit 0 in $elapsed ms" || fail "SIGTERM: exit $code in $elapsed ms"
exec 5>&- 6>&-
sqlite3 "$work/out/journal.sqlite" "SELECT author FROM patches WHERE number = $number" 2>/dev/null | grep -qx ann \
  && pass "the journal has patch $number's author" || fail "the journal has no author ann for patch $number"

[[ -f $work/out/tracks.kml ]] && { xmllint --nonet --noout --schema "$schema" "$work/out/tracks.kml" 2> "$work/xmllint" && pass "tracks.kml validates" || fail "tracks.kml: $(cat "$work/xmllint")"; }

# kill -9 during submissions loses no patch that got a 202; a restart with --serve
# resumes and serves the same history.
start_engine() {  # the engine alone, one admin token
  "$cslrun" --initial "$src/tests/server/data/zones.csl" --out "$work/crash" --serve 127.0.0.1:0 \
    -q > "$work/crash.stdout" 2> "$work/crash.stderr" &
  pids+=($!)
  engine_pid=$!
  for _ in $(seq 100); do grep -q "serving on" "$work/crash.stdout" && break; sleep 0.05; done
  url=$(grep -o 'http://[^ ]*' "$work/crash.stdout" | head -1)
  cbase=${url%%/?token=*}
  ctok=${url#*token=}
}
start_engine
accepted=()
for i in $(seq 12); do
  code=$(curl -s -m 5 -o "$work/body" -w '%{http_code}' -H "$(bearer "$ctok")" -H 'Content-Type: text/plain' \
    --data-binary $'rpl {\n  add mission K'"$i"$' = visit point (35.7, -120.7);\n}\n' "$cbase/api/v1/patches")
  [[ $code == 202 ]] && accepted+=("$(sed -n 's/.*"number":\([0-9]*\).*/\1/p' "$work/body")")
done
{ kill -9 "$engine_pid"; wait "$engine_pid"; } 2> /dev/null
start_engine
history=""
for _ in $(seq 100); do
  history=$(curl -s -m 5 -H "$(bearer "$ctok")" "$cbase/api/v1/history")
  [[ $(grep -o '"status":"applied"' <<< "$history" | wc -l) -ge ${#accepted[@]} ]] && break
  sleep 0.1
done
lost=0
for n in "${accepted[@]}"; do
  [[ $(grep -o "\"number\":$n," <<< "$history" | wc -l) == 1 ]] || lost=$((lost + 1))
done
[[ ${#accepted[@]} == 12 && $lost == 0 ]] && pass "kill -9: all 12 accepted patches applied once after the restart" \
  || fail "kill -9: ${#accepted[@]} accepted, $lost not applied exactly once: $(head -c 400 <<< "$history")"
listed=$(curl -s -m 5 -H "$(bearer "$ctok")" "$cbase/api/v1/patches" | grep -o '"number":[0-9]*,"status":"applied"' | wc -l)
[[ $listed == 12 ]] && pass "after the restart /api/v1/patches lists the 12 applied" || fail "after the restart /api/v1/patches lists $listed of 12"
authored=$(grep -o '"author":"admin"' <<< "$history" | wc -l)
[[ $authored == 12 ]] && pass "kill -9: each journaled with its author" || fail "kill -9: $authored of 12 patches have their author"
kill -TERM "$engine_pid"
wait "$engine_pid" || fail "the restarted engine did not exit 0 on SIGTERM"

blackbox_exit
