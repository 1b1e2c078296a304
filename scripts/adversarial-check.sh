#!/usr/bin/env bash
# Issue 11's hidden cases, tried as a hostile user would, against a build:
#   scripts/adversarial-check.sh [BUILD_DIR]       (default: build)
# Each check prints PASS or FAIL with what it saw; the exit code is the number of
# failures (0: all passed; capped at 100). Everything runs in one temporary folder that is
# removed at the end, every command is bounded by `timeout`, and no process outlives the
# script. Needs the build's cslc, cslrun and bench/frontend/csl_generate_controller, and
# sqlite3, xmllint and GNU time (scripts/setup.sh). Takes about two minutes on the
# project's 2 cores: it is not part of scripts/test.sh.
#   CSL_ADVERSARIAL_ONLY=REGEX  runs only the checks whose name matches.
set -u
cd "$(dirname "$0")/.."
root=$PWD
build=$(cd "${1:-build}" && pwd)
cslc=$build/tools/cslc/cslc
cslrun=$build/tools/cslrun/cslrun
generate=$build/bench/frontend/csl_generate_controller
for tool in "$cslc" "$cslrun"; do
  [[ -x $tool ]] || { echo "adversarial-check: $tool is missing (build it first)" >&2; exit 100; }
done
for tool in sqlite3 xmllint /usr/bin/time timeout; do
  command -v "$tool" >/dev/null || { echo "adversarial-check: $tool is missing (scripts/setup.sh)" >&2; exit 100; }
done

W=$(mktemp -d /tmp/csl-adversarial.XXXXXX)
cleanup() {
  jobs -p | xargs -r kill 2>/dev/null
  wait 2>/dev/null
  chmod -R u+rwx "$W" 2>/dev/null
  rm -rf "$W"
}
trap cleanup EXIT
only=${CSL_ADVERSARIAL_ONLY:-}
passed=0
failed=0
failures=()

pass() { echo "PASS  $1${2:+  ($2)}"; passed=$((passed + 1)); }
fail() { echo "FAIL  $1: $2"; failed=$((failed + 1)); failures+=("$1"); }
wanted() { [[ -z $only || $1 =~ $only ]]; }

# run SECONDS CMD...: runs CMD bounded, its output in $W/out and $W/err, its status in $rc.
run() {
  local seconds=$1
  shift
  timeout -k 5 "$seconds" "$@" >"$W/out" 2>"$W/err"
  rc=$?
}
# The error output shows no crash, no uncaught exception, no abort.
clean_error() {
  ! grep -q -E "terminate called|what\(\)|Aborted|Segmentation|core dumped|AddressSanitizer" "$W/err"
}
# expect_exit NAME CODE [PATTERN]: the last `run` ended with CODE, cleanly, and its error
# output matches PATTERN (extended regex) when given.
expect_exit() {
  local name=$1 code=$2 pattern=${3:-}
  if [[ $rc -ne $code ]]; then
    fail "$name" "exit $rc, expected $code: $(head -c 300 "$W/err" | tr '\n' ' ')"
  elif ! clean_error; then
    fail "$name" "crashed: $(head -c 300 "$W/err" | tr '\n' ' ')"
  elif [[ -n $pattern ]] && ! grep -q -E -- "$pattern" "$W/err"; then
    fail "$name" "no /$pattern/ in: $(head -c 300 "$W/err" | tr '\n' ' ')"
  else
    pass "$name" "exit $rc"
  fi
}
# timed CMD...: runs a bounded CMD (its status in $rc) and sets $t to its wall seconds.
timed() {
  local start end
  start=$(date +%s.%N)
  timeout -k 5 120 "$@" >"$W/out" 2>"$W/err"
  rc=$?
  end=$(date +%s.%N)
  t=$(echo "$start $end" | awk '{printf "%.2f", $2 - $1}')
}
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }

# fresh NAME: a new run folder $W/NAME with rpl/ and out/ ($R and $O).
fresh() {
  rm -rf "${W:?}/$1"
  mkdir -p "$W/$1/rpl" "$W/$1/out"
  R=$W/$1/rpl
  O=$W/$1/out
}
fig5=$root/examples/fig5-constrained-concurrency.xml
engine() {  # engine SECONDS UNTIL [more options]: the engine on $R/$O without a CCS
  local seconds=$1 until=$2
  shift 2
  run "$seconds" "$cslrun" --initial "$fig5" --rpl-dir "$R" --out "$O" --clock simulated \
    --until "$until" -q --no-sync "$@"
}
journal_count() { sqlite3 "$O/journal.sqlite" "$1" 2>/dev/null; }

# A patch that applies to Figure 5: one more mission with a token.
good_patch=$W/good-patch.xml
cat >"$good_patch" <<'EOF'
<RPL>
  <ADD_ACTION><MISSION mid="Extra"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.71" LON="-120.78"/></TRAVEL></MISSION></ADD_ACTION>
  <ADD_ACTION><TOKEN mid="Extra" id="x1"/></ADD_ACTION>
</RPL>
EOF
printf 'VICTIM: must not change\n' >"$W/victim"
printf 'SECRET-3f9a line one\nSECRET-3f9a line two\n' >"$W/secret"
chmod 600 "$W/secret"
victim_sum=$(sha256sum <"$W/victim")
victim_unchanged() { [[ $(sha256sum <"$W/victim") == "$victim_sum" ]]; }
# no_secret_in DIR: no file under DIR (journal included) holds the secret or the environment.
no_secret_in() {
  ! grep -r -a -q -e "SECRET-3f9a" -e "CSL_ADVERSARIAL_ENV_MARK" "$1"
}
export CSL_ADVERSARIAL_ENV_MARK=1

echo "adversarial-check: $build, in $W"

# --- 1. Deep composites built by flat commands -------------------------------------
flat_chain() {  # flat_chain N: one RPL patch of N flat ADD_ACTIONs, c{i} into c{i-1}
  awk -v n="$1" 'BEGIN {
    print "<RPL>"
    print "<ADD_ACTION><MISSION mid=\"c0\"/></ADD_ACTION>"
    for (i = 1; i < n; i++) printf "<ADD_ACTION parent=\"c%d\"><MISSION mid=\"c%d\"/></ADD_ACTION>\n", i - 1, i
    print "</RPL>"
  }'
}
if wanted deep; then
  flat_chain 10000 >"$W/deep10k.xml"
  run 30 "$cslc" check "$W/deep10k.xml"
  expect_exit "deep: cslc check of a 10,000-level flat patch refuses it" 1 "nested at least 251 levels"
  run 30 "$cslc" analyze "$good_patch" --patch "$W/deep10k.xml"
  if [[ $rc -eq 1 ]] && clean_error; then pass "deep: cslc analyze --patch of it refuses it" "exit 1"
  else fail "deep: cslc analyze --patch of it refuses it" "exit $rc: $(head -c 200 "$W/err")"; fi
  fresh deep
  cp "$W/deep10k.xml" "$R/1.xml"
  engine 60 2
  if [[ $rc -eq 0 ]] && clean_error && [[ -f $R/1.xml.rejected.txt ]] &&
     [[ $(journal_count "SELECT outcome FROM patches WHERE number = 1") == rejected ]]; then
    pass "deep: the engine rejects it (not committed)" "exit 0, 1.xml.rejected.txt"
  else
    fail "deep: the engine rejects it (not committed)" "exit $rc, $(ls "$R" | tr '\n' ' ') $(head -c 200 "$W/err")"
  fi
  cp "$good_patch" "$R/2.xml"
  engine 60 4
  if [[ $rc -eq 0 ]] && clean_error &&
     [[ $(journal_count "SELECT outcome FROM patches WHERE number = 2") == applied ]]; then
    pass "deep: the run resumes and applies the next patch" "exit 0"
  else
    fail "deep: the run resumes and applies the next patch" "exit $rc: $(head -c 300 "$W/err")"
  fi
  # At the highest --max-depth the chain is applied, and every output reads back.
  fresh deep1000
  flat_chain 1000 >"$R/1.xml"
  engine 60 1 --max-depth 1000
  if [[ $rc -eq 0 ]] && [[ $(journal_count "SELECT outcome FROM patches WHERE number = 1") == applied ]] &&
     timeout 30 "$cslc" --max-depth 1000 check -q "$O/controller.xml" 2>"$W/err"; then
    pass "deep: 1,000 levels under --max-depth 1000 apply and controller.xml reads back"
  else
    fail "deep: 1,000 levels under --max-depth 1000 apply and controller.xml reads back" \
      "exit $rc: $(head -c 300 "$W/err")"
  fi
  run 10 "$cslc" --max-depth 1001 check "$fig5"
  expect_exit "deep: --max-depth past 1,000 is refused (a usage error)" 2 "1000|1,000"
fi

# --- 2. Numbers that enter the state -----------------------------------------------
fleet_with() {  # fleet_with ATTRIBUTES: a one-vehicle fleet file
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<Resource_State agent_ID="fleet" send_time="0">
  <RESOURCE $1 />
</Resource_State>
EOF
}
if wanted numbers; then
  good='agent_id="u1" status="idle" status_time="0" lat="35.697" lon="-120.795" alt="100" yaw="90" velocity="20"'
  fleet_with "$good" >"$W/fleet-ok.xml"
  fresh fleet-ok
  run 60 "$cslrun" --sim --initial "$fig5" --fleet "$W/fleet-ok.xml" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync
  expect_exit "numbers: a valid one-vehicle fleet runs" 0
  for bad in 'lat="91"' 'lat="-90.5"' 'lon="180.5"' 'lat="nan"' 'lon="inf"' 'alt="1e400"' \
             'yaw="nan"' 'velocity="1e-300"' 'velocity="0"' 'velocity="-20"' 'velocity="1e300"' \
             'agent_id=""' 'status_time="nan"' 'lat="0x10"'; do
    key=${bad%%=*}
    attributes=$(sed -E "s/$key=\"[^\"]*\"/$bad/" <<<"$good")
    fleet_with "$attributes" >"$W/fleet-bad.xml"
    fresh fleet-bad
    run 30 "$cslrun" --sim --initial "$fig5" --fleet "$W/fleet-bad.xml" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync
    expect_exit "numbers: a fleet with $bad is refused with a location" 1 "fleet-bad.xml:[0-9]+:[0-9]+"
  done
  # The same vehicle joining mid-run (--vehicle-joins) is checked the same way.
  fresh joins-bad
  run 30 "$cslrun" --sim --initial "$fig5" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync \
    --vehicle-joins "2:uav3:91:-120.77:90"
  expect_exit "numbers: --vehicle-joins with lat 91 is refused" 1 "vehicle-joins"
  fresh joins-bad
  run 30 "$cslrun" --sim --initial "$fig5" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync \
    --vehicle-joins "2:uav3:35.7:-120.77:90:1e-300"
  expect_exit "numbers: --vehicle-joins with speed 1e-300 is refused" 1 "vehicle-joins"
  # A scripted CCS (--test-ccs) reports numbers too.
  for bad in "cost nan" "cost 1e400" "cost -1" "step -1" "step 1.5" "step 99999999999999999999"; do
    printf 'at 1 assign 1 uav1 %s\n' "$bad" >"$W/ccs.txt"
    fresh ccs-bad
    engine 20 2 --test-ccs "$W/ccs.txt"
    expect_exit "numbers: a --test-ccs report with $bad is refused with a location" 1 "ccs.txt:1:[0-9]+"
  done
  # No journal ever holds a NaN (JSON null) after a run with a real fleet.
  fresh no-null
  run 60 "$cslrun" --sim --initial "$fig5" --rpl-dir "$R" --out "$O" --until done -q --no-sync
  if [[ $rc -eq 0 ]] && ! sqlite3 "$O/journal.sqlite" "SELECT report FROM ccs_reports" | grep -q null; then
    pass "numbers: Figure 5 until done, no null in the journal's CCS reports"
  else
    fail "numbers: Figure 5 until done, no null in the journal's CCS reports" "exit $rc"
  fi
fi

# --- 3. Read errors and corrupt journal values: a clear error, exit 1 ----------------
if wanted exceptions; then
  run 10 "$cslc" check /proc/self/mem
  expect_exit "exceptions: cslc check /proc/self/mem" 1 "/proc/self/mem"
  run 10 "$cslc" analyze "$fig5" --patch /proc/self/mem
  expect_exit "exceptions: cslc analyze --patch /proc/self/mem" 1 "/proc/self/mem"
  run 10 "$cslc" to-text /proc/self/mem
  expect_exit "exceptions: cslc to-text /proc/self/mem" 1 "/proc/self/mem"
  run 10 "$cslc" check "$W"
  expect_exit "exceptions: cslc check of a directory" 1
  run 20 "$cslc" check /dev/zero
  expect_exit "exceptions: cslc check /dev/zero (endless)" 1
  fresh mem
  run 10 "$cslrun" --initial /proc/self/mem --rpl-dir "$R" --out "$O" --clock simulated --until 1 -q --no-sync
  expect_exit "exceptions: cslrun --initial /proc/self/mem" 1 "/proc/self/mem"
  fresh mem
  run 10 "$cslrun" --sim --initial "$fig5" --fleet /proc/self/mem --rpl-dir "$R" --out "$O" --until 1 -q --no-sync
  expect_exit "exceptions: cslrun --fleet /proc/self/mem" 1 "/proc/self/mem"
  fresh mem
  run 10 "$cslrun" --initial "$fig5" --test-ccs /proc/self/mem --rpl-dir "$R" --out "$O" --clock simulated --until 1 -q --no-sync
  expect_exit "exceptions: cslrun --test-ccs /proc/self/mem" 1 "/proc/self/mem"
  fresh mem
  run 10 "$cslrun" --sim --initial "$fig5" --patch "1:/proc/self/mem" --rpl-dir "$R" --out "$O" --until 1 -q --no-sync
  expect_exit "exceptions: cslrun --patch 1:/proc/self/mem" 1 "/proc/self/mem"
  fresh mem
  cp "$good_patch" "$R/1.xml"
  engine 30 2
  [[ $rc -eq 0 ]] || fail "exceptions: a journal to damage" "exit $rc: $(head -c 200 "$W/err")"
  cp "$O/journal.sqlite" "$W/journal.good"
  while IFS='|' read -r what sql; do
    cp "$W/journal.good" "$O/journal.sqlite"
    rm -f "$O/journal.sqlite-wal" "$O/journal.sqlite-shm"
    sqlite3 "$O/journal.sqlite" "$sql" || fail "exceptions: journal $what" "sqlite3 failed: $sql"
    engine 20 4
    expect_exit "exceptions: a journal with $what is refused" 1 "journal.sqlite"
  done <<'EOF'
meta.period 'abc'|UPDATE meta SET value = 'abc' WHERE key = 'period'
meta.period '1e400'|UPDATE meta SET value = '1e400' WHERE key = 'period'
meta.period 'nan'|UPDATE meta SET value = 'nan' WHERE key = 'period'
meta.period '-0.25'|UPDATE meta SET value = '-0.25' WHERE key = 'period'
meta.period ''|UPDATE meta SET value = '' WHERE key = 'period'
patches.file 'abc'|UPDATE patches SET file = 'abc' WHERE number = 1
patches.file of 20 digits|UPDATE patches SET file = '12345678901234567890' WHERE number = 1
progress.next_cycle -5|UPDATE progress SET next_cycle = -5
progress.next_cycle '1e400'|UPDATE progress SET next_cycle = '1e400'
progress.next_rpl 'abc'|UPDATE progress SET next_rpl = 'abc'
patches.time 'nan'|UPDATE patches SET time = 'nan' WHERE number = 1
an applied patch's text 'garbage'|UPDATE patches SET text = 'garbage' WHERE number = 1
EOF
  # A CCS report in the journal nested 200,000 levels deep: a clear error, not a crash.
  fresh deep-report
  printf 'rule assign uav1 after 0.5\n' >"$W/assign.txt"
  engine 30 2 --test-ccs "$W/assign.txt"
  awk 'BEGIN { printf "UPDATE ccs_reports SET report = \047"; for (i = 0; i < 200000; i++) printf "[";
               for (i = 0; i < 200000; i++) printf "]"; print "\047 WHERE cycle = (SELECT MIN(cycle) FROM ccs_reports);" }' |
    sqlite3 "$O/journal.sqlite"
  engine 30 4 --test-ccs "$W/assign.txt"
  expect_exit "exceptions: a journaled CCS report nested 200,000 levels deep is refused" 1 "CCS report"
  for journal in empty foreign text; do
    fresh "journal-$journal"
    case $journal in
      empty) : >"$O/journal.sqlite" ;;
      foreign) sqlite3 "$O/journal.sqlite" "CREATE TABLE meta(a, b); INSERT INTO meta VALUES (1, 2);" ;;
      text) printf 'not a database\n' >"$O/journal.sqlite" ;;
    esac
    sum=$(sha256sum <"$O/journal.sqlite")
    engine 20 1
    expect_exit "exceptions: a $journal journal.sqlite is refused" 1 "journal.sqlite"
    [[ $(sha256sum <"$O/journal.sqlite") == "$sum" ]] ||
      fail "exceptions: the $journal journal.sqlite is left as it was" "it changed"
  done
fi

# --- 4. A closed standard output -----------------------------------------------------
if wanted sigpipe; then
  fresh pipe
  set -o pipefail
  timeout -k 5 60 "$cslrun" --initial "$fig5" --rpl-dir "$R" --out "$O" --clock simulated \
    --until 200 --no-sync 2>"$W/err" | head -c 10 >/dev/null
  statuses=("${PIPESTATUS[@]}")
  set +o pipefail
  rc=${statuses[0]}
  last=$(journal_count "SELECT next_cycle FROM progress")
  if [[ $rc -eq 0 ]] && clean_error && [[ $last -ge 800 ]]; then
    pass "sigpipe: cslrun | head -c 10 runs to its end" "exit 0, next_cycle $last"
  else
    fail "sigpipe: cslrun | head -c 10 runs to its end" "exit $rc, next_cycle $last"
  fi
  set -o pipefail
  timeout -k 5 30 "$cslc" to-xml "$root/examples/paper-example.csl" 2>"$W/err" | head -c 10 >/dev/null
  rc=${PIPESTATUS[0]}
  set +o pipefail
  if [[ $rc -ne 141 && $rc -le 1 ]] && clean_error; then pass "sigpipe: cslc to-xml | head -c 10" "exit $rc"
  else fail "sigpipe: cslc to-xml | head -c 10" "exit $rc"; fi
fi

# --- 5. Links planted where the engine writes ------------------------------------------
bad_patch='<RPL><ADD_ACTION><MISSION/></ADD_ACTION></RPL>'
if wanted write-links; then
  fresh lock
  ln -s "$W/victim" "$R/.cslrun.lock"
  ln -s "$W/victim" "$O/.cslrun.lock"
  engine 20 1
  if [[ $rc -eq 0 ]] && victim_unchanged; then pass "write-links: .cslrun.lock -> victim" "victim unchanged"
  else fail "write-links: .cslrun.lock -> victim" "exit $rc, victim changed: $(head -c 100 "$W/victim")"; fi
  fresh tmp
  echo "$bad_patch" >"$R/1.xml"
  for i in 1 2 3; do ln -s "$W/victim" "$R/$i.xml.rejected.txt.tmp"; done
  ln -s "$W/victim" "$R/.1.xml.rejected.txt.tmp"
  engine 20 1
  if [[ $rc -eq 0 ]] && victim_unchanged && [[ -f $R/1.xml.rejected.txt && ! -L $R/1.xml.rejected.txt ]]; then
    pass "write-links: N.xml.rejected.txt.tmp -> victim" "victim unchanged"
  else fail "write-links: N.xml.rejected.txt.tmp -> victim" "exit $rc"; fi
  fresh final
  echo "$bad_patch" >"$R/1.xml"
  ln -s "$W/victim" "$R/1.xml.rejected.txt"
  for f in controller.xml tasks.xml tokens.xml resources.xml; do ln -s "$W/victim" "$O/$f"; done
  engine 20 1
  if victim_unchanged; then pass "write-links: rejection file and outputs -> victim" "exit $rc, victim unchanged"
  else fail "write-links: rejection file and outputs -> victim" "victim changed"; fi
  for f in journal.sqlite journal.sqlite-wal journal.sqlite-shm; do
    fresh "journal-link"
    ln -s "$W/victim" "$O/$f"
    engine 20 1
    if [[ $rc -eq 1 ]] && clean_error && victim_unchanged; then pass "write-links: $f -> victim is refused" "exit 1"
    else fail "write-links: $f -> victim is refused" "exit $rc, $(head -c 200 "$W/err")"; fi
  done
  # (cslc -o FILE writes where the user points, through a link like cc -o: not checked.)
  # Folder locks hold with no lock file to delete: a second engine on the same folders stops.
  fresh locked
  timeout -k 5 60 "$cslrun" --initial "$fig5" --rpl-dir "$R" --out "$O" --clock wall --until 20 -q --no-sync \
    >/dev/null 2>&1 &
  first=$!
  for _ in $(seq 100); do [[ -f $O/journal.sqlite ]] && break; sleep 0.1; done
  rm -f "$R"/.*lock* "$O"/.*lock* 2>/dev/null
  engine 20 1
  kill "$first" 2>/dev/null
  wait "$first" 2>/dev/null
  expect_exit "write-links: a second engine on the same folders stops" 1 "locked"
fi

# --- 6. Links and oversized files where the engine reads ------------------------------
if wanted read-links; then
  for target in "$W/secret" /proc/self/environ; do
    fresh read-link
    ln -s "$target" "$R/1.xml"
    engine 20 2
    mode=$(stat -c %a "$R/1.xml.rejected.txt" 2>/dev/null)
    if [[ $rc -eq 0 ]] && no_secret_in "$W/read-link" && [[ $mode == 600 ]]; then
      pass "read-links: rpl/1.xml -> $target is rejected unread" "rejection file $mode, nothing copied"
    else
      fail "read-links: rpl/1.xml -> $target is rejected unread" "exit $rc, mode '$mode', copied: $(grep -r -a -l -e SECRET-3f9a -e CSL_ADVERSARIAL_ENV_MARK "$W/read-link" | tr '\n' ' ')"
    fi
  done
  fresh hard-link
  if ln "$W/secret" "$R/1.xml" 2>/dev/null; then
    engine 20 2
    # A hard link is a regular file of the folder: whatever it says is the operator's.
    if [[ $rc -eq 0 ]] && clean_error; then pass "read-links: a hard link is read as a patch" "exit 0"
    else fail "read-links: a hard link is read as a patch" "exit $rc"; fi
  fi
  fresh fifo
  mkfifo "$R/1.xml"
  engine 20 2
  if [[ $rc -eq 0 ]] && clean_error; then pass "read-links: a FIFO as rpl/1.xml does not block the engine" "exit 0"
  else fail "read-links: a FIFO as rpl/1.xml does not block the engine" "exit $rc"; fi
  fresh dir
  mkdir "$R/1.xml"
  engine 20 2
  if [[ $rc -eq 0 ]] && clean_error; then pass "read-links: a directory as rpl/1.xml is rejected" "exit 0"
  else fail "read-links: a directory as rpl/1.xml is rejected" "exit $rc"; fi
  # A patch past the reader's size limit is refused and not copied whole into the journal.
  fresh big
  { echo '<RPL><!--'; head -c 17000000 /dev/zero | tr '\0' 'x'; echo '--></RPL>'; } >"$R/1.xml"
  engine 30 2
  size=$(stat -c %s "$O/journal.sqlite" 2>/dev/null)
  if [[ $rc -eq 0 && -n $size && $size -lt 2000000 ]] &&
     [[ $(journal_count "SELECT outcome FROM patches WHERE number = 1") == rejected ]]; then
    pass "read-links: a 17 MB patch (past the folder's 16 MiB) is rejected, not journaled" "journal $size bytes"
  else fail "read-links: a 17 MB patch (past the folder's 16 MiB) is rejected, not journaled" "exit $rc, journal $size bytes"; fi
fi

# Signal files (the signals folder beside the RPL folder) are numbers that enter the state.
if wanted numbers; then
  fresh signals
  S=$R.signals
  mkdir -p "$S"
  printf '{"value": true, "lat": 91, "lon": 0}' >"$S/a.json"
  printf '{"value": true, "lat": 1e400, "lon": 0}' >"$S/b.json"
  printf '{"value": true, "lat": NaN, "lon": 0}' >"$S/c.json"
  printf '<SIGNAL value="true" lat="nan" lon="0"/>' >"$S/d.xml"
  awk 'BEGIN { printf "{\"value\": "; for (i = 0; i < 30000; i++) printf "["; for (i = 0; i < 30000; i++) printf "]"; print "}" }' >"$S/e.json"
  engine 20 1
  rejected=$(find "$S" -name '*.rejected.txt' | wc -l)
  if [[ $rc -eq 0 ]] && clean_error && [[ $rejected -eq 5 ]] &&
     [[ $(journal_count "SELECT COUNT(*) FROM signals") -eq 0 ]]; then
    pass "numbers: signal files with lat 91, 1e400, NaN, nan, 30,000-deep JSON are refused" "5 rejection files"
  else fail "numbers: signal files with lat 91, 1e400, NaN, nan, 30,000-deep JSON are refused" "exit $rc, $rejected rejection files"; fi
fi

# --- 7. Restarts -----------------------------------------------------------------------
if wanted restarts; then
  fresh timed
  for i in 1 2 3; do
    run 60 "$cslrun" --sim --initial "$fig5" --patch "20:$good_patch" --rpl-dir "$R" --out "$O" \
      --until 60 -q --no-sync
  done
  applied=$(journal_count "SELECT COUNT(*) FROM patches WHERE outcome = 'applied'")
  files=$(find "$R" -name '[0-9]*.xml' | wc -l)
  if [[ $applied -eq 1 && $files -eq 1 ]]; then pass "restarts: a timed patch over three runs of one command is applied once" "1 applied, 1 file"
  else fail "restarts: a timed patch over three runs of one command is applied once" "$applied applied, $files files, last exit $rc: $(head -c 200 "$W/err")"; fi
  # kill -9 in the middle, then the same command: resumed (or refused), never resubmitted.
  fresh killed
  timeout -k 5 60 "$cslrun" --sim --initial "$fig5" --patch "1:$good_patch" --rpl-dir "$R" --out "$O" \
    --until 400 -q --no-sync --speed 50 >/dev/null 2>&1 &
  victim_pid=$!
  for _ in $(seq 200); do [[ -f $R/1.xml ]] && break; sleep 0.1; done
  sleep 0.5
  kill -9 "$victim_pid" 2>/dev/null
  wait "$victim_pid" 2>/dev/null
  for i in 1 2 3; do
    run 60 "$cslrun" --sim --initial "$fig5" --patch "1:$good_patch" --rpl-dir "$R" --out "$O" \
      --until 400 -q --no-sync
  done
  files=$(find "$R" -name '[0-9]*.xml' | wc -l)
  if [[ $files -eq 1 ]] && clean_error && [[ $rc -le 1 ]]; then
    pass "restarts: after kill -9, three restarts submit nothing again" "1 file, last exit $rc"
  else fail "restarts: after kill -9, three restarts submit nothing again" "$files files, exit $rc: $(head -c 200 "$W/err")"; fi
fi

# --- 8. One long line -------------------------------------------------------------------
one_line_errors() {  # one_line_errors N: a one-line RPL patch with N errors (MISSION without mid)
  awk -v n="$1" 'BEGIN { printf "<RPL>"; for (i = 0; i < n; i++) printf "<ADD_ACTION><MISSION/></ADD_ACTION>"; print "</RPL>" }'
}
if wanted long-line; then
  one_line_errors 16000 >"$W/long16k.xml"
  one_line_errors 64000 >"$W/long64k.xml"
  timed "$cslc" check "$W/long16k.xml"
  lines=$(wc -l <"$W/err")
  if [[ $rc -eq 1 ]] && below "$t" 2 && [[ $lines -lt 1000 ]]; then pass "long-line: cslc check of 16,000 errors on one line" "$t s, $lines lines"
  else fail "long-line: cslc check of 16,000 errors on one line" "exit $rc, $t s, $lines lines"; fi
  timed "$cslc" check "$W/long64k.xml"
  if [[ $rc -eq 1 ]] && below "$t" 5; then pass "long-line: cslc check of 64,000 errors on one line" "$t s"
  else fail "long-line: cslc check of 64,000 errors on one line" "exit $rc, $t s"; fi
  fresh long
  cp "$W/long16k.xml" "$R/1.xml"
  timed "$cslrun" --initial "$fig5" --rpl-dir "$R" --out "$O" --clock simulated --until 1 -q --no-sync
  size=$(stat -c %s "$R/1.xml.rejected.txt" 2>/dev/null)
  dsize=$(journal_count "SELECT LENGTH(diagnostics) FROM patches WHERE number = 1")
  if [[ $rc -eq 0 ]] && below "$t" 2 && [[ -n $size && $size -lt 200000 && ${dsize:-0} -lt 200000 ]]; then
    pass "long-line: the engine rejects the 16,000-error line" "$t s, rejection file $size bytes, journaled diagnostics $dsize"
  else fail "long-line: the engine rejects the 16,000-error line" "exit $rc, $t s, rejection $size bytes, diagnostics $dsize"; fi
  # An MCL document of 16,000 missions on one line, 2 errors each, through analyze.
  awk 'BEGIN { printf "<MCL>"; for (i = 0; i < 16000; i++) printf "<MISSION mid=\"m%d\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"95\" LON=\"-200\"/></TRAVEL></MISSION>", i; print "</MCL>" }' >"$W/mcl16k.xml"
  timed "$cslc" analyze "$W/mcl16k.xml"
  if [[ $rc -eq 1 ]] && below "$t" 5; then pass "long-line: cslc analyze of a 16,000-mission line of errors" "$t s"
  else fail "long-line: cslc analyze of a 16,000-mission line of errors" "exit $rc, $t s"; fi
fi

# --- 9. Pre-patch warnings --------------------------------------------------------------
dense_patch() {  # dense_patch N: N missions with a token each, N transitions joining all of them
  awk -v n="$1" 'BEGIN {
    print "<RPL>"
    for (m = 0; m < n; m++) printf "<ADD_ACTION><MISSION mid=\"m%d\"><TRAVEL DIMENSION=\"0\" REFERENCE=\"INERTIAL\"><POINT LAT=\"35.7\" LON=\"-120.78\"/></TRAVEL></MISSION></ADD_ACTION>\n", m
    for (t = 0; t < n; t++) {
      printf "<ADD_ACTION><TRANSITION id=\"t%d\"/></ADD_ACTION>\n", t
      for (m = 0; m < n; m++) printf "<ADD_ACTION><IARC id=\"i%d_%d\" mission=\"m%d\" transition=\"t%d\"><CONDITION onStatus=\"done\"/></IARC></ADD_ACTION>\n", t, m, m, t
      printf "<ADD_ACTION><OARC id=\"o%d\" transition=\"t%d\" mission=\"m%d\"/></ADD_ACTION>\n", t, t, (t + 1) % n
    }
    for (m = 0; m < n; m++) printf "<ADD_ACTION><TOKEN mid=\"m%d\" id=\"k%d\"/></ADD_ACTION>\n", m, m
    print "</RPL>"
  }'
}
if wanted dense; then
  echo '<MCL/>' >"$W/null.xml"
  for n in 60 90; do
    dense_patch $n >"$W/dense$n.xml"
    timed "$cslc" analyze "$W/null.xml" --patch "$W/dense$n.xml" --format json
    warnings=$(grep -o '"code"' "$W/out" | wc -l)
    if [[ $rc -le 1 ]] && clean_error && below "$t" 5 && [[ $warnings -lt 5000 ]]; then
      pass "dense: cslc analyze --patch of $n x $n joined missions" "$t s, $warnings findings"
    else fail "dense: cslc analyze --patch of $n x $n joined missions" "exit $rc, $t s, $warnings findings"; fi
  done
  fresh dense
  cp "$W/dense90.xml" "$R/1.xml"
  timed "$cslrun" --initial "$fig5" --rpl-dir "$R" --out "$O" --clock simulated --until 1 -q --no-sync
  dsize=$(journal_count "SELECT LENGTH(diagnostics) FROM patches WHERE number = 1")
  if [[ $rc -eq 0 ]] && below "$t" 10 && [[ ${dsize:-0} -lt 1000000 ]]; then
    pass "dense: the engine takes the 90 x 90 patch" "$t s, journaled diagnostics $dsize bytes"
  else fail "dense: the engine takes the 90 x 90 patch" "exit $rc, $t s, diagnostics $dsize bytes"; fi
fi

# --- 10. Sweep lanes --------------------------------------------------------------------
sweep() {  # sweep WIDTH: a 60 x 20 degree sweep area
  cat <<EOF
<MCL>
  <MISSION mid="wide"><TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="$1">
    <POINT LAT="-10" LON="-30"/><POINT LAT="-10" LON="30"/><POINT LAT="10" LON="30"/><POINT LAT="10" LON="-30"/>
  </TRAVEL></MISSION>
  <TOKEN mid="wide" id="1"/>
</MCL>
EOF
}
if wanted sweep; then
  for width in 1 0.2 1e-300; do
    sweep "$width" >"$W/sweep.xml"
    timed bash -c 'ulimit -v 3000000; exec "$@"' _ "$cslc" check "$W/sweep.xml"
    if [[ $rc -eq 1 ]] && clean_error && below "$t" 5 && grep -q -i lane "$W/err"; then
      pass "sweep: cslc check of WIDTH $width under ulimit -v 3000000" "$t s, refused"
    else fail "sweep: cslc check of WIDTH $width under ulimit -v 3000000" "exit $rc, $t s: $(head -c 200 "$W/err")"; fi
    fresh sweep
    timed bash -c 'ulimit -v 3000000; exec "$@"' _ "$cslrun" --sim --initial "$W/sweep.xml" \
        --rpl-dir "$R" --out "$O" --until 10 -q --no-sync
    if [[ $rc -eq 1 ]] && clean_error && below "$t" 5; then pass "sweep: cslrun --sim of WIDTH $width under ulimit -v 3000000" "$t s, refused"
    else fail "sweep: cslrun --sim of WIDTH $width under ulimit -v 3000000" "exit $rc, $t s: $(head -c 200 "$W/err")"; fi
  done
  # The same sweep added by a patch while the fleet flies: rejected in its cycle.
  fresh sweep-patch
  sweep 0.2 | sed -e 's/<MCL>/<RPL><ADD_ACTION>/' -e 's#</MCL>##' -e 's#<TOKEN#</ADD_ACTION><ADD_ACTION><TOKEN#' >"$R/1.xml"
  echo '</ADD_ACTION></RPL>' >>"$R/1.xml"
  timed bash -c 'ulimit -v 3000000; exec "$@"' _ "$cslrun" --sim --initial "$fig5" \
      --rpl-dir "$R" --out "$O" --until 10 -q --no-sync
  if [[ $rc -eq 0 ]] && below "$t" 10 && [[ -f $R/1.xml.rejected.txt ]]; then
    pass "sweep: the same sweep as a patch during a run is rejected" "$t s"
  else fail "sweep: the same sweep as a patch during a run is rejected" "exit $rc, $t s: $(head -c 200 "$W/err")"; fi
fi

# --- 11. Fleet size ---------------------------------------------------------------------
if wanted fleet-size; then
  fresh fleet200
  # --vehicles stops at 100: a fleet file of 200 vehicles, in rows 50 m apart.
  awk 'BEGIN {
    print "<Resource_State agent_ID=\"fleet\" send_time=\"0\">"
    for (i = 0; i < 200; i++)
      printf "<RESOURCE agent_id=\"uav%d\" status=\"idle\" status_time=\"0\" lat=\"%.5f\" lon=\"%.5f\" alt=\"100\" yaw=\"90\" velocity=\"20\"/>\n", i, 35.69 + (i % 20) * 0.00045, -120.795 + int(i / 20) * 0.00055
    print "</Resource_State>"
  }' >"$W/fleet200.xml"
  /usr/bin/time -f '%M %e' -o "$W/time" timeout -k 5 120 "$cslrun" --sim --fleet "$W/fleet200.xml" --ccs distributed \
    --initial "$fig5" --rpl-dir "$R" --out "$O" --until 60 -q --no-sync >"$W/out" 2>"$W/err"
  rc=$?
  read -r kb secs < <(tail -n 1 "$W/time")
  if [[ $rc -eq 0 ]] && [[ ${kb:-999999} -lt 204800 ]]; then pass "fleet-size: 200 vehicles on the distributed CCS" "$((kb / 1024)) MB max RSS, $secs s"
  else fail "fleet-size: 200 vehicles on the distributed CCS" "exit $rc, ${kb:-?} KB, ${secs:-?} s: $(head -c 200 "$W/err")"; fi
fi

# --- 12. Numeric edges -----------------------------------------------------------------
if wanted numeric-edges; then
  for option in "--until 1e19" "--until 1e400" "--until nan" "--until -1" "--period 1e-300" "--period 1e-400" \
                "--period nan" "--period inf" "--period 0" "--period 1e19" "--max-firings 99999999999999999999"; do
    fresh edge
    # shellcheck disable=SC2086 # the option and its value are two words
    run 20 "$cslrun" --initial "$fig5" --rpl-dir "$R" --out "$O" --clock simulated -q --no-sync $option
    # A usage error (exit 2) naming the option and its range, before anything starts.
    expect_exit "numeric-edges: cslrun $option is refused" 2 "${option%% *}.*(range|to)"
    if [[ $option == *e-400* ]] && grep -q -E "not a number$|not a number[^ ]" "$W/err"; then
      fail "numeric-edges: cslrun $option says only 'not a number'" "$(head -c 200 "$W/err")"
    fi
  done
  printf '\xef\xbb\xbf' >"$W/bom.csl"
  cat "$root/examples/paper-example.csl" >>"$W/bom.csl"
  run 10 "$cslc" check "$W/bom.csl"
  expect_exit "numeric-edges: a UTF-8 BOM in a .csl file is accepted" 0
  printf '\xef\xbb\xbf' >"$W/bom.xml"
  cat "$fig5" >>"$W/bom.xml"
  run 10 "$cslc" check "$W/bom.xml"
  expect_exit "numeric-edges: a UTF-8 BOM in a .xml file is accepted" 0
  cp "$good_patch" "$W/unreadable.xml"
  fresh unreadable
  run 20 "$cslrun" --sim --initial "$fig5" --patch "1:$W/missing.xml" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync
  expect_exit "numeric-edges: a missing --patch file is an error at start" 1 "missing.xml"
  if [[ -n $(ls "$R") ]]; then fail "numeric-edges: nothing submitted for a missing --patch file" "$(ls "$R")"; fi
  fresh unreadable
  run 20 "$cslrun" --sim --initial "$fig5" --patch "1:$W" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync
  expect_exit "numeric-edges: a directory as --patch file is an error at start" 1
  for t in nan -1 1e400; do
    fresh unreadable
    run 20 "$cslrun" --sim --initial "$fig5" --patch "$t:$good_patch" --rpl-dir "$R" --out "$O" --until 5 -q --no-sync
    expect_exit "numeric-edges: --patch $t:FILE is refused" 1
  done
fi

# --- 13. Dubins at exact tangencies ------------------------------------------------------
if wanted dubins; then
  # The property test against an endpoint-verified reference, built at -O2 and at -O3
  # -march=native (tests/sim_geometry/CMakeLists.txt).
  lattice=0
  for tests in "$build"/tests/sim_geometry/csl_sim_dubins_lattice_tests \
               "$build"/tests/sim_geometry/csl_sim_dubins_lattice_native_tests; do
    [[ -x $tests ]] || continue
    lattice=$((lattice + 1))
    run 300 "$tests" --gtest_filter='DubinsLattice.*'
    count=$(grep -c '^\[       OK \]' "$W/out")
    if [[ $rc -eq 0 && $count -gt 0 ]]; then pass "dubins: $(basename "$tests") lattice property tests" "$count passed"
    else fail "dubins: $(basename "$tests") lattice property tests" "exit $rc, $count passed"; fi
  done
  [[ $lattice -eq 2 ]] || fail "dubins: lattice property tests" "$lattice of the 2 test binaries in $build/tests/sim_geometry"
fi

# --- 14. A 100,000-mission controller ------------------------------------------------------
if wanted big; then
  [[ -x $generate ]] || fail "big: the generator" "$generate is missing"
  run 120 "$generate" 100000 "$W/m100000.csl"
  run 120 "$cslc" to-xml "$W/m100000.csl" -o "$W/m100000.xml"
  for file in m100000.xml m100000.csl; do
    /usr/bin/time -f '%U %S %M' -o "$W/time" timeout -k 5 120 "$cslc" check -q "$W/$file" >"$W/out" 2>"$W/err"
    rc=$?
    read -r user sys kb < <(tail -n 1 "$W/time")
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
    if [[ $file == *.xml ]]; then xml_cpu=$cpu xml_kb=$kb xml_rc=$rc; else text_cpu=$cpu text_kb=$kb text_rc=$rc; fi
  done
  /usr/bin/time -f '%U %S %M' -o "$W/time" timeout -k 5 120 xmllint --noout --dtdvalid "$root/frontend/xml/csl.dtd" \
    "$W/m100000.xml" >"$W/out" 2>"$W/err"
  read -r user sys lint_kb < <(tail -n 1 "$W/time")
  lint_cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
  for syntax in xml text; do
    if [[ $syntax == xml ]]; then c=$xml_cpu k=$xml_kb r=$xml_rc; else c=$text_cpu k=$text_kb r=$text_rc; fi
    if [[ $r -eq 0 ]] && below "$c" "$lint_cpu" && [[ $k -lt $lint_kb ]]; then
      pass "big: cslc check -q of 100,000 missions ($syntax) beats xmllint --dtdvalid" "$c s CPU, $((k / 1024)) MB; xmllint $lint_cpu s, $((lint_kb / 1024)) MB"
    else fail "big: cslc check -q of 100,000 missions ($syntax) beats xmllint --dtdvalid" "exit $r, $c s CPU, $((k / 1024)) MB; xmllint $lint_cpu s, $((lint_kb / 1024)) MB"; fi
  done
  run 60 "$cslc" --max-elements 1000 check -q "$W/m100000.xml"
  expect_exit "big: --max-elements 1000 refuses it with a location" 1 "m100000.xml:[0-9]+:[0-9]+"
  printf '<?xml version="1.0"?>\n<!DOCTYPE MCL [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]>\n<MCL><MISSION mid="&b;"/></MCL>\n' >"$W/entity.xml"
  run 10 "$cslc" check "$W/entity.xml"
  expect_exit "big: entity declarations stay refused" 1
fi

# --- 15. Figures labelled with their flags --------------------------------------------------
if wanted figures; then
  if grep -q -E 'Figure 5.*--no-sync' "$root/docs/PERFORMANCE.md" &&
     grep -q -E 'with fsync' "$root/docs/PERFORMANCE.md"; then
    pass "figures: the Figure 5 demo figures in docs/PERFORMANCE.md say --no-sync / with fsync"
  else fail "figures: the Figure 5 demo figures in docs/PERFORMANCE.md say --no-sync / with fsync" "not found"; fi
fi

# --- 16. Output errors -------------------------------------------------------------------
if wanted output-errors; then
  if [[ -w /dev/full ]]; then
    for command in to-xml to-text dot to-promela analyze; do
      input=$root/examples/paper-example.csl
      [[ $command == to-text ]] && input=$fig5
      timeout -k 5 10 "$cslc" $command "$input" >/dev/full 2>"$W/err"
      rc=$?
      expect_exit "output-errors: cslc $command > /dev/full" 1 "[Nn]o space|cannot write"
    done
    # fmt formats in place; '-' formats standard input to standard output.
    timeout -k 5 10 "$cslc" fmt - <"$root/examples/paper-example.csl" >/dev/full 2>"$W/err"
    rc=$?
    expect_exit "output-errors: cslc fmt - > /dev/full" 1 "[Nn]o space|cannot write"
    timeout -k 5 10 "$cslc" analyze "$fig5" --format json >/dev/full 2>"$W/err"
    rc=$?
    expect_exit "output-errors: cslc analyze --format json > /dev/full" 1
    run 10 "$cslc" to-xml "$root/examples/paper-example.csl" -o /dev/full
    expect_exit "output-errors: cslc to-xml -o /dev/full" 1
  else
    fail "output-errors" "/dev/full is not writable here"
  fi
fi

echo "adversarial-check: $passed passed, $failed failed"
for f in "${failures[@]}"; do echo "  failed: $f"; done
exit $((failed > 100 ? 100 : failed))
