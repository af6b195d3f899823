#!/usr/bin/env bash
# Runs ttql-check on every committed certificate directory (against its example pair, if any).
# Usage: check_certs.sh TTQL_CHECK SOURCE_DIR
set -euo pipefail
check=$1 src=$2
status=0
for dir in "$src"/certs/*/; do
  name=$(basename "$dir")
  # certificates of a bundled pair need its MDP file; those of `ttql-certify rates` need none
  args=()
  [[ -f $src/examples/$name.json ]] && args=(--mdp "$src/examples/$name.json")
  target=("$dir")
  # Theorem 1 audits have no summary.json: their certificates are checked one by one.
  [[ -f $dir/summary.json ]] || mapfile -t target < <(ls "$dir"thm1-audit*.json)
  if "$check" "${target[@]}" "${args[@]}" > /dev/null; then
    echo "ok: certs/$name verified by ttql-check"
  else
    echo "FAIL: certs/$name does not verify:"; "$check" "${target[@]}" "${args[@]}" | grep -v ': verified$' || true
    status=1
  fi
done
exit $status
