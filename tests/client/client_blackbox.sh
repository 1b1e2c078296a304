#!/usr/bin/env bash
# The client commands, black box (docs/CLIENT.md): cslc submit, state, watch and history
# against real `cslrun ... --serve 127.0.0.1:0` processes on ephemeral ports; kills by
# PID what it started.
#   client_blackbox.sh CSLC CSLRUN SOURCE_DIR
set -uo pipefail
cslc=$1
cslrun=$2
src=$3
# shellcheck source=../common/blackbox.sh
source "$src/tests/common/blackbox.sh" csl-client-test
# until_true SECONDS COMMAND...: polls the command every 0.1 s, at most SECONDS.
until_true() {
  local end=$(( $(date +%s) + $1 ))
  shift
  while (( $(date +%s) < end )); do "$@" && return 0; sleep 0.1; done
  "$@"
}
# run NAME WANTED_CODE ARGS...: cslc ARGS with stdout in $work/out, stderr in $work/err.
run() {
  local name=$1 want=$2
  shift 2
  "$cslc" "$@" > "$work/out" 2> "$work/err" < /dev/null
  local got=$?
  if [[ $got == "$want" ]]; then pass "$name (exit $got)"; else fail "$name: exit $got, wanted $want: $(head -c 400 "$work/err")"; fi
}

cp "$src"/tests/client/data/*.csl "$src/tests/server/data/zones.csl" "$work/"
cp "$src/tests/golden/check/fail_patch_structure.xml" "$work/broken.xml"
cd "$work" || exit 1
users=$work/users.json
for spec in "root admin" "zed operator --scope Z" "viewer viewer"; do
  set -- $spec
  name=$1
  shift
  "$cslrun" users add "$name" --role "$@" --file "$users" > "$work/$name.token" 2> /dev/null
  [[ $(wc -c < "$work/$name.token") -ge 64 ]] || { echo "users add $name failed" >&2; exit 1; }
done
echo "not-a-token" > "$work/wrong.token"

# serve NAME ARGS...: starts cslrun ARGS --serve ... --users, sets $base and $server_pid.
serve() {
  local name=$1
  shift
  "$cslrun" "$@" --users "$users" -q > "$work/$name.stdout" 2> "$work/$name.stderr" &
  server_pid=$!
  pids+=($server_pid)
  until_true 20 grep -q "serving on" "$work/$name.stdout"
  base=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/$name.stdout" | head -1)
  [[ -n $base ]] || { echo "no URL printed: $(cat "$work/$name.stdout" "$work/$name.stderr")" >&2; exit 1; }
  echo "$name at $base (pid $server_pid)"
}

serve sim --sim --fleet "$src/examples/fleets/two-uavs.xml" --initial zones.csl --out run --no-sync \
  --serve 127.0.0.1:0 --speed 5
export CSL_SERVER=$base
root=(--token-file root.token)

# Connection errors: one error naming the URL; exit 1 (2 for usage).
CSL_SERVER="" run "no server" 2 state
grep -q "no server" err || fail "no server: $(cat err)"
run "an unreachable server" 1 state --server http://127.0.0.1:1 "${root[@]}"
[[ $(grep -c "cannot reach the server at http://127.0.0.1:1" err) == 1 && $(grep -vc "error generated" err) == 1 ]] \
  && pass "unreachable: one line naming the URL" || fail "unreachable: $(cat err)"
run "a wrong token" 1 state --token-file wrong.token
grep -q "the server at $base refused the token: the token is not valid (HTTP 401)" err \
  && pass "a wrong token is a clear error" || fail "a wrong token: $(cat err)"
run "watch with a wrong token" 1 watch --token-file wrong.token
grep -q "refused the event stream: the token is not valid (HTTP 401)" err || fail "watch, wrong token: $(cat err)"
run "no token" 1 state
grep -q "refused the token" err || fail "no token: $(cat err)"
ln -s root.token link.token
run "a token file that is a symbolic link" 1 state --token-file link.token
grep -q "symbolic link" err || fail "a symlinked token file: $(cat err)"
run "--token warns" 0 state --tasks --token "$(cat root.token)"
grep -q "warning: --token shows the token" err || fail "--token does not warn: $(cat err)"
CSL_TOKEN=$(cat root.token) "$cslc" state --tasks > /dev/null 2> err && pass "CSL_TOKEN is used" || fail "CSL_TOKEN: $(cat err)"

# A broken patch: the server's diagnostics printed as cslc check prints them.
"$cslc" check broken.csl > /dev/null 2> check.err
run "submit a broken patch" 1 submit broken.csl "${root[@]}"
cmp -s err check.err && pass "the broken patch's errors are printed exactly as cslc check prints them" \
  || fail "submit and check differ: $(diff err check.err)"
grep -q "^broken.csl:4:" err && grep -q "^  add token q1 in Q$" err && grep -q '\^' err \
  && pass "the caret is on line 4 of the local file" || fail "broken: $(cat err)"
"$cslc" check broken.xml > /dev/null 2> check.err
run "submit a broken XML patch" 1 submit broken.xml "${root[@]}"
cmp -s err check.err && grep -q "^broken.xml:3:15: error: command 1" err \
  && pass "an XML patch's errors too are printed as cslc check prints them" || fail "XML: $(diff err check.err)"
run "submit a patch that does not apply" 1 submit unknown.csl "${root[@]}"
grep -q "^unknown.csl:4:" err && grep -q "Nowhere" err || fail "unknown: $(cat err)"

# Out of scope: zed may patch only inside Z.
run "submit outside the operator's scope" 1 submit good.csl --token-file zed.token
grep -q "^good.csl:3:.*outside your scope (Z)" err && grep -q "^  add mission P" err \
  && pass "the scope refusal is located in the local file" || fail "scope: $(cat err)"
run "a viewer cannot submit" 1 submit good.csl --token-file viewer.token
grep -q "refused the request: user 'viewer' is a viewer" err || fail "viewer: $(cat err)"

# The dry run prints what cslc analyze --patch prints for the same state. The run goes
# on meanwhile (at --speed 5): both are taken again until they saw the same state.
same_dry_run() {
  "$cslc" submit warned.csl --dry-run "${root[@]}" $1 > dry.out 2> dry.err || return 1
  "$cslc" analyze zones.csl --state run --patch warned.csl $1 > analyze.out 2> /dev/null
  cmp -s dry.out analyze.out
}
until_true 20 same_dry_run "" && pass "the dry run's text is cslc analyze --patch's" \
  || fail "dry run text: $(diff dry.out analyze.out)"
grep -q "warning\[dead-transition\] transition TW can never fire.* at warned.csl:3:[0-9]*" dry.out \
  || fail "the dry run does not name the local file: $(cat dry.out)"
until_true 20 same_dry_run "--format json" && pass "the dry run's JSON is cslc analyze --patch --format json's" \
  || fail "dry run json: $(diff dry.out analyze.out)"
ls run/rpl/*.xml > /dev/null 2>&1 && fail "a dry run wrote into the RPL folder"

# A warned patch: refused without a terminal (naming --yes), sent with --yes.
run "a warned patch without a terminal" 1 submit warned.csl "${root[@]}"
grep -q "not a terminal.*--yes" err && pass "confirmation refused without a terminal" || fail "warned: $(cat err)"
ls run/rpl/*.xml > /dev/null 2>&1 && fail "the refused patch was written"
# On a terminal (script(1) gives it one) cslc asks; "n" sends nothing.
printf 'n\n' | script -qec "'$cslc' submit warned.csl --token-file root.token" /dev/null > tty.out 2>&1
code=$?
[[ $code == 1 ]] && grep -q "Submit it? \[y/N\]" tty.out && grep -q "not submitted" tty.out \
  && ! ls run/rpl/*.xml > /dev/null 2>&1 && pass "on a terminal cslc asks, and 'n' sends nothing" \
  || fail "terminal confirmation: exit $code: $(cat tty.out)"
printf 'y\n' | script -qec "'$cslc' submit warned.csl --token-file root.token" /dev/null > tty.out 2>&1
code=$?
[[ $code == 0 ]] && grep -q "warned.csl: submitted as patch" tty.out && pass "on a terminal 'y' submits it" \
  || fail "terminal confirmation 'y': exit $code: $(cat tty.out)"
sed 's/TW/TW2/' warned.csl > warned2.csl
run "a warned patch with --yes" 0 submit warned2.csl --yes --wait "${root[@]}"
# A location the server has in the engine's own files is sent unlocated, never printed
# against a line of the local file.
run "a duplicate id" 1 submit warned2.csl --yes "${root[@]}"
grep -q "^warned2.csl:3:[0-9]*: error: command 1 (line 3): duplicate id 'TW2'" err && grep -q "^note: 'TW2' declared here" err \
  && pass "the note at the engine's file is unlocated" || fail "duplicate: $(cat err)"

# A good patch with --wait: applied when it returns.
run "submit --wait" 0 submit good.csl --wait "${root[@]}"
grep -q "^good.csl: submitted as patch [0-9]*" out && grep -q "^patch [0-9]* applied in cycle" out \
  && pass "submit --wait reports the patch applied" || fail "wait: $(cat out)"
"$cslc" state --format json --tasks "${root[@]}" | grep -q '"id": "p1"' \
  && pass "the patch's task is in the state when --wait returns" || fail "no task p1 after --wait"

# state and history.
run "state as text" 0 state "${root[@]}"
grep -q "^task     mission          created  assigned agent      " out && grep -q "^p1  " out \
  && grep -q "^vehicles" out && grep -q "^missions" out && pass "state: summary.txt's task table" \
  || fail "state text: $(cat out)"
run "state --vehicles --format json" 0 state --vehicles --format json "${root[@]}"
grep -q '"resources"' out && ! grep -q '"tasks"' out || fail "state --vehicles json: $(head -c 300 out)"
run "state --format xml --tasks" 0 state --format xml --tasks --token-file viewer.token
grep -q "^<Task_State " out && grep -q '<TASK id="p1"' out || fail "state xml: $(head -c 300 out)"
run "state --format xml with two parts" 2 state --format xml --tasks --vehicles "${root[@]}"
run "history" 0 history --from 0 --to 100000 "${root[@]}"
grep -q "patch [0-9]* applied .*root" out && grep -q "task p1 (P) created todo" out \
  && pass "history: who applied what" || fail "history: $(cat out)"
run "history --format json" 0 history --format json "${root[@]}"
grep -q '"task_events"' out || fail "history json: $(head -c 300 out)"
kill -TERM "$server_pid"
wait "$server_pid" 2> /dev/null

# watch: sees a submitted patch's task appear, survives a restart of the server, and
# ends with exit 0 on SIGINT. The engine alone.
serve engine --initial zones.csl --out eng --no-sync --serve 127.0.0.1:0
port=${base##*:}
export CSL_SERVER=$base
# --since 0: every event of this server, however late watch connects.
"$cslc" watch --since 0 --retry 0.1 "${root[@]}" > watch.out 2> watch.err &
watch_pid=$!
pids+=($watch_pid)
cat > a.csl <<'PATCH'
rpl {
  add mission A = visit point (35.71, -120.77);
  add token a1 in A;
}
PATCH
sed 's/A\b/B/g; s/a1/b1/' a.csl > b.csl
"$cslc" submit a.csl --wait "${root[@]}" > /dev/null 2> err || fail "submit a.csl: $(cat err)"
until_true 20 grep -q "task a1 (A) created todo" watch.out && pass "watch sees the patch's task appear" \
  || fail "watch: $(cat watch.out watch.err)"
grep -q "patch [0-9]* applied .*root" watch.out || fail "watch does not say who applied the patch: $(cat watch.out)"
kill -TERM "$server_pid"
wait "$server_pid" 2> /dev/null
until_true 20 grep -q "reconnecting" watch.err || fail "watch did not notice the server going: $(cat watch.err)"
serve engine2 --initial zones.csl --out eng --no-sync --serve "127.0.0.1:$port"
# Once the stream is open again, the next patch's events come on it.
until_true 20 grep -q "reconnected to $base" watch.err || fail "watch does not say it reconnected: $(cat watch.err)"
"$cslc" submit b.csl --wait "${root[@]}" > /dev/null 2> err || fail "submit b.csl after the restart: $(cat err)"
until_true 20 grep -q "task b1 (B) created todo" watch.out && pass "watch survives the server's restart" \
  || fail "watch after the restart: $(cat watch.out watch.err)"
kill -INT "$watch_pid"
code=0
wait "$watch_pid" || code=$?
[[ $code == 0 ]] && pass "watch exits 0 on SIGINT" || fail "watch exited $code on SIGINT: $(cat watch.err)"
kill -TERM "$server_pid"
wait "$server_pid" 2> /dev/null

[[ -n ${CSL_CLIENT_TEST_KEEP:-} ]] && { cp -r "$work/." "$CSL_CLIENT_TEST_KEEP/"; }
blackbox_exit
