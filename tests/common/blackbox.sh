# The preamble of the black-box shell tests (tests/server, tests/client), sourced:
#   source "$src/tests/common/blackbox.sh" NAME
# makes a private work folder $work (mktemp, under $TMPDIR), kills by PID on exit what the
# test put in $pids and removes $work, and counts failures: fail MESSAGE, pass MESSAGE;
# the test ends with `blackbox_exit`.
work=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
blackbox_exit() {
  if (( failures > 0 )); then echo "$failures failures" >&2; exit 1; fi
  echo "all passed"
}
