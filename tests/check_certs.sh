#!/usr/bin/env bash
# Runs ttql-check on every committed certificate directory, against its example pair. The
# Theorem 1 audit directory (no summary.json) holds its pairs: its certificates are reported
# unchecked (exit 3: their counts come from a simulation) unless --rerun re-simulates them.
# Usage: check_certs.sh TTQL_CHECK SOURCE_DIR [--rerun]
set -euo pipefail
check=$1 src=$2 rerun=${3:-}
status=0
for dir in "$src"/certs/*/; do
  name=$(basename "$dir")
  args=() want=0
  if [[ -f $dir/summary.json ]]; then
    [[ -f $src/examples/$name.json ]] && args=(--mdp "$src/examples/$name.json")
  else
    for pair in "$dir"*.json; do [[ $(basename "$pair") == thm1-audit* ]] || args+=(--mdp "$pair"); done
    if [[ -n $rerun ]]; then args+=(--rerun); else want=3; fi
  fi
  rc=0
  out=$("$check" "$dir" "${args[@]}" 2>/dev/null) || rc=$?
  if ((rc == want)) && { ((want == 0)) || ! grep -v ': UNCHECKED: its counts come from a simulation' <<< "$out" | grep -q .; }; then
    echo "ok: certs/$name: ttql-check exit $rc"
  else
    echo "FAIL: certs/$name: ttql-check exit $rc (want $want):"; grep -v ': verified$' <<< "$out" | head -5 || true
    status=1
  fi
done
exit $status
