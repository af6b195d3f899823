#!/usr/bin/env bash
# The benchmark programs name a missing or invalid pair file and exit 2 (they aborted), and
# bench-input refuses a --repeats that is not a positive whole number.
# Usage: bench_bad_input.sh BENCH_INPUT BENCH_REFERENCE
set -uo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }
echo '{"x": 1}' > "$work/bad.json"
for tool in "$1" "$2"; do
  name=$(basename "$tool")
  for file in "$work/missing.json" "$work/bad.json"; do
    err=$("$tool" "$file" 2>&1 >/dev/null); rc=$?
    [[ $rc == 2 ]] || fail "$name $file: exit $rc (want 2)"
    grep -q "^$name: $file: " <<< "$err" || fail "$name $file: message: $err"
  done
done
echo '{"source": {"gamma": 0, "reward": [[0]], "transition": [[[1]]]}, "target": {"gamma": 0, "reward": [[0]], "transition": [[[1]]]}}' > "$work/good.json"
for n in 0 -1 x 2x ""; do
  err=$("$1" --repeats "$n" "$work/good.json" 2>&1 >/dev/null); rc=$?
  [[ $rc == 2 ]] || fail "bench-input --repeats '$n': exit $rc (want 2)"
  grep -q -- "--repeats needs a whole number" <<< "$err" || fail "bench-input --repeats '$n': message: $err"
done
"$1" --repeats 1 "$work/good.json" > /dev/null || fail "bench-input --repeats 1: exit $?"
((status == 0)) && echo "ok: the benchmarks reject bad pair files"
exit $status
