#!/usr/bin/env bash
# One hostile-input case (tests/data/hostile/README.md): runs a command under an address-space
# limit and a timeout and checks how it ended.
#
#   run_case.sh EXIT STDERR_REGEX STDOUT_REGEX [--foreign DIR] -- COMMAND ARGS...
#
# Passes when COMMAND exits with EXIT (never a signal, never the timeout), its stderr matches
# STDERR_REGEX and its stdout STDOUT_REGEX (extended regular expressions; "" matches anything).
# With --foreign DIR, DIR is made beforehand holding one file of someone else's, and must hold
# exactly that file afterwards (an output folder is never mixed or left half-written).
# HOSTILE_LIMIT_KIB (default 2 GiB) and HOSTILE_TIMEOUT (default 60 s) set the bounds.
set -u
want=$1 err_re=$2 out_re=$3
shift 3
foreign=""
if [[ "${1:-}" == "--foreign" ]]; then
  foreign=$2
  shift 2
fi
[[ "${1:-}" == "--" ]] && shift
limit=${HOSTILE_LIMIT_KIB:-2097152}
timeout=${HOSTILE_TIMEOUT:-60}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [[ -n "$foreign" ]]; then
  rm -rf "$foreign"
  mkdir -p "$foreign"
  echo "someone else's" > "$foreign/keep.txt"
fi

start=$EPOCHREALTIME
(ulimit -v "$limit" && exec timeout --kill-after=5 "$timeout" "$@") >"$tmp/out" 2>"$tmp/err"
code=$?
seconds=$(awk "BEGIN { printf \"%.2f\", $EPOCHREALTIME - $start }")

fail() {
  echo "FAIL: $*"
  echo "--- exit $code after ${seconds} s; stderr (first 20 lines):"
  head -c 4000 "$tmp/err" | head -20
  echo "--- stdout (last 10 lines):"
  tail -c 4000 "$tmp/out" | tail -10
  exit 1
}

echo "exit $code after ${seconds} s (limit ${limit} KiB, timeout ${timeout} s): $*"
echo "stderr: $(head -c 300 "$tmp/err" | head -1)"
if ((code == 124 || code == 137)); then fail "timed out (a hang)"; fi
if ((code > 128)); then fail "killed by signal $((code - 128))"; fi
if ((code != want)); then fail "expected exit $want"; fi
if [[ -n "$err_re" ]] && ! grep -Eq -- "$err_re" "$tmp/err"; then fail "stderr does not match: $err_re"; fi
if [[ -n "$out_re" ]] && ! grep -Eq -- "$out_re" "$tmp/out"; then fail "stdout does not match: $out_re"; fi
if grep -q "internal error" "$tmp/err"; then fail "an internal error"; fi
if [[ -n "$foreign" ]]; then
  left=$(cd "$foreign" && find . -mindepth 1 | sort | tr '\n' ' ')
  [[ "$left" == "./keep.txt " ]] || fail "the foreign folder $foreign now holds: $left"
  [[ "$(cat "$foreign/keep.txt")" == "someone else's" ]] || fail "the foreign file was changed"
  parent=$(dirname "$foreign")
  stray=$(find "$parent" -maxdepth 1 -name ".$(basename "$foreign").cohabit-*" | head -1)
  [[ -z "$stray" ]] || fail "a staging folder was left: $stray"
fi
echo "PASS"
