#!/usr/bin/env bash
# Runs ttql-check on every committed certificate directory against its example pair.
# Usage: check_certs.sh TTQL_CHECK SOURCE_DIR
set -euo pipefail
check=$1 src=$2
status=0
for dir in "$src"/certs/*/; do
  name=$(basename "$dir")
  if "$check" "$dir" --mdp "$src/examples/$name.json" > /dev/null; then
    echo "ok: certs/$name verified by ttql-check"
  else
    echo "FAIL: certs/$name does not verify:"; "$check" "$dir" --mdp "$src/examples/$name.json" | grep -v ': verified$' || true
    status=1
  fi
done
exit $status
