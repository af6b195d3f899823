#!/usr/bin/env bash
# The benchmark programs name a missing or invalid pair file and exit 2 (they aborted).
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
((status == 0)) && echo "ok: the benchmarks reject bad pair files"
exit $status
